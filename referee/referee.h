// The referee of mslsim (docs/design.md §3b): reads the engine's truth after every step and runs
// the game like an MSL referee with a RefBox — play modes, set pieces with their placement and
// distances, goals, out of play and fouls. Every decision is a RefereeEvent, which the match
// log writes as an `event` line (docs/design.md §5).
//
// Use: construct with the parameters (matches/config/referee_params.h fills them from the
// configuration) and the field; call begin_match() (or begin_set_piece() for an episode that
// starts at a set piece), then update() once per tick after world.step(). Agents receive
// last_command() / set_piece().
//
// The rule logic lives in small pure functions (referee/rules.h), one file per concept; this
// class only sequences them.
//
// Choices where the rules leave room (see also matches/config/referee.json):
// - Before START nothing a robot does counts; a ball moved further than the placement
//   tolerance is put back on its spot with START.
// - After START the first robot of the taking team to touch the ball is the kicker; it may
//   touch it again until the free ball has moved 0.5 m (in play). A touch by any other robot
//   also puts the ball in play. After that, the kicker's next touch before any other robot's
//   is a double touch (FIFA Law 13.3).
// - Distances are robot centre to ball centre; areas and halves use the robot centre.
// - The teams do not change ends at half time (docs/design.md §2: home always attacks +y).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "engine/engine.h"
#include "messages/field_geometry.h"
#include "messages/messages.h"

