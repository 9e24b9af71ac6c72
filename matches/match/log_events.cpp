#include "matches/match/log_events.h"

namespace mslsim {

using nlohmann::json;

namespace {

std::string_view line_name(engine::Line l) { return l == engine::Line::Touch ? "touch" : "goal"; }

json team_or_null(const std::optional<Team>& t) {
  return t ? json(std::string(to_string(*t))) : json(nullptr);
}

json robot_ref_json(const std::optional<referee::RobotRef>& r) {
  if (!r) return nullptr;
  return {{"team", std::string(to_string(r->team))}, {"id", r->id}};
}

json vec_json(const Vec2& v) { return json::array({v.x, v.y}); }

}  // namespace

json ball_json(const engine::BallState& b) {
  return {{"x", b.x}, {"y", b.y}, {"z", b.z}, {"vx", b.vx}, {"vy", b.vy}, {"vz", b.vz}};
}

json robot_json(const engine::RobotState& r, const agents::RobotStatus* status) {
  json j = {{"team", std::string(to_string(r.team))},
            {"id", r.id},
            {"x", r.x},
            {"y", r.y},
            {"theta", r.theta},
            {"vx", r.vx},
            {"vy", r.vy},
            {"omega", r.omega},
            {"has_ball", r.has_ball}};
  j["role"] = status ? std::string(agents::role_name(*status)) : std::string();
  j["action"] = status ? std::string(agents::to_string(status->action)) : std::string();
  return j;
}

json referee_event_json(const referee::RefereeEvent& e,
                        const std::optional<GoalLineCrossing>& crossing) {
  using referee::RefereeEventKind;
  json j = {{"t", e.t}, {"kind", std::string(to_string(e.kind))}};
  switch (e.kind) {
    case RefereeEventKind::Refbox: {
      j["command"] = std::string(to_string(e.command.kind));
      j["team"] = team_or_null(e.command.team);
      j["ball"] = ball_json(e.ball);
      json robots = json::array();
      for (const auto& r : e.robots)
        if (r.active) robots.push_back(robot_json(r, nullptr));
      for (auto& r : robots) {  // a snapshot of positions: roles belong to frames
        r.erase("role");
        r.erase("action");
      }
      j["robots"] = std::move(robots);
      if (e.places_ball) j["placed"] = {{"x", e.command.ball.x}, {"y", e.command.ball.y}};
      break;
    }
    case RefereeEventKind::Out:
      j["line"] = std::string(line_name(e.line));
      j["x"] = e.x;
      j["y"] = e.y;
      j["last_touch"] = robot_ref_json(e.robot);
      break;
    case RefereeEventKind::Goal:
      j["team"] = team_or_null(e.team);
      j["scorer"] = robot_ref_json(e.robot);
      j["own_goal"] = e.robot && e.team && e.robot->team != *e.team;
      j["valid"] = e.valid;
      if (!e.valid) j["reason"] = std::string(to_string(e.reason));
      j["x"] = crossing ? crossing->x : e.x;
      j["y"] = crossing ? crossing->y : e.y;
      j["z"] = crossing ? json(crossing->z) : json(nullptr);
      j["t_cross"] = crossing ? json(crossing->t) : json(nullptr);
      break;
    case RefereeEventKind::Foul:
      j["team"] = team_or_null(e.robot ? std::optional<Team>(e.robot->team) : e.team);
      j["id"] = e.robot ? json(e.robot->id) : json(nullptr);
      j["rule"] = std::string(to_string(e.rule));
      j["x"] = e.x;
      j["y"] = e.y;
      break;
    case RefereeEventKind::SetPieceTaken:
      j["team"] = team_or_null(e.team);
      j["id"] = e.robot ? json(e.robot->id) : json(nullptr);
      j["by_timeout"] = e.by_timeout;
      break;
    case RefereeEventKind::TooClose:
      j["team"] = team_or_null(e.team);
      j["ids"] = e.ids;
      break;
  }
  return j;
}

std::string_view logged_touch_how(const engine::Event& e, bool pushing) {
  if (e.how == engine::TouchHow::Push || e.how == engine::TouchHow::Bounce)
    return pushing ? "push" : "bounce";
  return engine::to_string(e.how);
}

json touch_event_json(const engine::Event& e, bool pushing) {
  json j = {{"t", e.t},
            {"kind", "touch"},
            {"team", std::string(to_string(e.team))},
            {"id", e.id},
            {"how", std::string(logged_touch_how(e, pushing))},
            {"x", e.x},
            {"y", e.y}};
  if (e.face >= 0) j["face"] = e.face;
  return j;
}

json impact_event_json(const engine::Event& e, bool pushing) {
  // The ball's velocity relative to the moving surface, along the outward normal n and the
  // tangent (n turned +90 deg): the parts the restitution law acts on (docs/design.md §3).
  const Vec2 tangent{-e.normal.y, e.normal.x};
  const auto along = [&](const Vec2& v, const Vec2& axis) {
    return (v.x - e.v_surface.x) * axis.x + (v.y - e.v_surface.y) * axis.y;
  };
  return {{"t", e.t},
          {"kind", "impact"},
          {"team", std::string(to_string(e.team))},
          {"id", e.id},
          {"face", e.face},
          {"how", std::string(logged_touch_how(e, pushing))},
          {"x", e.x},
          {"y", e.y},
          {"v_in", vec_json(e.v_before)},
          {"v_out", vec_json(e.v_after)},
          {"v_surface", vec_json(e.v_surface)},
          {"normal", vec_json(e.normal)},
          {"v_in_n", along(e.v_before, e.normal)},
          {"v_in_t", along(e.v_before, tangent)},
          {"v_out_n", along(e.v_after, e.normal)},
          {"v_out_t", along(e.v_after, tangent)}};
}

json decision_event_json(Team team, const agents::DecisionEvent& e) {
  json j = {{"t", e.t},
            {"kind", e.kind == agents::DecisionEvent::Kind::Role ? "role" : "action"},
            {"team", std::string(to_string(team))},
            {"id", e.id},
            {"from", std::string(e.from)},
            {"to", std::string(e.to)}};
  if (e.has_rankings) {
    json rankings = json::object(), weighted = json::object();
    for (int s = 0; s < agents::kSkillCount; ++s) {
      const auto name = std::string(agents::to_string(static_cast<agents::Skill>(s)));
      rankings[name] = e.rankings[static_cast<std::size_t>(s)];
      weighted[name] = e.weighted[static_cast<std::size_t>(s)];
    }
    j["rankings"] = std::move(rankings);
    j["weighted"] = std::move(weighted);
  }
  return j;
}

json push_plan_event_json(Team team, const agents::PushPlanEvent& p) {
  return {{"t", p.t},
          {"kind", "push_plan"},
          {"team", std::string(to_string(team))},
          {"id", p.id},
          {"action", std::string(agents::to_string(p.action))},
          {"poi", vec_json(p.poi)},
          {"phi_s", p.phi_s},
          {"target", vec_json(p.target)},
          {"v1", vec_json(p.v1)},
          {"vr", vec_json(p.vr)},
          {"v2", vec_json(p.v2)},
          {"t_ball_to_poi", p.t_ball_to_poi},
          {"face", p.face}};
}

}  // namespace mslsim
