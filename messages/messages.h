// The messages that cross between engine, referee and agents (docs/design.md §1).
// Plain value types, header-only target `messages`: the only thing agents share with the
// engine and the referee. Global frame (docs/design.md §2): origin at the centre spot, +y towards
// the away team's goal, x across, angles counter-clockwise from +x, SI units.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace mslsim {

enum class Team : std::uint8_t { Home = 0, Away = 1 };

constexpr Team other(Team t) { return t == Team::Home ? Team::Away : Team::Home; }
constexpr std::string_view to_string(Team t) { return t == Team::Home ? "home" : "away"; }
constexpr int kRobotsPerTeam = 5;

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // heading of the robot's front (ball-handler mouth), rad
};

// ---- engine -> agent ------------------------------------------------------------------------

// One robot as seen by a vision frame.
struct ObservedRobot {
  Team team = Team::Home;
  int id = 0;  // 1..5; for opponents a tracking id that stays stable while seen
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // only meaningful for team-mates (opponents' heading is not observed)
};

// What one robot perceives, captured at `t_capture` and delivered `latency` later.
// Ball spin is never observed (docs/design.md §3). Self state comes from localisation + encoders.
struct Observation {
  double t_capture = 0.0;  // simulated time the frame describes, s
  Team team = Team::Home;
  int id = 0;
  Pose self;                // noisy localisation
  Vec2 self_velocity;       // encoder velocity, global frame, m/s
  double self_omega = 0.0;  // rad/s
  bool has_ball = false;    // ball-handler sensor
  bool ball_seen = false;
  Vec2 ball;                          // noisy ball position (ground projection), m
  double ball_z = 0.0;                // estimated ball height, m (0 when rolling)
  std::vector<ObservedRobot> robots;  // everyone else in range, both teams
};

// ---- agent -> engine ------------------------------------------------------------------------

// Velocity set-point in the robot's own frame (x forward towards the mouth, y to the left),
// as a real omni-wheel base takes it. The engine applies its own velocity, acceleration and
// rotation limits to whatever is commanded.
struct DriveCommand {
  double vx = 0.0;         // m/s, forward
  double vy = 0.0;         // m/s, left
  double omega = 0.0;      // rad/s, counter-clockwise
  bool handler_on = true;  // ball handler active (captures and holds)
  // Kick: fired once when `kick` is true and the ball is in the mouth (or within reach).
  bool kick = false;
  double kick_speed = 0.0;      // m/s, ball speed leaving the kicker
  double kick_lob_angle = 0.0;  // rad above the floor; 0 = flat shot
};

// ---- referee -> agents ----------------------------------------------------------------------

// RefBox command names (RoboCup-MSL RefBox).
enum class RefboxCommandKind : std::uint8_t {
  Stop,
  Start,
  Kickoff,
  Freekick,
  Goalkick,
  Throwin,
  Corner,
  Penalty,
  DropBall,
  Goal,
  FirstHalf,
  HalfTime,
  SecondHalf,
  EndGame,
};

constexpr std::string_view to_string(RefboxCommandKind k) {
  switch (k) {
    case RefboxCommandKind::Stop: return "STOP";
    case RefboxCommandKind::Start: return "START";
    case RefboxCommandKind::Kickoff: return "KICKOFF";
    case RefboxCommandKind::Freekick: return "FREEKICK";
    case RefboxCommandKind::Goalkick: return "GOALKICK";
    case RefboxCommandKind::Throwin: return "THROWIN";
    case RefboxCommandKind::Corner: return "CORNER";
    case RefboxCommandKind::Penalty: return "PENALTY";
    case RefboxCommandKind::DropBall: return "DROP_BALL";
    case RefboxCommandKind::Goal: return "GOAL";
    case RefboxCommandKind::FirstHalf: return "FIRST_HALF";
    case RefboxCommandKind::HalfTime: return "HALF_TIME";
    case RefboxCommandKind::SecondHalf: return "SECOND_HALF";
    case RefboxCommandKind::EndGame: return "END_GAME";
  }
  return "?";
}

struct RefboxCommand {
  RefboxCommandKind kind = RefboxCommandKind::Stop;
  std::optional<Team> team;  // the team a set piece is for; empty for STOP, START, DROP_BALL, ...
  Vec2 ball;                 // where the referee placed the ball for a set piece
  double t = 0.0;            // simulated time of the command, s
};

}  // namespace mslsim
