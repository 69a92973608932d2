#pragma once
// What `sideslip simulate --replay` prints (docs/validation.md, "The report"): a table (default) or one
// JSON object. A completed replay is scored per signal of replay_signals(); a replay that spun out or
// diverged is reported with the time it happened and no scores. Deterministic: same run → same bytes.
#include <string>

#include "sideslip/eval/replay_validation.hpp"
#include "sideslip/truth/truth_source.hpp"

namespace sideslip {

// What happened to the replay, and when: replay_outcome() (truth/truth_source.hpp).

// `comparison` is ignored unless the outcome is "completed".
std::string format_replay_table(const std::string& log, const ReplayedTruth& replayed,
                                const ReplayComparison& comparison);
std::string format_replay_json(const std::string& log, const ReplayedTruth& replayed,
                               const ReplayComparison& comparison);

}  // namespace sideslip
