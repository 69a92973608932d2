#include "window_source.hpp"

#include <fmt/format.h>

namespace sideslip {

std::string window_source(const TimeWindow& window, bool from_flag, bool to_flag) {
  const bool start_from_config = !from_flag && window.start_s.has_value();
  const bool end_from_config = !to_flag && window.end_s.has_value();
  if (!start_from_config && !end_from_config) return from_flag || to_flag ? "--from/--to" : "key 'window'";
  if (!from_flag && !to_flag) return "key 'window'";
  // One bound from a flag, the other from the config.
  return from_flag ? "--from and key 'window.end_s'" : "key 'window.start_s' and --to";
}

}  // namespace sideslip
