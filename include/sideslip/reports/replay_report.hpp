#pragma once
// What `sideslip simulate --replay` prints (docs/validation.md, "The report"): a table (default) or one
// JSON object. A completed replay is scored per signal of replay_signals(); a replay that spun out or
// diverged is reported with the time it happened and no scores. Deterministic: same run → same bytes.
#include <string>

#include "sideslip/eval/replay_validation.hpp"
#include "sideslip/truth/truth_source.hpp"

namespace sideslip {

// What happened to the replay, and when (log clock, s).
struct ReplayOutcome {
  std::string status;  // "completed", "spun_out" or "diverged"
  double at_s = 0.0;   // the time the replay ended
};
ReplayOutcome replay_outcome(const ReplayedTruth& replayed);

// `comparison` is ignored unless the outcome is "completed".
std::string format_replay_table(const std::string& log, const ReplayedTruth& replayed,
                                const ReplayComparison& comparison);
std::string format_replay_json(const std::string& log, const ReplayedTruth& replayed,
                               const ReplayComparison& comparison);

}  // namespace sideslip
