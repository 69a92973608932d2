#include "sideslip/formats/maneuver_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/io_test_support.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/units.hpp"

namespace sideslip {
namespace {

const char* kCarsimHeader = "Time, Vx, Vy, AVz, Ax, Ay, Steer_L1, Steer_R1\n";

using test::error_of;
using test::reader_vehicle;

TEST(ManeuverCsv, ConvertsCarSimUnitsToSiOnce) {
  const std::string text = std::string(kCarsimHeader) +
                           "0, 36, 3.6, 57.29577951308232, 1, 0.5, 2, 4\n"
                           "0.025, 72, 0, 0, 0, -1, 0, 0\n";
  const Trace t = trace_from_table(parse_maneuver_csv(text, "m.csv"), carsim_column_map(), reader_vehicle());
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.vx_mps[0], 10.0);
  EXPECT_DOUBLE_EQ(t.vx_mps[1], 20.0);
  EXPECT_DOUBLE_EQ(t.vy_mps[0], 1.0);
  EXPECT_NEAR(t.yaw_rate_rad_s[0], 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(t.ax_mps2[0], units::kStandardGravity_mps2);
  EXPECT_DOUBLE_EQ(t.ay_mps2[1], -units::kStandardGravity_mps2);
  EXPECT_NEAR(t.steer_rad[0], units::deg_to_rad(3.0), 1e-15);  // mean of the front road wheels
  // No Beta column: β = atan2(vy, vx).
  EXPECT_DOUBLE_EQ(t.beta_rad[0], std::atan2(1.0, 10.0));
}

TEST(ManeuverCsv, NamesAreCaseInsensitiveSpacesOptionalAndUnitsRowSkipped) {
  const std::string text =
      "TIME,vx,VY,avz,AX,ay,steer_sw,beta\r\n"
      "s,km/h,km/h,deg/s,g,g,deg,deg\r\n"
      "\r\n"
      "0,36,0,0,0,0,17.5,0\r\n"
      "0.01,36,0,0,0,0,35,0\r\n";
  const ManeuverTable table = parse_maneuver_csv(text, "m.csv");
  EXPECT_EQ(table.units.size(), 8u);
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.line_of_row[0], 4u);
  const Trace t = trace_from_table(table, carsim_column_map(), reader_vehicle());
  // Without road-wheel angles δ = Steer_SW / steering ratio.
  EXPECT_NEAR(t.steer_rad[0], units::deg_to_rad(1.0), 1e-15);
  EXPECT_NEAR(t.steer_rad[1], units::deg_to_rad(2.0), 1e-15);
}

TEST(ManeuverCsv, VyFollowsFromBetaWhenAbsent) {
  const std::string text = "Time,Vx,Beta,AVz,Ax,Ay,Steer_SW\n0,36,45,0,0,0,0\n0.1,36,0,0,0,0,0\n";
  const Trace t = trace_from_table(parse_maneuver_csv(text, "m.csv"), carsim_column_map(), reader_vehicle());
  EXPECT_NEAR(t.vy_mps[0], 10.0, 1e-12);  // vx tan 45°
}

TEST(ManeuverCsv, ReadsTheShippedCarSimFiles) {
  for (const char* name : {"bicycle_sine_0p025.csv", "bicycle_sine_0p01.csv"}) {
    const Trace t = read_maneuver_file(std::string(SIDESLIP_SOURCE_DIR) + "/tests/data/" + name,
                                       carsim_column_map(), reader_vehicle());
    ASSERT_GT(t.size(), 300u) << name;
    EXPECT_NEAR(t.vx_mps[0], 80.0 / 3.6, 1e-6);
    // Beta column and atan2(Vy, Vx) agree (the file is consistent), and wheel ω r_w equals vx.
    for (std::size_t k = 0; k < t.size(); ++k) {
      ASSERT_NEAR(t.beta_rad[k], std::atan2(t.vy_mps[k], t.vx_mps[k]), 1e-8);
      ASSERT_NEAR(t.wheel_spin_rad_s[kRearLeft][k] * 0.38, t.vx_mps[k], 1e-6);
    }
  }
}

// One test per class of bad input: each names the file and the line (and column where there is one).
TEST(ManeuverCsvErrors, EmptyFile) {
  EXPECT_EQ(error_of([] { parse_maneuver_csv("\n  \n", "e.csv"); }),
            "e.csv: empty file (expected a header line)");
}

TEST(ManeuverCsvErrors, HeaderOnly) {
  EXPECT_EQ(error_of([] { parse_maneuver_csv(kCarsimHeader, "h.csv"); }), "h.csv:1: header only, no data rows");
  EXPECT_EQ(error_of([] { parse_maneuver_csv("Time,Vx\ns,km/h\n", "h.csv"); }),
            "h.csv:2: header only, no data rows");
}

// A bad cell is an error once its column is used (every column here is mapped).
void read_mapped(const std::string& text, const std::string& source) {
  trace_from_table(parse_maneuver_csv(text, source), carsim_column_map(), reader_vehicle());
}

TEST(ManeuverCsvErrors, NonNumericCellNamesLineColumnAndName) {
  const std::string text = std::string(kCarsimHeader) + "0, 36, 0, 0, 0, 0, 0, 0\n0.04, 36, abc, 0, 0, 0, 0, 0\n";
  EXPECT_EQ(error_of([&] { read_mapped(text, "n.csv"); }), "n.csv:3:11: not a number: 'abc' (column 'Vy')");
}

TEST(ManeuverCsvErrors, BadFirstCellOfTheFirstRowIsNotMistakenForAUnitsRow) {
  const std::string text = std::string(kCarsimHeader) + "0s, 36, 0, 0, 0, 0, 0, 0\n0.04, 36, 0, 0, 0, 0, 0, 0\n";
  EXPECT_EQ(error_of([&] { read_mapped(text, "n.csv"); }), "n.csv:2:1: not a number: '0s' (column 'Time')");
}

TEST(ManeuverCsvErrors, EmptyCellIsNotANumber) {
  const std::string text = std::string(kCarsimHeader) + "0, 36, , 0, 0, 0, 0, 0\n";
  EXPECT_EQ(error_of([&] { read_mapped(text, "n.csv"); }), "n.csv:2:8: not a number: '' (column 'Vy')");
}

TEST(ManeuverCsvErrors, RaggedRow) {
  const std::string text = std::string(kCarsimHeader) + "0, 36, 0, 0, 0, 0, 0, 0\n0.04, 36, 0, 0\n";
  EXPECT_EQ(error_of([&] { parse_maneuver_csv(text, "r.csv"); }),
            "r.csv:3: ragged row: 4 cells, the header has 8");
}

TEST(ManeuverCsvErrors, NanAndInfinity) {
  for (const char* bad : {"nan", "inf", "-inf", "NaN"}) {
    const std::string text = std::string(kCarsimHeader) + "0, 36, 0, 0, 0, " + bad + ", 0, 0\n";
    EXPECT_EQ(error_of([&] { read_mapped(text, "f.csv"); }),
              std::string("f.csv:2:17: not a finite number: '") + bad + "' (column 'Ay')");
  }
}

TEST(ManeuverCsvErrors, TimeNotStrictlyIncreasing) {
  const std::string text = std::string(kCarsimHeader) + "0, 36, 0, 0, 0, 0, 0, 0\n0.04, 36, 0, 0, 0, 0, 0, 0\n\n" +
                           "0.04, 36, 0, 0, 0, 0, 0, 0\n";
  EXPECT_EQ(error_of([&] {
              trace_from_table(parse_maneuver_csv(text, "t.csv"), carsim_column_map(), reader_vehicle());
            }),
            "t.csv:5: time not strictly increasing in column 'Time': 0.04 after 0.04");
}

TEST(ManeuverCsvErrors, MissingRequiredColumn) {
  const std::string text = "Time, Vx, Vy, Ax, Ay, Steer_SW\n0, 36, 0, 0, 0, 0\n";
  EXPECT_EQ(
      error_of([&] {
        trace_from_table(parse_maneuver_csv(text, "c.csv"), carsim_column_map(), reader_vehicle());
      }),
      "c.csv: missing required column 'AVz' (the file has: 'Vx', 'Vy', 'Ax', 'Ay', 'Time', 'Steer_SW'); a "
      "log with "
      "other column names is read through a run config's \"columns\" map (README \"Other logs: the column "
      "map\")");
  const std::string no_steer = "Time, Vx, Vy, AVz, Ax, Ay\n0, 36, 0, 0, 0, 0\n";
  EXPECT_NE(error_of([&] {
              trace_from_table(parse_maneuver_csv(no_steer, "c.csv"), carsim_column_map(), reader_vehicle());
            }).find("c.csv: missing required column: 'Steer_L1'/'Steer_R1'"),
            std::string::npos);
  const std::string no_lateral = "Time, Vx, AVz, Ax, Ay, Steer_SW\n0, 36, 0, 0, 0, 0\n";
  EXPECT_NE(error_of([&] {
              trace_from_table(parse_maneuver_csv(no_lateral, "c.csv"), carsim_column_map(),
                               reader_vehicle());
            }).find("'Vy' or 'Beta'"),
            std::string::npos);
}

TEST(ManeuverCsvErrors, DuplicateOrEmptyColumnName) {
  EXPECT_EQ(error_of([] { parse_maneuver_csv("Time, Vx, vx\n0,1,1\n", "d.csv"); }),
            "d.csv:1:11: duplicate column name 'vx'");
  EXPECT_EQ(error_of([] { parse_maneuver_csv("Time,,Vx\n0,1,1\n", "d.csv"); }),
            "d.csv:1:6: empty column name in the header");
}

// The units row overrides CarSim's default unit (a CarSim export in SI units), but not a unit the
// config chose.
TEST(ManeuverCsvErrors, UnitsRowContradictingTheMap) {
  const std::string text =
      "Time, Vx, Vy, AVz, Ax, Ay, Steer_SW\ns, m/s, km/h, deg/s, g, g, deg\n0, 36, 0, 0, 0, 0, 0\n";
  EXPECT_EQ(
      trace_from_table(parse_maneuver_csv(text, "u.csv"), carsim_column_map(), reader_vehicle()).vx_mps[0],
      36.0);
  ColumnMap map = carsim_column_map();
  map[Signal::kVx].unit = "mph";
  EXPECT_EQ(error_of([&] { trace_from_table(parse_maneuver_csv(text, "u.csv"), map, reader_vehicle()); }),
            "u.csv:2:4: column 'Vx': the units row says 'm/s' but the column map says 'mph'");
}

TEST(ManeuverCsvErrors, UnreadableFile) {
  EXPECT_EQ(error_of([] { read_maneuver_table("/nonexistent/x.csv"); }),
            "/nonexistent/x.csv: cannot open file: No such file or directory");
}

// Column map: another log's names and units (a VBOX-like export with linear wheel speeds in km/h).
TEST(ColumnMap, ReadsOtherLogsThroughTheConfig) {
  const nlohmann::json columns = nlohmann::json::parse(R"({
    "time": {"column": "t_s", "unit": "s"},
    "vx": {"column": "Speed", "unit": "m/s"},
    "vy": {"column": "", "unit": "m/s"},
    "beta": {"column": "Slip", "unit": "rad"},
    "yaw_rate": {"column": "Gyro_Z", "unit": "rad/s"},
    "ax": {"column": "AccX", "unit": "m/s2"},
    "ay": {"column": "AccY", "unit": "m/s^2"},
    "steer_front_left": {"column": ""}, "steer_front_right": {"column": ""},
    "steering_wheel": {"column": "SWA", "unit": "rad"},
    "wheel_front_left": {"column": "WS_FL", "unit": "km/h"},
    "wheel_front_right": {"column": "WS_FR", "unit": "km/h"},
    "wheel_rear_left": {"column": "WS_RL", "unit": "km/h"},
    "wheel_rear_right": {"column": "WS_RR", "unit": "km/h"}
  })");
  JsonObjectReader r(columns, "cfg.json", "columns");
  const ColumnMap map = column_map_from_json(r, carsim_column_map());
  const std::string text =
      "t_s,Speed,Slip,Gyro_Z,AccX,AccY,SWA,WS_FL,WS_FR,WS_RL,WS_RR\n"
      "0,10,0.1,0.2,0.3,0.4,1.75,36,36,36,36\n0.5,10,0,0,0,0,0,72,72,72,72\n";
  const Trace t = trace_from_table(parse_maneuver_csv(text, "vbox.csv"), map, reader_vehicle());
  EXPECT_DOUBLE_EQ(t.vx_mps[0], 10.0);
  EXPECT_DOUBLE_EQ(t.beta_rad[0], 0.1);
  EXPECT_NEAR(t.vy_mps[0], 10.0 * std::tan(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(t.yaw_rate_rad_s[0], 0.2);
  EXPECT_DOUBLE_EQ(t.ay_mps2[0], 0.4);
  EXPECT_DOUBLE_EQ(t.steer_rad[0], 0.1);
  EXPECT_DOUBLE_EQ(t.wheel_speed_mps[kFrontLeft][1], 20.0);
  EXPECT_TRUE(t.wheel_spin_rad_s[kFrontLeft].empty());
}

TEST(ColumnMap, AngularWheelSpeedsInRadPerSecond) {
  const nlohmann::json columns = {{"wheel_rear_left", {{"unit", "rad/s"}}}};
  JsonObjectReader r(columns, "cfg.json", "columns");
  const ColumnMap map = column_map_from_json(r, carsim_column_map());
  EXPECT_EQ(map[Signal::kWheelRearLeft].column, "AVy_L2");
  EXPECT_EQ(map[Signal::kWheelRearLeft].unit, "rad/s");
}

TEST(ColumnMapErrors, UnknownUnitNamesTheKey) {
  const nlohmann::json columns = {{"vx", {{"column", "Speed"}, {"unit", "furlong/fortnight"}}}};
  JsonObjectReader r(columns, "cfg.json", "columns");
  const std::string message = error_of([&] { column_map_from_json(r, carsim_column_map()); });
  EXPECT_EQ(message.rfind("cfg.json: key 'columns.vx.unit': unknown unit 'furlong/fortnight'", 0), 0u)
      << message;
}

TEST(ColumnMapErrors, UnitOfTheWrongKindAndUnknownSignal) {
  const nlohmann::json wrong = {{"yaw_rate", {{"unit", "km/h"}}}};
  JsonObjectReader r(wrong, "cfg.json", "columns");
  EXPECT_EQ(error_of([&] { column_map_from_json(r, carsim_column_map()); }),
            "cfg.json: key 'columns.yaw_rate.unit': unit 'km/h' does not fit signal 'yaw_rate'");
  const nlohmann::json unknown = {{"speed", {{"unit", "km/h"}}}};
  JsonObjectReader u(unknown, "cfg.json", "columns");
  EXPECT_EQ(error_of([&] { column_map_from_json(u, carsim_column_map()); }),
            "cfg.json: key 'columns.speed': unknown key");
}

}  // namespace
}  // namespace sideslip
