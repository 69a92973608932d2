#include "sideslip/formats/json_reader.hpp"

#include <gtest/gtest.h>

#include "sideslip/error.hpp"

namespace sideslip {
namespace {

std::string json_error_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseJsonText, SyntaxErrorNamesLineAndColumn) {
  const auto msg = json_error_of([] { parse_json_text("{\n  \"a\": 1,\n  \"b\": ?\n}", "cfg.json"); });
  EXPECT_NE(msg.find("cfg.json:3:8"), std::string::npos) << msg;
}

TEST(ParseJsonText, AcceptsAByteOrderMark) {
  EXPECT_EQ(parse_json_text("\xEF\xBB\xBF{\"a\": 2}", "bom.json")["a"], 2);
}

TEST(JsonObjectReader, UnknownKeyIsNamedWithItsPath) {
  const auto j = parse_json_text(R"({"sensors": {"yaw_rate_noise_deg_s": 0.2, "typo": 1}})", "c.json");
  const auto msg = json_error_of([&] {
    JsonObjectReader top(j, "c.json");
    auto sensors = top.object("sensors");
    sensors->number("yaw_rate_noise_deg_s");
    sensors->finish();
  });
  EXPECT_NE(msg.find("c.json: key 'sensors.typo': unknown key"), std::string::npos) << msg;
}

TEST(JsonObjectReader, TypeAndRangeErrorsNameTheKey) {
  const auto j = parse_json_text(R"({"mass_kg": "heavy", "iz": -1, "n": 1.5})", "v.json");
  JsonObjectReader r(j, "v.json");
  EXPECT_NE(json_error_of([&] { r.number("mass_kg"); }).find("key 'mass_kg': expected a number, got string"),
            std::string::npos);
  EXPECT_NE(json_error_of([&] { r.positive_number("iz"); }).find("key 'iz': must be > 0"), std::string::npos);
  EXPECT_NE(json_error_of([&] { r.integer_or("n", 0); }).find("key 'n': expected an integer"), std::string::npos);
  EXPECT_NE(json_error_of([&] { r.number("absent"); }).find("key 'absent': required key is missing"),
            std::string::npos);
  EXPECT_EQ(r.number_or("absent", 3.0), 3.0);
}

}  // namespace
}  // namespace sideslip
