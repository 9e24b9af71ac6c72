// What happened in a corner episode after START, for the question "why did this play score or
// fail": the taker's kick, whether the corner receiver / pusher reached the pass
// before the defence, how the ball left its push (the pusher's action, face and speed at the
// impact, the ball's speed out and where its straight path crosses the goal line), and who ended
// the attack where. Built from each tick's engine events and the home team's robot statuses;
// written into the episode record as "trace" when the batch asks for it (corners --trace).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "agents/agents.h"
#include "engine/engine.h"
#include "messages/field_geometry.h"

namespace mslsim {

struct CornerTrace {
  struct Touch {
    double t = 0.0;  // s from START
    Team team = Team::Home;
    int id = 0;
    engine::TouchHow how = engine::TouchHow::Bounce;
    Vec2 at{};
  };
  struct Push {
    std::string
        action;  // the pusher's action at the impact (push_static, push_dynamic, pre_orient, ...)
    int face = -1;                      // housing face hit
    double v_in = 0.0;                  // m/s: the ball's speed before ...
    double v_out = 0.0;                 // ... and after the impact
    double pusher_speed = 0.0;          // m/s: the housing's speed at the contact point
    std::optional<double> goal_line_x;  // m: where the ball's path after it crosses the goal line
                                        // (none: away from it)
    bool on_target = false;             // ... between the posts
  };
  int receiver = 0;                       // the home attacker assist at START
  std::optional<Touch> kick;              // the taker's kick
  std::optional<double> pass_speed;       // m/s, the tick after the kick
  std::optional<Touch> first_after_kick;  // the first touch by anyone after the kick
  bool receiver_reached = false;          // the receiver touched the ball before any away robot did
  std::optional<Push> push;               // the receiver's first housing impact after the kick
  std::optional<Touch> last;              // the last touch before the episode ended
};

class CornerTracer {
 public:
  explicit CornerTracer(const FieldGeometry& field) : field_(field) {}
  using Statuses =
      std::array<agents::RobotStatus, kRobotsPerTeam>;  // the home team's, index id - 1
  // One tick of play after START (`since_start` s after it): the tick's engine events, the world
  // after it, and the home team's statuses.
  void see_tick(double since_start, std::span<const engine::Event> events,
                const engine::WorldState& world, const Statuses& home);
  const CornerTrace& trace() const { return trace_; }

 private:
  FieldGeometry field_;
  CornerTrace trace_;
  bool away_touched_ = false;
  bool want_pass_speed_ = false;
};

nlohmann::json trace_json(const CornerTrace& trace);

}  // namespace mslsim
