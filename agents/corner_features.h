// What the deciding robots knew when the corner play was decided: the decision-time features
// of an own corner, from the taker's world model (its scene), never from the simulator's truth.
// Recorded with the corner decision (agents/corner_decision.h) so that a batch can ask, per
// situation, when the push beats ball handling (docs/corners.md "Decision-time features").
// Recording them only reads the scene: play is the same with or without them.
#pragma once

#include <span>

#include <Eigen/Core>

namespace mslsim::agents {

struct Scene;     // agents/scene.h
struct PushPlan;  // agents/skill_rankings.h

// Team frame (+y towards the goal attacked, goal line at y = half length), metres, seconds,
// radians. NaN where the taker sees nothing to measure (no opponent seen, say).
struct CornerFeatures {
  double receiver_x = 0.0, receiver_y = 0.0;  // the pass play's spot
  double receiver_lateral = 0.0;              // receiver_x, positive towards the corner's side
  double receiver_line_dist = 0.0;            // from the goal line
  double receiver_goal_dist = 0.0;            // to the goal's centre
  double receiver_goal_angle = 0.0;           // off the goal's axis, [0, pi)
  double pusher_x = 0.0, pusher_y = 0.0;      // the push play's spot (the push line's start)
  double pusher_line_dist = 0.0, pusher_goal_dist = 0.0, pusher_goal_angle = 0.0;
  double pass_length = 0.0;                 // ball -> receiver
  double pass_time = 0.0;                   // at the pass's kick speed, decelerating at the BDF
  double push_pass_length = 0.0;            // ball -> POI
  double push_pass_time = 0.0;              // at the push pass's kick speed
  double poi_x = 0.0, poi_y = 0.0;          // the push's point of impact
  double d_s = 0.0;                         // pusher's spot -> POI (thesis §5.1 D_s)
  double poi_target_dist = 0.0;             // POI -> push target: the pushed ball's travel
  double open_goal_width = 0.0;             // the free part of the goal mouth seen from the POI
  double defender_pass_line_dist = 0.0;     // nearest field defender's centre to the pass line
  double defender_spot_dist = 0.0;          // ... to the receiver's spot
  double keeper_x = 0.0, keeper_y = 0.0;    // the opponent nearest the goal's centre
  double keeper_poi_dist = 0.0;             // keeper -> POI
  double push_rank = 0.0, push_soft = 0.0;  // (3.1) and the same without its yes/no parts
  double push_dist_rank = 0.0, push_angle = 0.0, push_angle_rank = 0.0;
  double push_rotation = 0.0, push_orientation_rank = 0.0;  // the partial rankings (3.2)
  double push_hard_ok = 0.0;                // 1 when every hard condition holds, else 0
  double pass_rank = 0.0, pass_soft = 0.0;  // the pass ranking, and without its lane
};

// A feature's name (as results, tables and `mslsim analyze --by` spell it), unit and member.
struct CornerFeatureField {
  const char* name;
  const char* unit;
  double CornerFeatures::*member;
};
// Every feature in the fixed column order of `corners --table`.
std::span<const CornerFeatureField> corner_feature_fields();

// What the decision was made on, as the taker `s` sees it: the ball at `ball`, the receiver
// (id `receiver_id`) at `receiver_spot` for the pass, the pusher at `pusher_spot` for the push
// (`push`: its plan), the push's soft ranking and the pass's rankings (agents/skill_rankings.h).
struct CornerFeatureInputs {
  const Scene& s;
  Eigen::Vector2d ball;
  Eigen::Vector2d receiver_spot;
  Eigen::Vector2d pusher_spot;
  int receiver_id = 0;
  const PushPlan& push;
  double push_soft = 0.0;
  double pass_rank = 0.0, pass_soft = 0.0;
};
CornerFeatures corner_features(const CornerFeatureInputs& in);

// Seconds a ball kicked at `speed` takes over `dist` while decelerating at `bdf` (< 0, m/s^2;
// thesis (3.5)); the time until it stops when it stops short.
double ball_travel_time(double dist, double speed, double bdf);

}  // namespace mslsim::agents