namespace mslsim::referee {

// Filled from the `referee.*` configuration keys (matches/config/referee_params.cpp). The
// in-class defaults are the schema's (matches/config/referee.json, with their rulebook sources):
// RefereeParams{} is the default referee (tests/referee/test_referee_params.cpp).
struct RefereeParams {
  // Match
  double half_duration = 900.0;     // s per half (rules: 15 min)
  double half_time_break = 2.0;     // s of simulated break between HALF_TIME and SECOND_HALF
  Team first_kickoff = Team::Home;  // kicks off the first half; the other team the second
  // Set-piece sequence: STOP, (stop_duration) set-piece command, positioning, START
  double stop_duration = 1.0;         // s between STOP and the set-piece command
  double positioning_min_time = 0.5;  // s at least between the set-piece command and START
  double positioning_time = 10.0;     // s at most; START then even if robots are too close
  double placement_tolerance = 0.1;   // m; a ball moved further before START is placed again
  double placed_speed = 0.2;          // m/s; START only once every robot is slower (placed)
  double placed_hold = 0.25;          // s the robots must have stayed placed before START
  // Distances from the ball at a set piece (robot centre to ball centre)
  double opponent_distance = 3.0;      // m (rules: 3 m)
  double teammate_distance = 2.0;      // m, the taker's team-mates (rules: 2 m)
  double dropped_ball_distance = 1.0;  // m, everyone (rules: 1 m)
  // Ball in play
  double in_play_distance = 0.5;  // m the ball must move freely after START (rules: 0.5 m)
  double kick_limit = 7.0;        // s after START without a kick: in play anyway (rules: 7 s)
  // Stuck game: the ball must move stuck_distance within stuck_time, else a dropped ball
  double stuck_time = 10.0;     // s
  double stuck_distance = 0.5;  // m
  // Ball handling (rules: 1/3 of the diameter, 3 m, 2 m backwards, 1 s at standstill)
  double max_intrusion_fraction =
      1.0 / 3.0;                      // of the ball diameter inside the housing's convex hull
  double max_dribble_distance = 3.0;  // m from where the ball was caught
  double max_backward_dribble = 2.0;  // m against the robot's heading from the catch point
  double max_hold_still_time = 1.0;   // s holding the ball at standstill
  double still_speed = 0.1;           // m/s below which a robot stands still
  double still_omega = 0.2;           // rad/s below which a robot does not turn
  // Other fouls
  double charging_closing_speed = 1.5;  // m/s; a robot contact closing faster is charging
  double area_violation_time = 1.0;     // s a penalty-area / goal-area violation may last
  // Placement
  double restart_spot_x = 3.5;      // m, |x| of the restart spots on the penalty-mark lines
  double corner_ball_inset = 0.25;  // m of the ball centre from both lines inside the corner arc
  // Who is the goalkeeper (robot id 1..5 of each team)
  int goalkeeper_id = 1;
};

enum class PlayMode : std::uint8_t { Stopped, SetPiece, Play, HalfTime, Ended };

constexpr std::string_view to_string(PlayMode m) {
  switch (m) {
    case PlayMode::Stopped: return "stopped";
    case PlayMode::SetPiece: return "set_piece";
    case PlayMode::Play: return "play";
    case PlayMode::HalfTime: return "half_time";
    case PlayMode::Ended: return "ended";
  }
  return "?";
}

enum class FoulRule : std::uint8_t {
  BallInHull,          // more than 1/3 of the ball's diameter inside the housing's hull
  DribbleDistance,     // dribbled more than 3 m from where the ball was caught
  DribbleBackwards,    // dribbled more than 2 m backwards
  HoldingStill,        // held the ball at standstill for more than 1 s
  Charging,            // drove into an opponent faster than the closing-speed threshold
  PenaltyAreaCrowded,  // a second non-goalkeeper robot in its own penalty area
  GoalAreaIntrusion,   // a robot in the opponents' goal area
  DoubleTouch,         // the kicker touched the ball again before another robot did
};

constexpr std::string_view to_string(FoulRule r) {
  switch (r) {
    case FoulRule::BallInHull: return "ball_in_hull";
    case FoulRule::DribbleDistance: return "dribble_distance";
    case FoulRule::DribbleBackwards: return "dribble_backwards";
    case FoulRule::HoldingStill: return "holding_still";
    case FoulRule::Charging: return "charging";
    case FoulRule::PenaltyAreaCrowded: return "penalty_area_crowded";
    case FoulRule::GoalAreaIntrusion: return "goal_area_intrusion";
    case FoulRule::DoubleTouch: return "double_touch";
  }
  return "?";
}

enum class GoalInvalidReason : std::uint8_t { None, Indirect, ShooterOwnHalf, OverCrossbar };

constexpr std::string_view to_string(GoalInvalidReason r) {
  switch (r) {
    case GoalInvalidReason::None: return "";
    case GoalInvalidReason::Indirect: return "indirect";
    case GoalInvalidReason::ShooterOwnHalf: return "shooter_own_half";
    case GoalInvalidReason::OverCrossbar: return "over_crossbar";
  }
  return "?";
}

enum class RefereeEventKind : std::uint8_t { Refbox, Out, Goal, Foul, SetPieceTaken, TooClose };

constexpr std::string_view to_string(RefereeEventKind k) {
  switch (k) {
    case RefereeEventKind::Refbox: return "refbox";
    case RefereeEventKind::Out: return "out";
    case RefereeEventKind::Goal: return "goal";
    case RefereeEventKind::Foul: return "foul";
    case RefereeEventKind::SetPieceTaken: return "set_piece_taken";
    case RefereeEventKind::TooClose: return "too_close";
  }
  return "?";
}

struct RobotRef {
  Team team = Team::Home;
  int id = 0;
  friend bool operator==(const RobotRef&, const RobotRef&) = default;
};

// One decision of the referee; the log's `event` line (docs/design.md §5). Which fields are
// meaningful depends on `kind`:
//   refbox          command (kind, team, placed ball, t), places_ball, ball + robots snapshot
//   out             line, x, y (where it crossed), robot = last touch (empty if none)
//   goal            team = credited, robot = scorer, valid, reason, x, y
//   foul            team, robot = offender, rule, x, y (where it happened)
//   set_piece_taken team = taking team (empty at a dropped ball), robot = kicker (empty when
//                   the ball came into play by the 7 s limit), by_timeout
//   too_close       team, ids (robots still too close when START was given at the end of
//                   the positioning time)
struct RefereeEvent {
  RefereeEventKind kind = RefereeEventKind::Refbox;
  double t = 0.0;
  // refbox
  RefboxCommand command;
  bool places_ball = false;  // the referee placed the ball at command.ball with this command
  engine::BallState ball;    // the ball at this instant (after placement)
  std::vector<engine::RobotState> robots;  // all robots at this instant
  // out / goal / foul / set_piece_taken / too_close
  std::optional<Team> team;
  std::optional<RobotRef> robot;
  engine::Line line = engine::Line::Touch;
  double x = 0.0, y = 0.0;
  bool valid = false;
  GoalInvalidReason reason = GoalInvalidReason::None;
  FoulRule rule = FoulRule::BallInHull;
  std::vector<int> ids;
  bool by_timeout = false;
};

// A restart the referee calls: the set-piece command, the team it is for, where the ball goes.
struct Restart {
  RefboxCommandKind kind = RefboxCommandKind::Kickoff;
  std::optional<Team> team;  // empty at a dropped ball
  Vec2 ball;
};

struct Score {
  int home = 0;
  int away = 0;
  int of(Team t) const { return t == Team::Home ? home : away; }
  friend bool operator==(const Score&, const Score&) = default;
};

class Referee {
 public:
  // Throws std::invalid_argument when the parameters are unusable (e.g. goalkeeper id not 1..5).
  Referee(const RefereeParams& params, const FieldGeometry& field, double ball_radius);
  Referee(const RefereeParams& params, const engine::EngineParams& engine);

