// scripts/plot end to end: on traces made by `sideslip run` and a results.json made by `sideslip sweep`,
// it renders every plot type headless (MPLBACKEND=Agg) as valid PNG, SVG and PDF files, shows every
// estimator of the trace, labels the reference by its source, and reports bad input in one line (exit 2)
// instead of a traceback. Skipped when /usr/bin/python3 lacks matplotlib.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>

#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using sideslip::testing::kSourceDir;
using sideslip::testing::slurp;

const std::string kDlc = kSourceDir + "/data/maneuvers/dlc_high_mu.csv";

struct Result {
  int code = -1;
  std::string out, err;
};

bool have_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

// PNG: the 8-byte signature, then the IHDR chunk with width and height (big-endian 32-bit).
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return {0, 0};
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

bool is_svg(const std::string& bytes) {
  return bytes.rfind("<?xml", 0) == 0 && bytes.find("<svg") != std::string::npos &&
         bytes.find("</svg>") != std::string::npos;
}

bool is_pdf(const std::string& bytes) {
  return bytes.rfind("%PDF-", 0) == 0 &&
         bytes.find("%%EOF", bytes.size() > 64 ? bytes.size() - 64 : 0) != std::string::npos;
}

class PlotScript : public sideslip::testing::SourceDirCliTest {
 protected:
  PlotScript() : SourceDirCliTest("plot") {}

  void SetUp() override {
    if (!have_matplotlib())
      GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib/numpy (scripts/setup installs them)";
  }

