#include "agents/corner_receiver.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "agents/pass_lane.h"
#include "agents/push_play.h"
#include "agents/skill_rankings.h"

namespace mslsim::agents {

double corner_lane_margin(const Scene& s, const SetPiece& sp, const V2& spot, double stop_below) {
  const AgentParams& p = *s.params;
  const LaneThreat threat{p.robot.ball_radius, p.kick.pass_speed_max, p.set_play.defender_reaction,
                          p.robot.max_accel};
  // A push's POI lies towards the goal from the pusher: the pass goes there.
  const V2 poi = spot + (s.opp_goal() - spot).normalized() * planned_poi_distance(p.push);
  const double to_spot = lane_margin(sp.ball, spot, s.opponents, threat, stop_below);
  if (to_spot < stop_below) return to_spot;
  return std::min(to_spot, lane_margin(sp.ball, poi, s.opponents, threat, stop_below));
}

V2 best_corner_spot(const Scene& s, const SetPiece& sp, const V2& nominal, const V2& current,
                    double drift_cost) {
  const AgentParams& p = *s.params;
  const FieldGeometry& f = *s.field;
  const double search = p.set_play.corner_spot_search;
  const auto score = [&](const V2& q) {
    return std::min(corner_lane_margin(s, sp, q), p.set_play.corner_lane_clearance) -
           drift_cost * (q - nominal).norm();
  };
  const double y_max = f.half_length() - f.goal_area_depth - p.robot.radius;
  const double x_max = f.half_width() - p.robot.radius;
  V2 best = current;
  double best_score = score(current) + p.set_play.corner_spot_keep_bonus;
  // The grid in the order of growing drift, so that a good spot is found early and the many
  // that cannot beat it are skipped; the winner is the one the row-by-row scan would keep (the
  // first of the best in that order: ties go to the lower scan index).
  struct Candidate {
    V2 q;
    double drift;
    int index;  // in the row-by-row scan
  };
  constexpr int kMaxCandidates = 41 * 41;
  std::array<Candidate, kMaxCandidates> cand;
  int m = 0;
  const int n = std::min(static_cast<int>(std::floor(search / p.set_play.corner_spot_grid)), 20);
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const V2 q = nominal + p.set_play.corner_spot_grid * V2(i, j);
      if ((q - nominal).norm() > search || q.y() > y_max || std::abs(q.x()) > x_max) continue;
      if ((q - sp.ball).norm() < keep_distance(sp, p.set_play)) continue;
      cand[m] = {q, drift_cost * (q - nominal).norm(), m};
      ++m;
    }
  }
  std::stable_sort(cand.begin(), cand.begin() + m,
                   [](const Candidate& a, const Candidate& b) { return a.drift < b.drift; });
  int best_index = -1;  // the current spot comes before the scan
  for (int k = 0; k < m; ++k) {
    const Candidate& c = cand[k];
    // A score is at most the clearance sought less the drift: skip what cannot win, and stop
    // judging a lane once it cannot.
    const double bound = p.set_play.corner_lane_clearance - c.drift;
    if (bound < best_score || (bound == best_score && c.index > best_index)) continue;
    const double v = std::min(corner_lane_margin(s, sp, c.q, best_score + c.drift),
                              p.set_play.corner_lane_clearance) -
                     c.drift;
    if (v > best_score || (v == best_score && c.index < best_index)) {
      best_score = v;
      best = c.q;
      best_index = c.index;
    }
  }
  return best;
}

bool push_would_rank(const Scene* taker_view, const V2& ball, int taker, int receiver_id,
                     double heading, const V2& spot) {
  if (!taker_view) return true;
  RobotTrack at;
  at.id = receiver_id;
  at.valid = true;
  at.pos = spot;
  at.theta = heading;
  return plan_push(*taker_view, ball, taker, at, false).found;
}

