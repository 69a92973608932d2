#include "sideslip/formats/json_reader.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sideslip/error.hpp"
#include "sideslip/formats/number_text.hpp"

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

TEST(ParseJsonText, ANumberIsOutOfRangeExactlyWhenTheNumberReaderSaysSo) {
  // One number policy (formats/number_text.hpp) for CSV, VBO and JSON: a magnitude below the smallest
  // double (1e-400, which nlohmann alone reads as 0) or beyond the largest is an error naming the key; a
  // subnormal or an exact zero written with a large exponent is a number, read as the number reader does.
  for (const std::string text : {"1e-400", "-1e-400", "1E-999", "2e-324", "3e-324", "4.9e-324", "1e-320",
                                 "0e-400", "-0.0e-999", "1e-307", "0.5", "1e308"}) {
    double expected = 0.0;
    const NumberStatus status = parse_number(text, expected);
    const std::string json = R"({"k": )" + text + "}";
    const std::string msg = json_error_of([&] { parse_json_text(json, "t.json"); });
    if (status == NumberStatus::kOutOfRange) {
      EXPECT_EQ(msg, fmt::format("t.json:1:7: key 'k': {}: '{}'", number_problem(status), text));
    } else {
      ASSERT_EQ(status, NumberStatus::kOk) << text;
      EXPECT_EQ(msg, "") << text;
      EXPECT_EQ(parse_json_text(json, "t.json")["k"].get<double>(), expected) << text;
    }
  }
}

TEST(ParseJsonText, AnUnderflowNamesTheKeyPath) {
  const auto msg = json_error_of([] {
    parse_json_text("{\"cases\": [{\"name\": \"1e-400\"},\n {\"simulate\": {\"mu\": [0.5, 1e-400]}}]}", "s.json");
  });
  EXPECT_EQ(msg.rfind("s.json:2:28: key 'cases[1].simulate.mu[1]': number out of range of a double", 0), 0u) << msg;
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
