// The pictures of logs (tools/field_view.h, svg_render.h, replay_data.h): the view is a rotation
// and no mirror, the field drawn is the rulebook's, render puts robots, score and labels where
// they belong, and the replay's packed columns give back the log's numbers.
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <regex>

#include <gtest/gtest.h>

#include "matches/match/match_log.h"
#include "tools/field_view.h"
#include "tools/replay_data.h"
#include "tools/svg_render.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

std::string tmp(const std::string& name) {
  return std::string(MSLSIM_TEST_TMPDIR) + "/pictures_" + name;
}

// Signed area of a triangle, counter-clockwise positive in a y-up frame.
double signed_area(double ax, double ay, double bx, double by, double cx, double cy) {
  return 0.5 * ((bx - ax) * (cy - ay) - (cx - ax) * (by - ay));
}

TEST(FieldView, IsARotationOfTheWorldNotAMirror) {
  const FieldView view(kFieldMsl2024, 37.0, 0.3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-12, 12);
  for (int i = 0; i < 2000; ++i) {
    const double p[6] = {coord(rng), coord(rng), coord(rng), coord(rng), coord(rng), coord(rng)};
    const ScreenPoint a = view.to_screen(p[0], p[1]), b = view.to_screen(p[2], p[3]),
                      c = view.to_screen(p[4], p[5]);
    // The screen's v points down: (u, -v) is the y-up frame a person sees.
    const double world = signed_area(p[0], p[1], p[2], p[3], p[4], p[5]);
    const double screen = signed_area(a.u, -a.v, b.u, -b.v, c.u, -c.v);
    EXPECT_NEAR(screen, 37.0 * 37.0 * world, 1e-6 * std::abs(screen) + 1e-6);
    EXPECT_NEAR(std::hypot(a.u - b.u, a.v - b.v), 37.0 * std::hypot(p[0] - p[2], p[1] - p[3]),
                1e-9);
  }
}

TEST(FieldView, HomeDefendsTheLeftAndHeadingsTurnCounterClockwise) {
  const FieldView view(kFieldMsl2024, 40.0, 0.3);
  const auto home_goal = view.to_screen(0, -11), away_goal = view.to_screen(0, 11);
  EXPECT_LT(home_goal.u, away_goal.u);  // +y (home's attack, docs/design.md §2) to the right
  EXPECT_NEAR(home_goal.v, away_goal.v, 1e-9);
  const auto centre = view.to_screen(0, 0), plus_x = view.to_screen(1, 0),
             plus_y = view.to_screen(0, 1);
  EXPECT_GT(plus_x.v, centre.v);  // +x down
  EXPECT_NEAR(plus_x.u, centre.u, 1e-9);
  EXPECT_GT(plus_y.u, centre.u);
  // A quarter turn counter-clockwise in the world, heading 0 to pi/2, goes from down to right:
  // on a screen seen y-up that is counter-clockwise too (the cross product is positive).
  const double d0u = plus_x.u - centre.u, d0v = -(plus_x.v - centre.v), d1u = plus_y.u - centre.u,
               d1v = -(plus_y.v - centre.v);
  EXPECT_GT(d0u * d1v - d0v * d1u, 0.0);
}

TEST(FieldView, ThePictureHoldsTheBorderAndTheNets) {
  for (const FieldGeometry& f : {kFieldMsl2024, kFieldMsl2016}) {
    const FieldView view(f, 25.0, 0.3);
    for (double x : {-f.half_width() - f.border, f.half_width() + f.border})
      for (double y : {-f.half_length() - f.border, f.half_length() + f.border,
                       -f.half_length() - f.goal_depth, f.half_length() + f.goal_depth}) {
        const ScreenPoint p = view.to_screen(x, y);
        EXPECT_GE(p.u, 0.0);
        EXPECT_GE(p.v, 0.0);
        EXPECT_LE(p.u, view.width_px());
        EXPECT_LE(p.v, view.height_px());
      }
    EXPECT_NEAR(view.width_px(), 25.0 * (f.length + 2 * std::max(f.border, f.goal_depth) + 0.6),
                1e-9);
  }
}

TEST(FieldShapes, AreTheRulebookField) {
  const FieldGeometry f = kFieldMsl2024;
  int arcs = 0, marks = 0;
  for (const auto& s : field_shapes(f)) {
    if (s.kind == FieldShape::Kind::Dot && s.name == "mark" && std::abs(s.points[0][1]) > 1) {
      EXPECT_NEAR(std::abs(s.points[0][1]), 11.0 - 3.6,
                  1e-12);  // penalty marks 3.6 m from the goal line
      ++marks;
    }
    if (s.kind != FieldShape::Kind::Line || s.points.size() < 5 || s.closed) continue;
    // A corner arc: every point 0.75 m from one field corner, inside the field.
    const double cx = s.points[0][0] > 0 ? 7.0 : -7.0;
    const double cy =
        std::abs(std::abs(s.points[0][1]) - 11.0) < 0.8 ? (s.points[0][1] > 0 ? 11.0 : -11.0) : 0.0;
    if (cy == 0.0) continue;
    ++arcs;
    for (const auto& p : s.points) {
      EXPECT_NEAR(std::hypot(p[0] - cx, p[1] - cy), 0.75, 1e-9);
      EXPECT_LE(std::abs(p[0]), 7.0 + 1e-9);
      EXPECT_LE(std::abs(p[1]), 11.0 + 1e-9);
    }
  }
  EXPECT_EQ(arcs, 4);
  EXPECT_EQ(marks, 2);
}