  // ---- pure core: decisions from value inputs; a refbox event with places_ball asks the
  // caller to put the ball at command.ball (the World overloads below do it) ----
  // FIRST_HALF, then KICKOFF for params.first_kickoff with the ball on the centre mark.
  std::span<const RefereeEvent> begin_match(const engine::WorldState& state);
  // Episode start directly at a set piece (STOP is implied): the set-piece command with the
  // ball at `ball`, then positioning and START as usual. The robots' poses are the caller's.
  // An episode has no match clock (no HALF_TIME / END_GAME): the caller ends it.
  std::span<const RefereeEvent> begin_set_piece(const engine::WorldState& state,
                                                RefboxCommandKind kind, std::optional<Team> team,
                                                Vec2 ball);
  // Once per tick after the step: the truth and the step's events.
  std::span<const RefereeEvent> update(const engine::WorldState& state,
                                       std::span<const engine::Event> events);

  // ---- with the engine: the same, and the ball is placed in the world ----
  std::span<const RefereeEvent> begin_match(engine::World& world);
  std::span<const RefereeEvent> begin_set_piece(engine::World& world, RefboxCommandKind kind,
                                                std::optional<Team> team, Vec2 ball);
  std::span<const RefereeEvent> update(engine::World& world);

  PlayMode play_mode() const { return mode_; }
  // The newest command: what the agents receive.
  const RefboxCommand& last_command() const { return last_command_; }
  // The set piece being prepared or taken (from its command until the ball is in play).
  std::optional<RefboxCommand> set_piece() const { return set_piece_; }
  // The team taking the current set piece (empty at a dropped ball or in open play).
  std::optional<Team> taker_team() const;
  bool ball_in_play() const { return mode_ == PlayMode::Play && taken_; }
  Score score() const { return score_; }
  int half() const { return half_; }
  std::optional<RobotRef> last_touch() const;
  const RefereeParams& params() const { return params_; }
  const FieldGeometry& field() const { return field_; }

 private:
  struct RobotTrack {
    bool holding = false;
    Vec2 catch_point;
    std::optional<double> still_since;
    std::optional<double> in_own_penalty_area_since;
    std::optional<double> in_opponent_goal_area_since;
  };
  struct TouchRecord {
    RobotRef robot;
    Vec2 robot_position;
    double t = 0.0;
  };

  void clear_output();
  void emit_command(const engine::WorldState& s, RefboxCommandKind kind, std::optional<Team> team,
                    std::optional<Vec2> placed_ball);
  void call_restart(const engine::WorldState& s, const Restart& r);  // STOP now, command later
  void give_set_piece(const engine::WorldState& s, const Restart& r);
  void give_start(const engine::WorldState& s);
  bool ball_displaced(const engine::WorldState& s) const;
  void end_half(const engine::WorldState& s);
  void update_set_piece(const engine::WorldState& s);
  void update_play(const engine::WorldState& s, std::span<const engine::Event> events);
  bool handle_touch(const engine::WorldState& s, const engine::Event& e);
  bool continuous_checks(const engine::WorldState& s);
  void foul(const engine::WorldState& s, RobotRef offender, FoulRule rule, Vec2 where);
  void apply_placements(engine::World& world) const;
  RobotTrack& track(Team team, int id);

  RefereeParams params_;
  FieldGeometry field_;
  double ball_radius_ = 0.0;

  PlayMode mode_ = PlayMode::Stopped;
  RefboxCommand last_command_;
  std::optional<RefboxCommand> set_piece_;
  std::vector<RefereeEvent> out_;
  Score score_;
  int half_ = 0;
  double half_start_ = 0.0;
  bool match_clock_ = false;  // false after begin_set_piece(): an episode has no halves

  // Stopped / half time
  std::optional<Restart> pending_;
  double pending_at_ = 0.0;
  // Set piece and the restart being played
  double positioning_start_ = 0.0;
  std::optional<double> placed_since_;  // since when the distances hold and every robot stands
  Vec2 spot_;
  double start_t_ = 0.0;
  Vec2 start_ball_;  // where the ball lay at START
  bool taken_ = false;
  std::optional<Team> restart_team_;
  bool restart_direct_ = false;  // a penalty may score directly (FIFA Law 14)
  std::optional<RobotRef> kicker_;
  bool kicker_alone_ = true;        // no robot but the kicker touched since it took the kick
  std::vector<RobotRef> touchers_;  // distinct robots that touched since START
  std::optional<TouchRecord> last_touch_;
  // Play
  Vec2 progress_point_;
  double progress_t_ = 0.0;
  RobotTrack tracks_[2 * kRobotsPerTeam];
  std::optional<double> crowded_since_[2];
  std::vector<engine::RobotState> previous_robots_;  // the last tick's robots (charging)
};

}  // namespace mslsim::referee