SetupRanks corner_setup_ranks(const Scene& receiver, const Scene& taker_view, int taker,
                              const SetPiece& sp, const V2& nominal, const V2& ball) {
  const SetPlayParams& p = receiver.params->set_play;
  const bool open = corner_lane_margin(receiver, sp, nominal) >=
                    p.corner_lane_closed_fraction * p.corner_lane_clearance;
  SetupRanks out;
  out.spot_push =
      open ? nominal : best_corner_spot(receiver, sp, nominal, nominal, p.corner_push_drift_cost);
  out.spot_pass =
      open ? nominal : best_corner_spot(receiver, sp, nominal, nominal, p.corner_spot_drift_cost);
  RobotTrack at;
  at.id = receiver.self_id;
  at.valid = true;
  at.theta = receiver.self.theta;
  at.pos = out.spot_push;
  out.push = plan_push(taker_view, ball, taker, at, false);
  const PushPlan& push = out.push;
  out.ranks.push = push.found ? push.ranking.value : 0.0;
  out.ranks.push_soft = soft_push_ranking(push.ranking);
  out.ranks.failed = static_cast<int>(push.ranking.failed);
  at.pos = out.spot_pass;
  out.ranks.pass = pass_ranking(taker_view, ball, at);
  out.ranks.pass_soft = soft_pass_ranking(taker_view, ball, at);
  return out;
}

CornerReceiverState corner_receiver_spot(CornerReceiverState st, const CornerSpotInputs& in) {
  const SetPlayParams& p = in.receiver.params->set_play;
  const Scene& s = in.receiver;
  if (in.positioning == CornerPositioning::Nominal) {
    // The decision is pending: both plays start from here, and the search starts afresh after it.
    st.spot = in.nominal;
    st.spot_set = false;
    return st;
  }
  if (!st.spot_set) st.spot = in.nominal;
  const bool judge = !st.spot_set || in.judge;
  const bool lanes_closed =
      judge && (!st.spot_set || corner_lane_margin(s, in.set_piece, st.spot) <
                                    p.corner_lane_closed_fraction * p.corner_lane_clearance);
  if (judge && in.positioning == CornerPositioning::Shared && p.corner_push_forecast) {
    const V2 push_spot =
        st.for_push && !lanes_closed
            ? st.spot
            : best_corner_spot(s, in.set_piece, in.nominal, st.spot, p.corner_push_drift_cost);
    const bool was_for_push = st.for_push;
    st.for_push =
        push_would_rank(in.taker_view, in.live_ball, in.taker, s.self_id, s.self.theta, push_spot);
    if (st.for_push)
      st.spot = push_spot;
    else if (was_for_push || lanes_closed)
      st.spot = best_corner_spot(s, in.set_piece, in.nominal, st.spot, p.corner_spot_drift_cost);
  } else if (judge && lanes_closed) {
    const double drift_cost = in.positioning == CornerPositioning::Pass ? p.corner_spot_drift_cost
                                                                        : p.corner_push_drift_cost;
    st.spot = best_corner_spot(s, in.set_piece, in.nominal, st.spot, drift_cost);
  }
  st.spot_set = true;
  return st;
}

std::optional<MotionGoal> corner_preorient(const Scene& s, const MotionGoal& goal,
                                           const SetPiece& sp, std::optional<Role> role,
                                           CornerPositioning positioning, bool for_push) {
  if (!(sp.ours && sp.kind == RefboxCommandKind::Corner)) return std::nullopt;
  if (role != Role::AttackerAssist) return std::nullopt;
  if (positioning == CornerPositioning::Nominal || positioning == CornerPositioning::Pass)
    return std::nullopt;
  if (positioning == CornerPositioning::Shared && !for_push) return std::nullopt;
  PushTask task;
  task.spot = goal.target;
  task.shooter = sp.ball;
  task.target = push_target(s, goal.target);
  const V2 dir = (task.target - goal.target).normalized();
  task.planned_poi = goal.target + dir * planned_poi_distance(s.params->push);
  const PushStep st = pusher_step(s, task, false);
  MotionGoal out = goal;
  if (positioning == CornerPositioning::Push) out.target = st.goal.target;
  out.heading = st.goal.heading;
  return out;
}

}  // namespace mslsim::agents