TEST(Housing, TheFrontFaceTurnsWithTheHeading) {
  // Heading pi/2 faces +y: the front face (docs/design.md §3, x = +0.258 in the robot frame) lies
  // at y = 1 + 0.258 across x = 2 -+ 0.066.
  const auto p = housing_in_world(2.0, 1.0, std::numbers::pi / 2);
  EXPECT_NEAR(p[0][1], 1.258, 1e-12);
  EXPECT_NEAR(p[1][1], 1.258, 1e-12);
  EXPECT_NEAR(std::abs(p[0][0] - p[1][0]), 0.132, 1e-12);
}

// A small log: 40 frames at 20 Hz, robots wandering, one joining late; events of every sort.
std::string sample_log(const std::string& name, std::vector<json>* frames = nullptr) {
  const std::string path = tmp(name);
  MatchLogWriter w(path, 9, Config::defaults(), kFieldMsl2024);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 40; ++i) {
    json robots = json::array();
    for (int id = 1; id <= 3; ++id) {
      if (id == 3 && i < 10) continue;
      robots.push_back({{"team", id == 2 ? "away" : "home"},
                        {"id", id},
                        {"x", 3 * u(rng)},
                        {"y", 8 * u(rng)},
                        {"theta", 3 * u(rng)},
                        {"role", i < 20 ? "attacker_main" : "goalkeeper"},
                        {"action", "move_to"},
                        {"has_ball", i == 7}});
    }
    json f = {{"t", 0.05 * i},
              {"play_mode", i < 5 ? "stopped" : "play"},
              {"ball",
               {{"x", u(rng)},
                {"y", u(rng)},
                {"z", i == 30 ? 0.4 : 0.0},
                {"vx", 0.0},
                {"vy", 0.0},
                {"vz", 0.0}}},
              {"robots", robots}};
    if (frames) frames->push_back(f);
    w.frame(f);
    // A goal event with every field a goal has (docs/schemas/log_event.json, kind_goal).
    const auto goal = [](double t, const char* team, bool valid) {
      return json{{"t", t},
                  {"kind", "goal"},
                  {"team", team},
                  {"scorer", nullptr},
                  {"own_goal", false},
                  {"valid", valid},
                  {"x", 0.0},
                  {"y", 9.0},
                  {"z", 0.0},
                  {"t_cross", t}};
    };
    if (i == 12) {
      json g = goal(0.6, "home", true);
      g["x"] = 0.1234567;
      w.event(g);
    }
    if (i == 14) {
      json g = goal(0.7, "away", false);
      g["reason"] = "indirect";
      w.event(g);
    }
    if (i == 16)
      w.event({{"t", 0.8},
               {"kind", "action"},
               {"team", "home"},
               {"id", 1},
               {"from", "a"},
               {"to", "b"},
               {"rankings", {{"push", 0.5}}}});
    if (i == 20)
      w.event({{"t", 1.0},
               {"kind", "refbox"},
               {"command", "STOP"},
               {"team", nullptr},
               {"ball", f["ball"]},
               {"robots", json::array()}});
  }
  w.summary({{"score", {{"home", 1}, {"away", 0}}}});
  return path;
}

std::vector<double> unpack(const json& deltas, double unit) {
  std::vector<double> out;
  long long sum = 0;
  for (const auto& d : deltas) out.push_back(static_cast<double>(sum += d.get<long long>()) * unit);
  return out;
}

int run_at(const json& runs, std::size_t frame) {
  int value = -1;
  for (const auto& r : runs)
    if (r[0].get<std::size_t>() <= frame) value = r[1];
  return value;
}

