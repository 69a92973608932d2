// End-to-end: `sideslip run` on native VBOX .vbo files. A .vbo file and its CSV twin (same rows, same
// values; tests/support/vbo_test_files.hpp) must give byte-identical results in every format and the
// same trace; the shipped example (scripts/make_vbox_example) runs through configs/examples/vbo.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "sideslip/formats/maneuver_csv.hpp"
#include "support/cli_runner.hpp"
#include "support/vbo_test_files.hpp"

namespace sideslip::testing {
namespace {


class VboRun : public SourceDirCliTest {
 protected:
  VboRun() : SourceDirCliTest("cli") {}
};

TEST_F(VboRun, VboAndItsCsvTwinGiveByteIdenticalResults) {
  const ManeuverTable source = read_maneuver_table(kSourceDir + "/tests/data/bicycle_sine_0p025.csv");
  for (const double start_of_day_s : {39197.85, 86396.0}) {  // 10:53:17.85, and across midnight
    const VboTwin twin = vbo_twin_of(source, start_of_day_s);
    const std::string vbo = write("twin.vbo", twin.vbo).string(), csv = write("twin.csv", twin.csv).string();
    const std::string flags = " --vehicle '" + kBigSuvFile + "' --estimators aoki,fw,ekf,fusion --seed 4";
    for (const std::string format : {"table", "csv", "json"}) {
      const Outcome a = sideslip("run '" + vbo + "'" + flags + " --format " + format + " --trace '" +
                                 (dir_ / "vbo_trace.csv").string() + "'");
      const Outcome b = sideslip("run '" + csv + "'" + flags + " --format " + format + " --trace '" +
                                 (dir_ / "csv_trace.csv").string() + "'");
      ASSERT_EQ(a.code, 0) << a.err;
      ASSERT_EQ(b.code, 0) << b.err;
      if (format == "json") {  // identical but for the file name
        auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
        EXPECT_EQ(ja["file"], vbo);
        ja.erase("file");
        jb.erase("file");
        EXPECT_EQ(ja.dump(), jb.dump());
      } else {
        EXPECT_EQ(a.out, b.out) << format;
      }
      EXPECT_EQ(slurp(dir_ / "vbo_trace.csv"), slurp(dir_ / "csv_trace.csv"));
      EXPECT_NE(a.err.find("321 rows, 201 steps"), std::string::npos) << a.err;
    }
  }
}

TEST_F(VboRun, ShippedExampleRunsAndMatchesTheCsvExample) {
  const Outcome vbo = sideslip(
      "run data/examples/vbox_dlc_high_mu.vbo --config configs/examples/vbo.json "
      "--format json");
  ASSERT_EQ(vbo.code, 0) << vbo.err;
  const Outcome csv = sideslip(
      "run data/examples/vbox_dlc_high_mu.csv --config configs/examples/vbox.json "
      "--format json");
  ASSERT_EQ(csv.code, 0) << csv.err;
  // Same samples, other clock origin and the ground speed for vx: the errors agree closely, not exactly
  // (interpolation at other instants' rounding; the calibration sees the same speeds from the wheels).
  const auto a = nlohmann::json::parse(vbo.out)["results"], b = nlohmann::json::parse(csv.out)["results"];
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["steps"], b[i]["steps"]);
    EXPECT_NEAR(a[i]["mean_abs_deg"].get<double>(), b[i]["mean_abs_deg"].get<double>(), 1e-3) << i;
    EXPECT_NEAR(a[i]["max_abs_deg"].get<double>(), b[i]["max_abs_deg"].get<double>(), 1e-2) << i;
  }
}

TEST_F(VboRun, ExampleScriptRegeneratesTheShippedVbo) {
  const std::string command = "cd '" + kSourceDir + "' && /usr/bin/python3 scripts/make_vbox_example '" +
                              (dir_ / "x.csv").string() + "' '" + (dir_ / "x.vbo").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(slurp(dir_ / "x.vbo"), slurp(kSourceDir + "/data/examples/vbox_dlc_high_mu.vbo"));
  EXPECT_EQ(slurp(dir_ / "x.csv"), slurp(kSourceDir + "/data/examples/vbox_dlc_high_mu.csv"));
}

TEST_F(VboRun, MappedChannelMissingListsTheFileChannels) {
  auto config = nlohmann::json::parse(slurp(kSourceDir + "/configs/examples/vbo.json"));
  config["columns"]["yaw_rate"]["column"] = "YawRate";
  const std::string path = write("cfg.json", config.dump()).string();
  const Outcome o = sideslip("run data/examples/vbox_dlc_high_mu.vbo --config '" + path + "'");
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(o.out.empty());
  EXPECT_NE(o.err.find("data/examples/vbox_dlc_high_mu.vbo: missing required column 'YawRate' (the file has: "
                       "'Yaw_Rate', "),
            std::string::npos)
      << o.err;
}

}  // namespace
}  // namespace sideslip::testing
