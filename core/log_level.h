// How much a fleet process says on its log (mcsp-agent, mcsp-solver, mcsp-coordinator; mcsp-plan
// hands its level to the fleet it starts). kWarning: what an operator must act on (refused or
// malformed samples, strangers, unanswered requests, lost workers); kInfo (the default) adds the
// process's life and the pool's (ready, plans loaded and ended, workers joining and leaving,
// requests moved); kDebug adds a line per solve.
#pragma once

namespace mcsp {

enum class LogLevel { kWarning, kInfo, kDebug };

// "warning", "info" or "debug", as --log-level spells it.
inline const char* ToString(LogLevel level) {
  return level == LogLevel::kWarning ? "warning" : level == LogLevel::kDebug ? "debug" : "info";
}

}  // namespace mcsp
