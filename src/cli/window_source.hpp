#pragma once
// How the messages of `run` and `identify` name where a time window's bounds came from: "--from/--to"
// when the flags gave every bound, "key 'window'" when the run config did, else each bound's source
// ("--from and key 'window.end_s'"): a config's end_s outside the log is not blamed on --from.
#include <string>

#include "sideslip/eval/time_window.hpp"

namespace sideslip {

std::string window_source(const TimeWindow& window, bool from_flag, bool to_flag);

}  // namespace sideslip
