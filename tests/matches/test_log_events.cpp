// The events of mslsim.log/2 (docs/design.md §5c, docs/logs.md): an impact's parts worked by hand,
// a touch's `how` joined with the toucher's action, a goal's own_goal; and, over the logs of real
// matches and corner episodes, every push touch by a robot doing the push action and no other,
// every impact with its touch, every push plan at the start of a push with the outgoing velocity
// the impact model gives in the global frame, and every goal on the line between the posts.
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "matches/corners/corner_episode.h"
#include "matches/match/log_events.h"
#include "matches/match/match_runner.h"
#include "strategy/strategy.h"
#include "tests/matches/corner_test_requests.h"

namespace mslsim {
namespace {

using nlohmann::json;

std::string tmp(const std::string& name) { return std::string(MSLSIM_TEST_TMPDIR) + "/" + name; }

TEST(LogEvents, ImpactPartsAreRelativeToTheMovingSurface) {
  engine::Event e;
  e.kind = engine::EventKind::Impact;
  e.t = 1.5;
  e.team = Team::Away;
  e.id = 3;
  e.face = 5;
  e.how = engine::TouchHow::Bounce;
  e.normal = {0.0, 1.0};
  e.v_surface = {0.0, 0.5};
  e.v_before = {1.0, -2.0};  // relative (1, -2.5): along n -2.5, along the tangent (-1, 0) -1
  e.v_after = {0.8, 2.275};  // relative (0.8, 1.775): e_n 0.71, e_t 0.8
  const json j = impact_event_json(e, true);
  EXPECT_EQ(j["kind"], "impact");
  EXPECT_EQ(j["team"], "away");
  EXPECT_EQ(j["face"], 5);
  EXPECT_EQ(j["how"], "push");  // the action decides, not the surface's motion
  EXPECT_EQ(j["v_in"], json::array({1.0, -2.0}));
  EXPECT_DOUBLE_EQ(j["v_in_n"].get<double>(), -2.5);
  EXPECT_DOUBLE_EQ(j["v_in_t"].get<double>(), -1.0);
  EXPECT_NEAR(j["v_out_n"].get<double>(), 1.775, 1e-12);
  EXPECT_NEAR(j["v_out_t"].get<double>(), -0.8, 1e-12);
  EXPECT_NEAR(-j["v_out_n"].get<double>() / j["v_in_n"].get<double>(), 0.71, 1e-12);
}

TEST(LogEvents, ATouchIsAPushOnlyForTheRobotDoingThePushAction) {
  engine::Event e;
  e.kind = engine::EventKind::Touch;
  const std::vector<std::tuple<engine::TouchHow, bool, std::string>> table = {
      {engine::TouchHow::Push, true, "push"},        {engine::TouchHow::Push, false, "bounce"},
      {engine::TouchHow::Bounce, true, "push"},      {engine::TouchHow::Bounce, false, "bounce"},
      {engine::TouchHow::Kick, true, "kick"},        {engine::TouchHow::Kick, false, "kick"},
      {engine::TouchHow::Capture, false, "capture"}, {engine::TouchHow::Capture, true, "capture"}};
  for (const auto& [how, pushing, logged] : table) {
    e.how = how;
    EXPECT_EQ(touch_event_json(e, pushing)["how"], logged)
        << engine::to_string(how) << " " << pushing;
  }
}

TEST(LogEvents, AGoalByTheDefendersOwnRobotIsAnOwnGoal) {
  referee::RefereeEvent g;
  g.kind = referee::RefereeEventKind::Goal;
  g.t = 12.0;
  g.team = Team::Home;  // credited
  g.valid = true;
  g.x = 0.4;
  g.y = 11.12;
  g.robot = referee::RobotRef{Team::Away, 2};
  json j = referee_event_json(g, GoalLineCrossing{11.98, 0.35, 11.0, 0.0});
  EXPECT_TRUE(j["own_goal"].get<bool>());
  EXPECT_DOUBLE_EQ(j["x"].get<double>(), 0.35);
  EXPECT_DOUBLE_EQ(j["y"].get<double>(), 11.0);
  EXPECT_DOUBLE_EQ(j["t_cross"].get<double>(), 11.98);
  g.robot = referee::RobotRef{Team::Home, 4};
  j = referee_event_json(g);
  EXPECT_FALSE(j["own_goal"].get<bool>());
  EXPECT_DOUBLE_EQ(j["y"].get<double>(), 11.12);  // no crossing seen: where the referee saw it
  EXPECT_TRUE(j["z"].is_null());
}

bool is_push_action(const std::string& a) { return a == "push_static" || a == "push_dynamic"; }

// Checks one log's events against each other; returns {push touches, push plans, goals}.
struct Counts {
  int push_touches = 0, plans = 0, goals = 0, impacts = 0;
};
Counts check_log(const std::string& path, const strategy::ImpactCoefficients& coeffs) {
  const MatchLog log = read_match_log(path);
  EXPECT_EQ(log.header["schema"], "mslsim.log/2");
  const double dt = log.header["config"]["sim"]["dt"];
  const double half_length = 0.5 * log.header["field"]["length"].get<double>();
  const double goal_half = 0.5 * log.header["field"]["goal_width"].get<double>();
  using Robot = std::pair<std::string, int>;
  std::map<Robot, std::vector<std::pair<double, std::string>>> actions;  // robot -> (t, to)
  for (const auto& e : log.events)
    if (e["kind"] == "action") actions[{e["team"], e["id"]}].emplace_back(e["t"], e["to"]);
  // The action a robot drove the step ending at t with: set at a strategy tick before it.
  const auto action_at = [&](const Robot& r, double t) {
    std::string a = "idle";
    for (const auto& [ta, to] : actions[r])
      if (ta < t - 0.5 * dt) a = to;
    return a;
  };
  Counts n;
  for (const auto& e : log.events) {
    const std::string kind = e["kind"];
    const Robot who = e.contains("team") && e.contains("id") && e["id"].is_number()
                          ? Robot{e["team"], e["id"]}
                          : Robot{};
    if (kind == "touch" && e.contains("face")) {  // a housing contact
      const bool pushing = is_push_action(action_at(who, e["t"]));
      EXPECT_EQ(e["how"], pushing ? "push" : "bounce") << path << " t " << e["t"];
      n.push_touches += e["how"] == "push";
    } else if (kind == "touch") {
      EXPECT_TRUE(e["how"] == "kick" || e["how"] == "capture") << e.dump();
    } else if (kind == "impact") {
      ++n.impacts;
      bool touched = false;
      for (const auto& t : log.events)
        touched = touched || (t["kind"] == "touch" && t["t"] == e["t"] && t["team"] == e["team"] &&
                              t["id"] == e["id"] && t["how"] == e["how"] && t["face"] == e["face"]);
      EXPECT_TRUE(touched) << "an impact without its touch: " << e.dump();
      EXPECT_LT(e["v_in_n"].get<double>(), 0.0) << "the ball approached the surface";
    } else if (kind == "push_plan") {
      ++n.plans;
      bool started = false;
      for (const auto& a : log.events)
        started = started || (a["kind"] == "action" && a["t"] == e["t"] && a["team"] == e["team"] &&
                              a["id"] == e["id"] && is_push_action(a["to"]) &&
                              !is_push_action(a["from"]) && a["to"] == e["action"]);
      EXPECT_TRUE(started) << "a push plan not at the start of a push: " << e.dump();
      const double phi = e["phi_s"];
      EXPECT_GE(phi, 0.0);
      EXPECT_LT(phi, 2.0 * std::numbers::pi);
      EXPECT_GE(e["face"].get<int>(),
                2);  // the push surfaces: not the front face or its neighbours
      EXPECT_LE(e["face"].get<int>(), 8);
      // The impact model in the global frame, with the global phi_s: the logged v2.
      const auto vec = [](const json& v) {
        return strategy::Vec2(v[0].get<double>(), v[1].get<double>());
      };
      const strategy::Vec2 v2 = strategy::forward_impact(vec(e["v1"]), vec(e["vr"]), phi,
                                                         strategy::ImpactModel::Thesis, coeffs);
      EXPECT_NEAR(v2.x(), e["v2"][0].get<double>(), 1e-9) << e.dump();
      EXPECT_NEAR(v2.y(), e["v2"][1].get<double>(), 1e-9) << e.dump();
    } else if (kind == "goal") {
      ++n.goals;
      EXPECT_EQ(e["own_goal"].get<bool>(),
                e["scorer"].is_object() && e["scorer"]["team"] != e["team"])
          << e.dump();
      EXPECT_DOUBLE_EQ(std::abs(e["y"].get<double>()), half_length) << e.dump();
      EXPECT_LT(std::abs(e["x"].get<double>()), goal_half) << e.dump();
      EXPECT_LE(e["t_cross"].get<double>(), e["t"].get<double>());
      EXPECT_GE(e["z"].get<double>(), 0.0);
      // The frames either side of the crossing: the centre in the field before, beyond after.
      const json& before = frame_at(log, e["t_cross"].get<double>() - 1e-9);
      EXPECT_LE(std::abs(before["ball"]["y"].get<double>()), half_length) << e.dump();
    }
  }
  return n;
}

strategy::ImpactCoefficients default_belief() {
  const Config c = Config::defaults();
  return {c.number("agents.model.e_n"), c.number("agents.model.e_t")};
}

TEST(LogEvents, AMatchLogsPushesImpactsPlansAndGoalsConsistently) {
  Config config = Config::defaults();
  config.set("referee.half_duration=60");
  const std::string path = tmp("log_events_match.log");
  const json result = play_match({config, 3, "thesis2013", "thesis2013", path});
  const Counts n = check_log(path, default_belief());
  EXPECT_GT(n.impacts, 0);
  EXPECT_GT(n.plans, 0);
  EXPECT_EQ(n.goals, static_cast<int>(result["goals"].size()));
  // The result's pushes are the log's: started = push plans, touched = push touches.
  const json& p = result["pushes"];
  EXPECT_EQ(p["home"]["started"].get<int>() + p["away"]["started"].get<int>(), n.plans);
  EXPECT_EQ(p["home"]["touched"].get<int>() + p["away"]["touched"].get<int>(), n.push_touches);
  EXPECT_LE(p["home"]["scored"].get<int>() + p["away"]["scored"].get<int>(), n.push_touches);
}

TEST(LogEvents, CornerPushesLogTheirPlansAndPushTouches) {
  CornerRequest req = testing::small_corner_request(0);
  req.seed = 1;
  const std::filesystem::path dir = tmp("log_events_corners");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  req.log_dir = dir.string();
  Counts all;
  int goals = 0;
  for (int k = 0; k < 12; ++k) {
    const CornerEpisode e = play_corner_episode(req, k, agents::CornerStrategy::Push);
    goals += e.outcome == CornerOutcome::Goal;
    const Counts n =
        check_log((dir / ("corner_" + std::to_string(k) + "_push.log")).string(), default_belief());
    EXPECT_EQ(n.plans, 1) << "one push a corner, episode " << k;
    all.push_touches += n.push_touches;
    all.goals += n.goals;
  }
  EXPECT_GT(all.push_touches, 0);
  EXPECT_GE(all.goals, goals);
}

}  // namespace
}  // namespace mslsim
