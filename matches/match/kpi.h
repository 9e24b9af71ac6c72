// Key performance indicators of a match per team, like those MSL teams compute from their
// RefBox and worldmodel logs: shots (on target), passes (completed), pushes (scored), ball
// possession, set pieces by kind, fouls and distance driven. One collector, fed after every
// step of the match loop with what that step produced (engine events, referee events, the
// robots' truth and, when the ball was touched, the touching robots' actions). Definitions
// (docs/tournament.md):
//  - A touch is an engine Touch event (kick, push, capture, bounce). Consecutive touches by one
//    robot are one contact.
//  - A push: a robot whose action is push_static or push_dynamic touches the ball (a new
//    contact). Every push is also a shot (the push is aimed at the goal, thesis §3.3).
//  - A shot: a push, or a kick by a robot doing turn_and_shoot or lob_shot. On target when the
//    ball next enters the opponents' goal (under the crossbar, valid or not) or is next touched
//    by the opponents' goalkeeper; off target when another robot touches it first, it leaves
//    the field, or play stops (any RefBox command).
//  - A pass: a kick by a robot doing pass, push_pass or lob_pass. Completed when the next robot
//    other than the passer to touch the ball is a team-mate who controls it: a capture by its
//    ball handler, or a touch while it does a push (the receiver of a push pass); any other
//    touch, the ball out or a stoppage first: not completed.
//  - A push scored: the pusher's team is credited a valid goal whose scorer is the pusher, with
//    no other robot touching the ball between the push and the goal.
//  - Possession: every step of play (play mode `play` at the end of the step) goes to the team
//    of the last touch, if the ball was touched since the last RefBox command; the share is a
//    team's possession time over both teams'.
//  - Set pieces: the RefBox set-piece commands given to the team (kick-off, free kick, goal
//    kick, throw-in, corner, penalty); fouls: the referee's fouls by the team's robots.
//  - Distance: the path length of each of the team's robots' centres, summed over the steps of
//    the whole match (robots placed by a set-up are not moved by the loop, so every step's
//    displacement is driven).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "agents/agents.h"
#include "engine/engine.h"
#include "referee/referee.h"

namespace mslsim {

class MatchLoop;

enum class SetPieceKind : std::uint8_t { Kickoff, FreeKick, GoalKick, ThrowIn, Corner, Penalty };
inline constexpr int kSetPieceKinds = 6;
std::string_view to_string(SetPieceKind k);  // "kickoff", "free_kick", ...

struct TeamKpis {
  int goals = 0;
  int shots = 0;
  int shots_on_target = 0;
  int passes = 0;
  int passes_completed = 0;
  int pushes = 0;
  int pushes_scored = 0;
  double possession_s = 0.0;
  std::array<int, kSetPieceKinds> set_pieces{};
  int fouls = 0;
  double distance_m = 0.0;
};

struct MatchKpis {
  TeamKpis home, away;
  TeamKpis& of(Team t) { return t == Team::Home ? home : away; }
  const TeamKpis& of(Team t) const { return t == Team::Home ? home : away; }
};

// What one step of the loop produced.
struct KpiStep {
  double t = 0.0;  // simulated time at the end of the step
  referee::PlayMode play_mode = referee::PlayMode::Stopped;  // at the end of the step
  std::span<const engine::RobotState> robots;                // the truth, any order
  std::span<const engine::Event> engine_events;              // in order
  std::span<const referee::RefereeEvent> referee_events;     // in order, after the engine's
  // The action of robot (team, id) at index (team == Home ? 0 : 5) + id - 1; read for touches.
  std::array<agents::ActionKind, 2 * kRobotsPerTeam> actions{};
};

class KpiCollector {
 public:
  explicit KpiCollector(int goalkeeper_id) : goalkeeper_id_(goalkeeper_id) {}
  void on_step(const KpiStep& step);
  const MatchKpis& kpis() const { return kpis_; }

 private:
  struct Contact {
    Team team = Team::Home;
    int id = 0;
    friend bool operator==(const Contact&, const Contact&) = default;
  };
  enum class Pending : std::uint8_t { None, Shot, Pass };

  void on_touch(const engine::Event& e, agents::ActionKind action);
  void on_goal_entered(const engine::Event& e);
  void on_referee(const referee::RefereeEvent& e);
  void drop_pending() { pending_ = Pending::None; }

  int goalkeeper_id_;
  MatchKpis kpis_;
  std::optional<Contact> last_touch_;
  Pending pending_ = Pending::None;
  Contact pending_by_;
  bool pending_push_ = false;
  std::optional<Contact> goal_from_push_;  // a push that entered the goal this step
  std::optional<double> last_t_;
  std::array<std::optional<std::array<double, 2>>, 2 * kRobotsPerTeam> last_pos_{};
};

// The loop's last step as a KpiStep (the actions only when the ball was touched).
KpiStep kpi_step(const MatchLoop& loop);

// {"shots", "shots_on_target", "passes", "passes_completed", "pushes", "pushes_scored",
//  "possession_s", "possession_share", "set_pieces": {kind: n}, "fouls", "distance_m"}; the
// share is of both teams' possession time (0 when neither had any). The goals are the game
// record's own (home_goals, away_goals).
nlohmann::json kpi_json(const TeamKpis& team, const TeamKpis& opponent);

}  // namespace mslsim
