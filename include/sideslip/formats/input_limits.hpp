#pragma once
// What a maneuver log may be (run config block "input", docs/config.md#run-config): its size cap and
// how long a hole in its time column may be before the reader refuses to bridge it.
#include <cstdint>

#include "sideslip/formats/text_file.hpp"

namespace sideslip {

struct InputLimits {
  std::uint64_t max_log_bytes = kDefaultMaxLogBytes;  // "max_log_mib"
  // A time step longer than this many median file steps is a hole ("max_time_gap_samples").
  double max_time_gap_samples = 5.0;
  // false: a hole is an error naming its line; true: it is bridged by interpolation and reported
  // ("time_gaps": "error" | "accept").
  bool accept_time_gaps = false;
};

}  // namespace sideslip
