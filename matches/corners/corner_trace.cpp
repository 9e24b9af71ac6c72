#include "matches/corners/corner_trace.h"

#include <cmath>

namespace mslsim {

using nlohmann::json;

void CornerTracer::see_tick(double since_start, std::span<const engine::Event> events,
                            const engine::WorldState& world, const Statuses& home) {
  CornerTrace& tr = trace_;
  if (tr.receiver == 0)
    for (int id = 1; id <= kRobotsPerTeam; ++id)
      if (home[static_cast<std::size_t>(id - 1)].role == agents::Role::AttackerAssist)
        tr.receiver = id;
  if (want_pass_speed_) {
    tr.pass_speed = std::hypot(world.ball.vx, world.ball.vy);
    want_pass_speed_ = false;
  }
  for (const engine::Event& e : events) {
    if (e.kind == engine::EventKind::Touch) {
      const CornerTrace::Touch touch{since_start, e.team, e.id, e.how, {e.x, e.y}};
      tr.last = touch;
      if (!tr.kick) {
        if (e.team == Team::Home && e.how == engine::TouchHow::Kick) {
          tr.kick = touch;
          want_pass_speed_ = true;
        }
        continue;
      }
      if (!tr.first_after_kick) tr.first_after_kick = touch;
      if (e.team == Team::Away) away_touched_ = true;
      if (e.team == Team::Home && e.id == tr.receiver && !away_touched_) tr.receiver_reached = true;
    } else if (e.kind == engine::EventKind::Impact && tr.kick && !tr.push && e.team == Team::Home &&
               e.id == tr.receiver) {
      // The receiver's housing met the pass: how the ball left it.
      CornerTrace::Push p;
      p.action = std::string(agents::to_string(home[static_cast<std::size_t>(e.id - 1)].action));
      p.face = e.face;
      p.v_in = std::hypot(e.v_before.x, e.v_before.y);
      p.v_out = std::hypot(e.v_after.x, e.v_after.y);
      p.pusher_speed = std::hypot(e.v_surface.x, e.v_surface.y);
      const double goal_y = field_.half_length();
      if (e.v_after.y > 1e-9) {
        const double x = e.x + e.v_after.x * (goal_y - e.y) / e.v_after.y;
        p.goal_line_x = x;
        p.on_target = std::abs(x) < 0.5 * field_.goal_width;
      }
      tr.push = p;
    }
  }
}

namespace {

json touch_json(const CornerTrace::Touch& t) {
  return {{"t", t.t},    {"team", std::string(to_string(t.team))},
          {"id", t.id},  {"how", std::string(engine::to_string(t.how))},
          {"x", t.at.x}, {"y", t.at.y}};
}

}  // namespace

json trace_json(const CornerTrace& tr) {
  json j = {{"receiver", tr.receiver}, {"receiver_reached", tr.receiver_reached}};
  if (tr.kick) j["kick"] = touch_json(*tr.kick);
  if (tr.pass_speed) j["pass_speed"] = *tr.pass_speed;
  if (tr.first_after_kick) j["first_after_kick"] = touch_json(*tr.first_after_kick);
  if (tr.push) {
    const CornerTrace::Push& p = *tr.push;
    j["push"] = {{"action", p.action},
                 {"face", p.face},
                 {"v_in", p.v_in},
                 {"v_out", p.v_out},
                 {"pusher_speed", p.pusher_speed},
                 {"on_target", p.on_target}};
    j["push"]["goal_line_x"] = p.goal_line_x ? json(*p.goal_line_x) : json(nullptr);
  }
  if (tr.last) j["last_touch"] = touch_json(*tr.last);
  return j;
}

}  // namespace mslsim