TEST(ReplayData, ColumnsGiveBackTheLogsNumbers) {
  std::vector<json> frames;
  MatchLogReader log(sample_log("replay.log", &frames));
  const json d = replay_data(log, {});
  EXPECT_FALSE(d["header"].contains("config"));
  EXPECT_EQ(d["frames"]["count"], 40);
  const auto t = unpack(d["frames"]["t"], kReplayTimeUnit),
             bx = unpack(d["frames"]["ball"]["x"], kReplayPositionUnit);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_NEAR(t[i], frames[i]["t"].get<double>(), 0.5 * kReplayTimeUnit + 1e-12);
    EXPECT_NEAR(bx[i], frames[i]["ball"]["x"].get<double>(), 0.5 * kReplayPositionUnit + 1e-12);
  }
  ASSERT_EQ(d["frames"]["robots"].size(), 3u);
  for (const auto& r : d["frames"]["robots"]) {
    const auto x = unpack(r["x"], kReplayPositionUnit), th = unpack(r["theta"], kReplayAngleUnit);
    ASSERT_EQ(x.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const json* logged = nullptr;
      for (const auto& lr : frames[i]["robots"])
        if (lr["team"] == r["team"] && lr["id"] == r["id"]) logged = &lr;
      EXPECT_EQ(run_at(r["present"], i), logged ? 1 : 0) << r["id"] << " frame " << i;
      if (!logged) continue;
      EXPECT_NEAR(x[i], (*logged)["x"].get<double>(), 0.5 * kReplayPositionUnit + 1e-12);
      EXPECT_NEAR(th[i], (*logged)["theta"].get<double>(), 0.5 * kReplayAngleUnit + 1e-12);
      EXPECT_EQ(d["strings"][run_at(r["role"], i)], (*logged)["role"]);
      EXPECT_EQ(run_at(r["has_ball"], i), (*logged)["has_ball"].get<bool>() ? 1 : 0);
    }
  }
  // Decisions apart from events, numbers rounded to a thousandth, refbox snapshots left out.
  ASSERT_EQ(d["decisions"].size(), 1u);
  EXPECT_EQ(d["decisions"][0]["rankings"]["push"], 0.5);
  ASSERT_EQ(d["events"].size(), 3u);
  EXPECT_DOUBLE_EQ(d["events"][0]["x"].get<double>(), 0.123);
  EXPECT_FALSE(d["events"][2].contains("robots"));
  EXPECT_EQ(d["summary"]["score"]["home"], 1);
}

TEST(ReplayData, KeepsAtMostTheRateAsked) {
  MatchLogReader log(sample_log("rate.log"));
  const json d = replay_data(log, {.max_rate_hz = 5.0});
  EXPECT_EQ(d["frames"]["count"], 10);  // 40 frames at 20 Hz over 2 s: one in four
}

// Pixel of a world point in render's picture, from the documented view: the picture starts at
// the border (or the nets, if deeper) plus 0.3 m; +y right, +x down.
std::pair<double, double> documented(const FieldGeometry& f, double ppm, double x, double y) {
  return {ppm * (y + f.half_length() + std::max(f.border, f.goal_depth) + 0.3),
          ppm * (x + f.half_width() + f.border + 0.3)};
}

TEST(SvgRender, RobotsScoreAndLabelsWhereTheyBelong) {
  std::vector<json> frames;
  MatchLogReader log(sample_log("render.log", &frames));
  const SvgScene scene = scene_at(log, 1.21);
  EXPECT_DOUBLE_EQ(scene.frame["t"].get<double>(), frames[24]["t"].get<double>());
  EXPECT_EQ(scene.home_goals, 1);
  EXPECT_EQ(scene.away_goals, 0);  // the away goal was not valid
  const std::string svg = render_frame_svg(scene, {.pixels_per_metre = 30.0, .labels = true});
  EXPECT_NE(svg.find("home 1 \xE2\x80\x93 0 away"), std::string::npos);
  EXPECT_NE(svg.find("home attacks"), std::string::npos);
  // Each robot's housing polygon: the mean of its ten vertices is its centre.
  const std::regex polygon(R"re(<polygon points="([^"]+)" fill="(#1f5fd6|#d62f8c)")re");
  std::vector<std::pair<double, double>> centres;
  for (std::sregex_iterator it(svg.begin(), svg.end(), polygon), end; it != end; ++it) {
    std::istringstream pts((*it)[1].str());
    double su = 0, sv = 0, u, v;
    char comma;
    int n = 0;
    while (pts >> u >> comma >> v) {
      su += u;
      sv += v;
      ++n;
    }
    if (n == 10) centres.push_back({su / n, sv / n});  // a housing (the arrows' heads have 3)
  }
  const auto& robots = scene.frame["robots"];
  ASSERT_EQ(centres.size(), robots.size());
  for (std::size_t k = 0; k < robots.size(); ++k) {
    // The mean of the outline's ten vertices (docs/design.md §3: x = 0.258, 0.258, 0.216, 0.074,
    // -0.11, -0.259 and their mirror images) lies 0.0358 m ahead of the centre, on the robot's
    // axis.
    const double th = robots[k]["theta"], off = 0.0358;
    const auto [eu, ev] =
        documented(kFieldMsl2024, 30.0, robots[k]["x"].get<double>() + off * std::cos(th),
                   robots[k]["y"].get<double>() + off * std::sin(th));
    EXPECT_NEAR(centres[k].first, eu, 0.05);
    EXPECT_NEAR(centres[k].second, ev, 0.05);
  }
  EXPECT_NE(svg.find(">GK move_to</text>"), std::string::npos);
}

TEST(SvgRender, AResultFileIsNoLog) {
  const std::string path = tmp("result.json");
  std::ofstream(path) << json{{"schema", "mslsim.sweep/1"}, {"rows", json::array()}}.dump(2);
  try {
    MatchLogReader log(path);
    FAIL() << "read as a log";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mslsim.sweep/1 result"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mslsim::tools
