// A part of the team agent, as an action of MRA-components is (docs/design.md §1): it owns its
// state and reads its own Params (a section of AgentParams, bound in matches/config/
// agent_params.cpp); a RefBox command reaches it as a PhaseEvent (agents/game_phase.h) it
// interprets itself (reset); each tick it reads the TeamView as const and returns its intent with
// a status (running, passed or failed) and diagnostics that name what it decided. The team agent
// (agents/team_agent.cpp) orders the parts and never writes into their state.
#pragma once

#include <cstdint>
#include <string_view>

namespace mslsim::agents {

enum class PartStatus : std::uint8_t {
  Running,  // still at it
  Passed,   // done what it was for this tick (a kick went, a push ended as planned)
  Failed,   // gave up (the reason says why)
};
inline std::string_view to_string(PartStatus s) {
  switch (s) {
    case PartStatus::Running: return "running";
    case PartStatus::Passed: return "passed";
    case PartStatus::Failed: return "failed";
  }
  return "running";
}

// What a part decided on a tick, for the log and the tests: static names, "" = nothing new.
struct PartDiagnostics {
  int robot = 0;             // for whom (0 = the team)
  std::string_view decided;  // what it decided ("push", "pass", "kick_seen", an action's name)
  std::string_view reason;   // why it passed or failed
};

template <class Intent>
struct PartTick {
  Intent intent{};
  PartStatus status = PartStatus::Running;
  PartDiagnostics diag;
};

// A RefBox command as a part hears it (agents/game_phase.h).
struct PhaseEvent;

}  // namespace mslsim::agents
