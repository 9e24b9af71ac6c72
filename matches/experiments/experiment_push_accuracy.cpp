#include "matches/experiments/experiment_push_accuracy.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "matches/match/match_loop.h"
#include "matches/statistics.h"
#include "matches/config/team_file.h"
#include "referee/rules.h"

namespace mslsim {

using nlohmann::json;

std::vector<PushAccuracySituation> default_push_accuracy_situations() {
  // Fig. 5.1 and 5.2 of the thesis are sketches "not to scale"; these two pusher spots are an
  // off-centre one on the corner's side and a central one, both within the pusher trapezium.
  return {{"situation_1", 1.0, 3.0, 1.5}, {"situation_2", 1.0, 2.5, 0.3}};
}

namespace {

// The pass is judged once the ball rolls this fast after the kick (its direction is settled).
constexpr double kShotSeenSpeed = 0.5;  // m/s

}  // namespace

PushAccuracyProbe::PushAccuracyProbe(Vec2 pusher, Vec2 target, double shot_distance, double discard)
    : pusher_(pusher),
      target_(target),
      shot_distance_(shot_distance),
      discard_(discard),
      along_(std::numeric_limits<double>::quiet_NaN()) {
  const double lx = target.x - pusher.x, ly = target.y - pusher.y;
  const double len = std::hypot(lx, ly);
  u_ = {lx / len, ly / len};
}

PushAccuracyProbe::Result PushAccuracyProbe::observe(const engine::BallState& b,
                                                     std::span<const engine::Event> events) {
  if (result_ != Result::Pending) return result_;
  if (!judged_) last_v_ = {b.vx, b.vy};
  if (shot_ && !judged_) {
    // Where the shot would cross the pusher-target line: from the pass's own straight path
    // (the push meets it on that line and sends it along the line, so it may never cross).
    const double speed = std::hypot(b.vx, b.vy);
    const double denom = b.vx * u_.y - b.vy * u_.x;  // cross(v, u)
    if (speed > kShotSeenSpeed && std::fabs(denom) > 1e-9) {
      judged_ = true;
      // pusher + along u = ball + s v  ->  along = cross(ball - pusher, v) / cross(u, v)
      const double rx = b.x - pusher_.x, ry = b.y - pusher_.y;
      along_ = (rx * b.vy - ry * b.vx) / (u_.x * b.vy - u_.y * b.vx);
      if (std::fabs(along_ - shot_distance_) > discard_) return result_ = Result::Discarded;
    }
  }
  if (!judged_) return result_;
  for (const auto& e : events) {
    if (e.kind != engine::EventKind::LineCrossed || e.line != engine::Line::Goal) continue;
    if ((e.y > 0.0) != (target_.y > 0.0)) continue;  // the other goal line
    // The event comes once the whole ball is over the line; where its centre crossed the line
    // lies back along its straight path (the thesis' tape measure on the goal line). The net
    // has stopped the ball by now: its path is the last tick's velocity.
    const double x =
        std::fabs(last_v_.y) > 0.0 ? e.x - last_v_.x / last_v_.y * (e.y - target_.y) : e.x;
    offset_ = x - target_.x;
    return result_ = Result::Kept;
  }
  last_v_ = {b.vx, b.vy};
  return result_;
}

namespace {

struct Trial {
  enum class Result { Kept, Discarded, Missed } result = Result::Missed;
  double offset = 0.0;       // |x where the ball crossed the goal line - target x|, m
  double goal_line_x = 0.0;  // signed x of the crossing (kept trials)
  double along = 0.0;        // where the pass crossed the pusher-target line, m from the pusher
  // The pusher's first impact (what the push did): the action it ran, its motion, the ball.
  bool impact = false;
  std::string action;
  int face = -1;
  double robot_x = 0.0, robot_y = 0.0, heading = 0.0, want_heading = 0.0;
  double robot_speed = 0.0, omega = 0.0, surface_speed = 0.0;
  Vec2 v_before, v_after;
  double out_error = 0.0;    // angle from the ball's outgoing velocity to the target, rad (signed)
  double face_offset = 0.0;  // ball centre along the face hit, from the face's centre, m
  double face_half = 0.0;    // half the face's length, m
};

const char* result_name(Trial::Result r) {
  return r == Trial::Result::Kept ? "kept" : r == Trial::Result::Discarded ? "discarded" : "missed";
}

// The pusher's first impact: its action, motion and the ball's velocities (what the push did).
void record_impact(MatchLoop& loop, const engine::Event& e, const Vec2& target, Trial& t) {
  t.impact = true;
  const auto& r = loop.world().robot(Team::Home, 5);
  const agents::RobotStatus st = loop.team(Team::Home).status(5);
  t.action = std::string(agents::to_string(st.action));
  t.face = e.face;
  t.robot_x = r.x;
  t.robot_y = r.y;
  t.heading = r.theta;
  t.want_heading = st.target_heading;
  t.robot_speed = std::hypot(r.vx, r.vy);
  t.omega = r.omega;
  t.surface_speed = std::hypot(e.v_surface.x, e.v_surface.y);
  t.v_before = e.v_before;
  t.v_after = e.v_after;
  const double aim = std::atan2(target.y - e.y, target.x - e.x);
  t.out_error = std::remainder(std::atan2(e.v_after.y, e.v_after.x) - aim, 2.0 * std::numbers::pi);
  if (e.face < 0) return;
  // The ball centre in the robot frame, along the face from the face's centre.
  const double c = std::cos(r.theta), sn = std::sin(r.theta);
  const double bx = c * (e.x - r.x) + sn * (e.y - r.y), by = -sn * (e.x - r.x) + c * (e.y - r.y);
  const Vec2 fa = engine::kHousingOutline[static_cast<std::size_t>(e.face)];
  const Vec2 fb =
      engine::kHousingOutline[static_cast<std::size_t>((e.face + 1) % engine::kHousingFaces)];
  const double fx = fb.x - fa.x, fy = fb.y - fa.y, fl = std::hypot(fx, fy);
  t.face_offset = ((bx - 0.5 * (fa.x + fb.x)) * fx + (by - 0.5 * (fa.y + fb.y)) * fy) / fl;
  t.face_half = 0.5 * fl;
}

Trial run_trial(const PushAccuracyRequest& req, const PushAccuracySituation& sit, int trial,
                int situation_index) {
  TeamSpec home = load_team(req.team, req.config, TeamScope::Home);
  home.config.set_value("agents.set_play.corner_receiver_dist", sit.pusher_dist,
                        "push-accuracy situation");
  home.config.set_value("agents.set_play.corner_receiver_x", sit.pusher_x,
                        "push-accuracy situation");
  // The thesis' pusher stands at a fixed position (no looking for a freer lane: there is nobody).
  home.config.set_value("agents.set_play.corner_spot_search", 0.0, "push-accuracy situation");
  home.config.set_value("agents.push.poi_min_dist", req.shot_distance, "push-accuracy D_s");
  home.config.set_value("agents.push.poi_max_dist", req.shot_distance, "push-accuracy D_s");
  // The experiment pushes, known before START: the push play positions in its own way from the
  // first tick (pre-oriented in its push pose, thesis §5.1), as the corner benchmark's setup
  // decision does once made.
  home.config.set_value("agents.set_play.corner_decide", "setup",
                        "push-accuracy: the push is known before START");
  home.config.set_value("agents.set_play.corner_decide_delay", 0.0,
                        "push-accuracy: the push is known before START");
  TeamSpec away = load_team(req.team, req.config, TeamScope::Away);
  const std::uint64_t episode =
      static_cast<std::uint64_t>(situation_index) * 1000003ull + static_cast<std::uint64_t>(trial);
  MatchLoop loop(MatchSpec{req.config, req.seed, episode, home, away});
  const FieldGeometry& field = loop.world().field();
  const double hl = field.half_length();
  // Two robots only: the shooter and the pusher; everyone else leaves the field.
  for (int id = 1; id <= kRobotsPerTeam; ++id) loop.world().set_robot_active(Team::Away, id, false);
  for (int id = 1; id <= kRobotsPerTeam; ++id)
    if (id != 4 && id != 5) loop.world().set_robot_active(Team::Home, id, false);
  const double sx = sit.corner_x_sign;
  const Vec2 pusher{sx * sit.pusher_x, hl - sit.pusher_dist};
  loop.world().place_robot(Team::Home, 4,
                           {sx * (field.half_width() - 1.5), hl - 2.0, 0.5 * 3.141592653589793});
  loop.world().place_robot(Team::Home, 5, {pusher.x, pusher.y, 0.5 * 3.141592653589793});
  loop.team(Team::Home).set_corner_strategy(agents::CornerStrategy::Push);
  const Vec2 ball = referee::corner_spot(field, loop.referee().params().corner_ball_inset,
                                         Team::Away, {sx * field.half_width(), hl});
  loop.begin_set_piece(RefboxCommandKind::Corner, Team::Home, ball);
  const Vec2 target{0.0, hl};
  PushAccuracyProbe probe(pusher, target, req.shot_distance, req.discard);
  bool kicked = false;
  Trial t;
  const double cap = loop.referee().params().positioning_time +
                     loop.referee().params().stop_duration + req.config.number("corner.duration") +
                     5.0;
  while (loop.time() < cap) {
    loop.tick();
    for (const auto& e : loop.engine_events()) {
      if (e.kind == engine::EventKind::Touch && e.team == Team::Home &&
          e.how == engine::TouchHow::Kick && !kicked) {
        kicked = true;
        probe.shot();
      }
      if (e.kind == engine::EventKind::Impact && e.team == Team::Home && e.id == 5 && !t.impact)
        record_impact(loop, e, target, t);
    }
    const PushAccuracyProbe::Result r =
        probe.observe(loop.world().state().ball, loop.engine_events());
    t.along = probe.along();
    if (r == PushAccuracyProbe::Result::Discarded) {
      t.result = Trial::Result::Discarded;
      return t;
    }
    if (r == PushAccuracyProbe::Result::Kept) {
      t.result = Trial::Result::Kept;
      t.goal_line_x = probe.offset();
      t.offset = std::fabs(probe.offset());
      return t;
    }
    if (loop.referee().play_mode() == referee::PlayMode::Stopped && kicked) break;
  }
  t.result = Trial::Result::Missed;
  return t;
}

}  // namespace

json run_push_accuracy(const PushAccuracyRequest& req) {
  if (req.trials < 1) throw InputError("--trials must be >= 1");
  const auto situations =
      req.situations.empty() ? default_push_accuracy_situations() : req.situations;
  load_team(req.team, req.config);
  std::vector<Trial> trials(situations.size() * static_cast<std::size_t>(req.trials));
  const auto start = std::chrono::steady_clock::now();
  tbb::task_arena arena(std::max(1, req.threads));
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, trials.size(), [&](std::size_t i) {
      const std::size_t s = i / static_cast<std::size_t>(req.trials);
      trials[i] =
          run_trial(req, situations[s], static_cast<int>(i % static_cast<std::size_t>(req.trials)),
                    static_cast<int>(s));
    });
  });
  json rows = json::array();
  std::vector<double> all;
  for (std::size_t s = 0; s < situations.size(); ++s) {
    std::vector<double> offsets;
    json details = json::array();
    int discarded = 0, missed = 0;
    for (int k = 0; k < req.trials; ++k) {
      const Trial& t =
          trials[s * static_cast<std::size_t>(req.trials) + static_cast<std::size_t>(k)];
      json d = {{"result", result_name(t.result)}, {"along_m", t.along}};
      if (t.result == Trial::Result::Kept) d["goal_line_offset_m"] = t.goal_line_x;
      if (t.impact)
        d["impact"] = {{"action", t.action},
                       {"face", t.face},
                       {"robot", {t.robot_x, t.robot_y}},
                       {"heading", t.heading},
                       {"wanted_heading", t.want_heading},
                       {"robot_speed", t.robot_speed},
                       {"omega", t.omega},
                       {"surface_speed", t.surface_speed},
                       {"v_before", {t.v_before.x, t.v_before.y}},
                       {"v_after", {t.v_after.x, t.v_after.y}},
                       {"out_direction_error_rad", t.out_error},
                       {"face_offset_m", t.face_offset},
                       {"face_half_length_m", t.face_half}};
      details.push_back(d);
      if (t.result == Trial::Result::Kept)
        offsets.push_back(t.offset);
      else if (t.result == Trial::Result::Discarded)
        ++discarded;
      else
        ++missed;
    }
    all.insert(all.end(), offsets.begin(), offsets.end());
    rows.push_back({{"name", situations[s].name},
                    {"pusher",
                     {{"x", situations[s].corner_x_sign * situations[s].pusher_x},
                      {"dist_from_goal_line", situations[s].pusher_dist}}},
                    {"kept", offsets.size()},
                    {"discarded", discarded},
                    {"missed", missed},
                    {"mean_abs_offset_m", mean(offsets)},
                    {"median_abs_offset_m", median(offsets)},
                    {"offsets_m", offsets},
                    {"trials", details}});
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {{"schema", "mslsim.experiment.push_accuracy/1"},
          {"seed", req.seed},
          {"episodes", trials.size()},
          {"config_hash", req.config.hash()},
          {"shot_distance_m", req.shot_distance},
          {"discard_m", req.discard},
          {"situations", rows},
          {"mean_abs_offset_m", mean(all)},
          {"thesis_mean_abs_offset_m", 0.14},
          {"timing", {{"wall_s", wall}}}};
}

}  // namespace mslsim
