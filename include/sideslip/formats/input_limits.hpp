#pragma once
// What a maneuver log may be (run config block "input", docs/config.md#run-config): its size cap and
// how long a hole in its time column may be before the reader refuses to bridge it, and what a log that
// contradicts itself is (truth/log_consistency.hpp).
#include <cstdint>
#include <string_view>
#include <utility>

#include "sideslip/formats/text_file.hpp"

namespace sideslip {

struct InputLimits {
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;  // "max_log_mib"
  // A time step longer than this many median file steps is a hole ("max_time_gap_samples").
  double max_time_gap_samples = 5.0;
  // false: a hole is an error naming its line; true: it is bridged by interpolation and reported
  // ("time_gaps": "error" | "accept").
  bool accept_time_gaps = false;
  // A failed consistency check of the log (or of the sensor settings) is a warning, or with kStrict an
  // error ("consistency": "warn" | "strict"; the key is in input_settings_table()).
  enum class Consistency { kWarn, kStrict } consistency = Consistency::kWarn;
};

inline constexpr std::pair<std::string_view, InputLimits::Consistency> kConsistencyNames[] = {
    {"warn", InputLimits::Consistency::kWarn}, {"strict", InputLimits::Consistency::kStrict}};

}  // namespace sideslip