  // scripts/plot ARGS (a shell fragment) from the source directory, headless.
  Result plot(const std::string& args) const {
    const std::string command = "cd '" + kSourceDir + "' && MPLBACKEND=Agg scripts/plot " + args + " >'" +
                                (dir_ / "plot.out").string() + "' 2>'" + (dir_ / "plot.err").string() + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "plot.out"), slurp(dir_ / "plot.err")};
  }

  // A trace of the committed high-µ DLC with the four built-in estimators and a fifth, "extra" (fusion's
  // columns again under another id, as a user's estimator would add them): more than the four line
  // styles the script once had.
  fs::path dlc_trace() const {
    const fs::path trace = dir_ / "dlc_high_mu.csv";
    const auto o =
        sideslip("run '" + kDlc + "' --estimators aoki,fw,ekf,fusion --trace '" + trace.string() + "'");
    EXPECT_EQ(o.code, 0) << o.err;
    std::istringstream lines(slurp(trace));
    std::string five;
    std::size_t first = 0;  // the cell index of beta_fusion_deg
    const auto cells_from = [](const std::string& line, std::size_t from, std::size_t count) {
      std::size_t begin = 0;
      for (std::size_t i = 0; i < from; ++i) begin = line.find(',', begin) + 1;
      std::size_t end = begin;
      for (std::size_t i = 0; i < count; ++i) end = line.find(',', end + 1);
      return "," + line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    };
    for (std::string line; std::getline(lines, line);) {
      if (line.starts_with("#")) {
        five += line + "\n";
      } else if (line.starts_with("time_s,")) {
        const std::size_t at = line.find(",beta_fusion_deg,");
        EXPECT_NE(at, std::string::npos) << line;
        first =
            static_cast<std::size_t>(std::count(line.begin(), line.begin() + static_cast<long>(at), ',')) + 1;
        five += line + ",beta_extra_deg,fallback_extra,gated_extra,fault_extra\n";
      } else {
        five += line + cells_from(line, first, 4) + "\n";
      }
    }
    sideslip::testing::write_file(trace, five);
    return trace;
  }

  // One line "plot: error: ...", exit 2, no traceback, containing `what`.
  void expect_bad_input(const std::string& args, const std::string& what) const {
    const Result r = plot(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("plot: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line:\n" << r.err;
    EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << "expected '" << what << "' in " << r.err;
  }
};

TEST_F(PlotScript, TracePlotsInEveryFormat) {
  const fs::path trace = dlc_trace();
  const fs::path fig = dir_ / "fig";
  for (const std::string format : {"png", "svg", "pdf"}) {
    const Result r = plot("--format " + format + " --dpi 50 --width-px 400 --height-px 250 --out '" +
                          fig.string() + "' '" + trace.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const std::string kind : {"beta", "error"}) {
      const fs::path file = fig / ("dlc_high_mu_" + kind + "." + format);
      EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;  // each written file is printed
      const std::string bytes = slurp(file);
      ASSERT_GT(bytes.size(), 2000u) << file;  // a drawn figure, not an empty file
      if (format == "png") {
        EXPECT_EQ(png_size(bytes), (std::pair<std::uint32_t, std::uint32_t>{400, 250})) << file;
      }
      if (format == "svg") {
        EXPECT_TRUE(is_svg(bytes)) << file;
      }
      if (format == "pdf") {
        EXPECT_TRUE(is_pdf(bytes)) << file;
      }
    }
  }
}

TEST_F(PlotScript, StatesDrawAnEstimatorsInnovationsAndStatesBesideBeta) {
  const fs::path trace = dlc_trace();
  const Result r =
      plot("--states fusion --format svg --out '" + dir_.string() + "' '" + trace.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path file = dir_ / "dlc_high_mu_states_fusion.svg";
  EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
  const std::string svg = slurp(file);
  ASSERT_TRUE(is_svg(svg)) << file;
  // One panel per column fusion declares: σβ's band, both innovations, every internal state.
  for (const std::string text :
       {"1.96 σβ", "ν speed", "ν lateral accel", "cornering scale", "friction", "ay bias mps2", "ay scale",
        "road gravity mps2", "monitor nis sum"})
    EXPECT_NE(svg.find(text), std::string::npos) << "no '" << text << "' in the states figure";
  // F&W has no covariance and no states: β and its speed innovation only, without bands.
  const Result fw = plot("--states fw --format svg --out '" + dir_.string() + "' '" + trace.string() + "'");
  ASSERT_EQ(fw.code, 0) << fw.err;
  const std::string fw_svg = slurp(dir_ / "dlc_high_mu_states_fw.svg");
  EXPECT_NE(fw_svg.find("ν speed"), std::string::npos);
  EXPECT_EQ(fw_svg.find("1.96 σβ"), std::string::npos);
  EXPECT_EQ(fw_svg.find("friction"), std::string::npos);
  expect_bad_input("--states nope '" + trace.string() + "'", "no estimator 'nope'");
}

TEST_F(PlotScript, DpiScalesThePixels) {
  const fs::path trace = dlc_trace();
  const Result r =
      plot("--dpi 200 --width-px 400 --height-px 250 --out '" + dir_.string() + "' '" + trace.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // --width-px/--height-px are at --dpi, so the pixel size is the one asked for at any dpi.
  EXPECT_EQ(png_size(slurp(dir_ / "dlc_high_mu_beta.png")),
            (std::pair<std::uint32_t, std::uint32_t>{400, 250}));
}

TEST_F(PlotScript, EveryEstimatorAndTheRunAreNamed) {
  const fs::path trace = dlc_trace();
  const Result r = plot("--format svg --out '" + dir_.string() + "' '" + trace.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const std::string kind : {"beta", "error"}) {
    const std::string svg = slurp(dir_ / ("dlc_high_mu_" + kind + ".svg"));
    for (const char* name : {"Aoki", "Modified F&amp;W", "Proposed (EKF)", "Fusion", "extra"})
      EXPECT_NE(svg.find(name), std::string::npos) << kind << ": " << name;
    // The title: maneuver, friction, entry speed (the first sample: 80 km/h), seed, noise.
    for (const char* words :
         {"DLC, high µ, 80 km/h, seed 1", "noise σ gyro 0.2 deg/s, acc 0.06 m/s², steer 0.1 deg"})
      EXPECT_NE(svg.find(words), std::string::npos) << kind << ": " << words;
  }
  EXPECT_NE(slurp(dir_ / "dlc_high_mu_beta.svg").find("Truth (simulator)"), std::string::npos);
}

TEST_F(PlotScript, AMeasuredLogsReferenceIsLabelledMeasured) {
  const fs::path trace = dir_ / "vbox.csv";
  const auto o =
      sideslip("run data/examples/vbox_dlc_high_mu.csv --config configs/examples/vbox.json --trace '" +
               trace.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const Result r = plot("--format svg --out '" + dir_.string() + "' '" + trace.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = slurp(dir_ / "vbox_beta.svg");
  EXPECT_NE(svg.find("Reference (measured)"), std::string::npos);
  EXPECT_EQ(svg.find("simulator"), std::string::npos);
  EXPECT_NE(svg.find("no sensor noise"), std::string::npos);  // preset none: the signals as they are
}

// Issue 27 class 6: the trace of an estimate-only run (a log without a reference, docs/formats.md) is
// drawn: its β figure holds the estimates and no reference line, and no error figure is made (it was an
// empty one); stderr says why, exit 0.
TEST_F(PlotScript, AnEstimateOnlyTraceDrawsItsEstimatesWithoutAnErrorFigure) {
  const fs::path trace = dir_ / "estimates.csv";
  const auto o = sideslip(
      "run data/examples/vbox_dlc_high_mu.vbo --config configs/examples/vbo_estimate_only.json "
      "--trace '" +
      trace.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  const Result r = plot("--format svg --states ekf --out '" + dir_.string() + "' '" + trace.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no reference in the trace (an estimate-only run)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "estimates_error.svg"));
  for (const std::string name : {"estimates_beta.svg", "estimates_states_ekf.svg"}) {
    const std::string svg = slurp(dir_ / name);
    ASSERT_TRUE(is_svg(svg)) << name;
    EXPECT_NE(svg.find("Proposed (EKF)"), std::string::npos) << name;
    EXPECT_EQ(svg.find("Reference (measured)"), std::string::npos) << name;
    EXPECT_EQ(svg.find("Truth (simulator)"), std::string::npos) << name;
  }
  EXPECT_NE(slurp(dir_ / "estimates_beta.svg").find("the log has no reference"), std::string::npos);
}

TEST_F(PlotScript, SweepBarChartShowsTheSeedsAndThePapersValues) {
  const fs::path sweep = dir_ / "sweep";
  const auto o = sideslip("sweep configs/paper.json --seeds 3 --jobs 2 --out '" + sweep.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  for (const std::string format : {"png", "svg", "pdf"}) {
    const Result r = plot("--format " + format + " --bars '" + (sweep / "results.json").string() +
                          "' --out '" + dir_.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string bytes = slurp(dir_ / ("errors_bar." + format));
    ASSERT_GT(bytes.size(), 2000u);
    if (format == "png") {
      EXPECT_NE(png_size(bytes).first, 0u);
    }
    if (format == "pdf") {
      EXPECT_TRUE(is_pdf(bytes));
    }
    if (format == "svg") {
      ASSERT_TRUE(is_svg(bytes));
      EXPECT_NE(bytes.find("mean across 3 seeds (base seed 1) ± 95 % CI"), std::string::npos);
      EXPECT_NE(bytes.find("Proposed (EKF), paper"), std::string::npos);  // the paper's values beside
      EXPECT_NE(bytes.find("dlc split mu"), std::string::npos);
    }
  }
  // Issue 27: the chart is drawn only from a set its manifest.json describes (docs/hardening.md).
  const std::string bars = "--bars '" + (sweep / "results.json").string() + "' --out '" + dir_.string() + "'";
  const std::string csv = slurp(sweep / "results.csv");
  sideslip::testing::write_file(sweep / "results.csv", csv + "x\n");  // a file of another set beside it
  expect_bad_input(bars, "results.csv: " + std::to_string(csv.size() + 2) + " bytes, the manifest says " +
                             std::to_string(csv.size()));
  sideslip::testing::write_file(sweep / "results.csv", csv);
  ASSERT_EQ(plot(bars).code, 0);
  fs::remove(sweep / "manifest.json");  // an interrupted write
  expect_bad_input(bars, "results.json: no manifest.json beside it");
}

// Issue 28: a grid sweep's chart names its grid point, and the errors are drawn against a grid axis
// with the paper's values marked. A small sweep: the shipped DLC and slalom at two noise scales, a
// table compared with the paper.
class PlotGridSweep : public PlotScript {
 protected:
  fs::path sweep_results() const {
    const fs::path config = write("grid.json", R"({"name": "grid", "seeds": 3,
      "cases": [{"name": "dlc", "file": "data/maneuvers/dlc_high_mu.csv"},
                {"name": "slalom", "file": "data/maneuvers/slalom_high_mu.csv"}],
      "grid": [{"key": "noise_scale", "values": [0.5, 1, 2]}],
      "tables": [{"title": "high", "paper_table": 1, "rows": [{"label": "DLC", "case": "dlc"},
                                                              {"label": "slalom", "case": "slalom"}]}]})");
    const auto o =
        sideslip("sweep '" + config.string() + "' --jobs 2 --out '" + (dir_ / "grid").string() + "'");
    EXPECT_EQ(o.code, 0) << o.err;
    return dir_ / "grid" / "results.json";
  }
};

TEST_F(PlotGridSweep, TheBarChartNamesItsGridPointAndItsNoise) {
  const fs::path results = sweep_results();
  const Result first = plot("--format svg --bars '" + results.string() + "' --out '" + dir_.string() + "'");
  ASSERT_EQ(first.code, 0) << first.err;
  std::string svg = slurp(dir_ / "errors_bar.svg");
  EXPECT_NE(svg.find("grid point 0 of 0-2: noise_scale=0.5 (the first; --grid-point chooses)"),
            std::string::npos);
  // The noise the runs had: the config's σ × 0.5.
  EXPECT_NE(svg.find("noise σ gyro 0.1 deg/s, acc 0.03 m/s², steer 0.05 deg"), std::string::npos);
  const Result chosen = plot("--format svg --grid-point noise_scale=2 --bars '" + results.string() +
                             "' --out '" + dir_.string() + "'");
  ASSERT_EQ(chosen.code, 0) << chosen.err;
  svg = slurp(dir_ / "errors_bar.svg");
  EXPECT_NE(svg.find("grid point 2 of 0-2: noise_scale=2"), std::string::npos);
  EXPECT_EQ(svg.find("the first;"), std::string::npos);
  EXPECT_NE(svg.find("noise σ gyro 0.4 deg/s"), std::string::npos);
}

TEST_F(PlotGridSweep, ErrorsAgainstAGridAxisWithThePapersValueAtItsNoise) {
  const fs::path results = sweep_results();
  const Result r = plot("--format svg --against noise_scale --bars '" + results.string() + "' --out '" +
                        dir_.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, (dir_ / "errors_vs_noise_scale.svg").string() + "\n");
  EXPECT_FALSE(fs::exists(dir_ / "errors_bar.svg"));  // --against draws its figure only
  const std::string svg = slurp(dir_ / "errors_vs_noise_scale.svg");
  ASSERT_TRUE(is_svg(svg));
  EXPECT_NE(svg.find("|β̂ − β| against noise_scale, mean across 3 seeds (base seed 1) ± 95 % CI"),
            std::string::npos);
  for (const char* words :
       {"dlc: max", "slalom: mean", "Proposed (EKF), paper", "Aoki, paper", "at noise_scale 1"})
    EXPECT_NE(svg.find(words), std::string::npos) << words;
}

TEST_F(PlotGridSweep, BadGridChoicesAreOneLine) {
  const fs::path results = sweep_results();
  const std::string bars = " --bars '" + results.string() + "' --out '" + dir_.string() + "'";
  expect_bad_input("--grid-point 7" + bars, "--grid-point 7: the sweep has 3 grid points (0 to 2)");
  expect_bad_input("--grid-point noise_scale=3" + bars, "noise_scale=3 is not one of its values (0.5, 1, 2)");
  expect_bad_input("--grid-point mu=1" + bars, "no grid axis 'mu' (axes: noise_scale)");
  expect_bad_input("--against mu" + bars, "--against: no grid axis 'mu' (axes: noise_scale)");
  expect_bad_input("--against noise_scale", "--against and --grid-point need --bars RESULTS.json");
  EXPECT_FALSE(fs::exists(dir_ / "errors_bar.png"));
}

TEST_F(PlotScript, BadInputIsOneLineAndExitTwo) {
  expect_bad_input("'" + (dir_ / "absent.csv").string() + "'", "absent.csv: no such file");
  write("notrace.csv", "a,b\n1,2\n");
  expect_bad_input("'" + (dir_ / "notrace.csv").string() + "'", "notrace.csv:1: no time_s and beta_true_deg");
  write("bad.csv", "time_s,beta_true_deg\n0,0\n0.04,abc\n");
  expect_bad_input("'" + (dir_ / "bad.csv").string() + "'", "bad.csv:3: not a number: 'abc'");
  write("empty.csv", "");
  expect_bad_input("'" + (dir_ / "empty.csv").string() + "'", "empty.csv: no samples");
  expect_bad_input("--bars '" + (dir_ / "absent.json").string() + "'", "absent.json: no such file");
  write("r.json", "{\"summary\": [");
  expect_bad_input("--bars '" + (dir_ / "r.json").string() + "'", "r.json:1:");
  write("other.json", "{\"a\": 1}");
  expect_bad_input("--bars '" + (dir_ / "other.json").string() + "'", "other.json: no 'summary'");
  expect_bad_input("--format gif x.csv", "--format");
  // Issue 27: a dpi at which the point-sized text outgrows the figure was a MemoryError traceback.
  expect_bad_input("--dpi 100000 x.csv", "--dpi must be in [10, 1200] (got 100000)");
  expect_bad_input("--width-px 1000000 x.csv", "--width-px must be in");
  expect_bad_input("--height-px 0 x.csv", "--height-px must be in");
  expect_bad_input("", "nothing to plot");
}

}  // namespace
