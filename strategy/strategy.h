// The strategy library: the thesis' decision mathematics as pure functions and value types
// (docs/design.md §1, §4). No state, no world, no configuration parsing: every tunable arrives in a
// plain Params struct filled by matches/<part>_params.cpp. Eigen only.
//
// Frames (docs/design.md §2, §5): SI units; a team frame has +y towards the opponent goal. The push
// frame of (3.7)-(3.12) is the global frame rotated by phi_s:
//   v_p = (cos phi_s * v.x - sin phi_s * v.y, cos phi_s * v.y + sin phi_s * v.x),
// its +y axis is the push surface's outward normal (on the ball's side), so a ball arriving at
// the surface has v1_p.y - vr_p.y < 0. In global coordinates that normal is
// (sin phi_s, cos phi_s).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mslsim::strategy {

using Vec2 = Eigen::Vector2d;

// Wrap an angle to (-pi, pi].
double wrap_angle(double a);
// Smallest absolute angle between two non-zero vectors, in [0, pi].
double angle_between(const Vec2& a, const Vec2& b);

// ---------------------------------------------------------------------------------------------
// 1. Ball prediction (§3.3.2.2, Listing 3.1)
// ---------------------------------------------------------------------------------------------

enum class BallModel : std::uint8_t {
  ConstantDeceleration,  // the thesis' average BDF, (3.4)-(3.6)
  SlideThenRoll,         // the thesis' ref. [7]: sliding at slide_decel, then rolling at bdf
};

struct BallBelief {
  double bdf = -0.6;  // rolling deceleration, m/s^2, < 0 (3.4)
  BallModel model = BallModel::ConstantDeceleration;
  double slide_decel = -3.0;    // m/s^2 (< 0) while sliding (SlideThenRoll only)
  double slide_to_roll = 0.61;  // rolling speed / sliding speed at the transition
};

struct BallMotion {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  // SlideThenRoll only: the ball slides while |vel| > roll_speed (set it to
  // slide_to_roll * kick speed right after a kick); 0 = already rolling.
  double roll_speed = 0.0;
};

// Motion state after dt >= 0 (3.4)-(3.6); a ball that stops stays stopped.
BallMotion predict_ball(const BallMotion& ball, double dt, const BallBelief& belief);
// Time until the ball is at rest (3.4), and the distance it covers until then.
double ball_stop_time(const BallMotion& ball, const BallBelief& belief);
double ball_stop_distance(const BallMotion& ball, const BallBelief& belief);

// Listing 3.1 calcBallTime: the time to travel `dist` along the trajectory. When the ball stops
// first, reached = false, time = the stop time and dist_reached = the stop distance.
struct BallTravel {
  double time = 0.0;
  double dist_reached = 0.0;
  bool reached = false;
};
BallTravel ball_time_to_distance(const BallMotion& ball, double dist, const BallBelief& belief);

struct Segment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};
// Listing 3.1 getBallTrajectory: the line from the ball along its velocity, `length` long
// (the thesis uses 2x the field length). A ball at rest gives a zero-length segment.
Segment ball_trajectory(const BallMotion& ball, double length);

// Where and when the ball first comes within reach of a robot: the robot at `robot_pos` moving
// at `robot_vel` can, after t seconds, be anywhere within reach_radius + r(t) of
// robot_pos + robot_vel * t, where r(t) = amax t^2 / 2 (the exact reachable set of a double
// integrator with |a| <= amax), grown at most at vmax once that speed would be exceeded.
// Scans [0, horizon] at `step` and refines by bisection.
struct RobotReach {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double reach_radius = 0.0;  // e.g. robot radius + ball radius
  double vmax = 0.0;
  double amax = 0.0;
};
struct BallIntercept {
  bool found = false;
  double t = 0.0;
  Vec2 point = Vec2::Zero();  // the ball's position then
  BallMotion ball;            // the ball's motion state then
};
BallIntercept ball_intercept(const BallMotion& ball, const BallBelief& belief,
                             const RobotReach& robot, double horizon, double step);

// Lob flight (not in the thesis; docs/design.md §3's lob): a ball kicked at `angle` above the floor
// with `speed` along it flies without drag, bounces with the floor's vertical restitution and
// keeps its horizontal speed until it rolls. z is the height of the ball's bottom.
struct LobBelief {
  double gravity = 9.81;            // m/s^2
  double floor_restitution = 0.65;  // vertical, per bounce
};
struct LobFlight {
  double horizontal_speed = 0.0;  // m/s, over the floor while it flies and bounces
  double first_landing = 0.0;     // m from the kick point along the floor
  double apex = 0.0;              // m, the highest z of the first flight
  // m from the kick point: from here on no bounce rises to `catch_height` (a ball handler
  // takes only a ball lower than its radius), and the time after the kick it is there.
  double catchable_from = 0.0;
  double catchable_time = 0.0;
};
LobFlight lob_flight(double speed, double angle, double catch_height, const LobBelief& belief);
// The ball's z at floor distance x during the first flight (0 from its landing on).
double lob_height_at(double speed, double angle, double x, const LobBelief& belief);
// The fastest kick in [v_min, v_max] whose ball is catchable within `dist` (catchable_from
// grows with the speed); none when even v_min lands its bounces farther.
std::optional<double> lob_speed_for_catch(double dist, double angle, double catch_height,
                                          double v_min, double v_max, const LobBelief& belief);

// ---------------------------------------------------------------------------------------------
// 2. Impact models (§3.3.2.3, (3.7)-(3.14), docs/design.md §4)
// ---------------------------------------------------------------------------------------------

enum class ImpactModel : std::uint8_t {
  Thesis,  // (3.13), (3.14) as printed: V2xp = e_t V1xp, V2yp = e_n (Vr_yp - V1_yp)
  Rigid,   // relative velocity at the contact: V2p - Vrp = diag(e_t, -e_n) (V1p - Vrp)
};

struct ImpactCoefficients {
  double e_n = 0.71;  // normal COR, the thesis' measurement
  double e_t = 0.8;   // tangential COR
};

// (3.7)-(3.12) and their inverse.
Vec2 to_push_frame(const Vec2& v, double phi_s);
Vec2 from_push_frame(const Vec2& v_p, double phi_s);
// The outgoing ball velocity (global) for an incoming v1, robot (surface) velocity vr and
// surface rotation phi_s. Pure formula: it does not check that the ball arrives.
Vec2 forward_impact(const Vec2& v1, const Vec2& vr, double phi_s, ImpactModel model,
                    const ImpactCoefficients& coeffs);
// True when the ball moves towards the surface (v1_p.y - vr_p.y < 0).
bool ball_arrives(const Vec2& v1, const Vec2& vr, double phi_s);

// ---------------------------------------------------------------------------------------------
// 3. Reversed models (§3.3.2.3)
// ---------------------------------------------------------------------------------------------

struct PushSolution {
  bool feasible = false;
  double phi_s = 0.0;            // surface rotation, in [0, 2 pi)
  Vec2 vr = Vec2::Zero();        // robot velocity at impact (global)
  Vec2 v2 = Vec2::Zero();        // outgoing ball velocity the forward model gives
  double direction_error = 0.0;  // angle between v2 and the requested direction, rad
  bool ball_separates = false;   // the pushed ball moves away from the surface (v2_p.y > vr_p.y)
  std::string reason;            // why not feasible (empty when feasible)
};

// (3.17)/(3.18): the outgoing ball velocity from the POI towards the target, `speed` long
// (a static push only uses its direction). Zero when the POI is the target.
Vec2 required_outgoing(const Vec2& poi, const Vec2& target, double speed);
// (3.26): the angular offset that misses by `offset` at `distance`, rad.
double angular_offset(double offset, double distance);

// Dynamic push: (3.20) with V2_xg^2 under the root (both roots), (3.24)/(3.25) for `thesis`
// and the rigid equivalent, with Vr_xp = 0 (3.22). Chooses the root where the ball arrives
// on the surface's side; reaches v2 exactly when feasible.
PushSolution solve_dynamic_push(const Vec2& v1, const Vec2& v2, ImpactModel model,
                                const ImpactCoefficients& coeffs);

// Signed push angle: the angle from the reversed incoming direction (-v1) to v2, (-pi, pi].
// |push_angle| is the thesis' push angle of §3.3.1.2 (0 = ball sent back where it came from).
double push_angle(const Vec2& v1, const Vec2& v2);

// Static push (Vr = 0; both models agree): the surface rotation that sends v1 along v2's
// direction. Exact: with k = e_t/e_n and incidence theta, the push angle is
// -(theta + atan(k tan theta)), which inverts to a quadratic in tan(theta).
PushSolution solve_static_push(const Vec2& v1, const Vec2& v2_direction,
                               const ImpactCoefficients& coeffs);

// The thesis' static-push lookup table: push angle against incidence over a step (§3.3.2.3).
class StaticPushLut {
 public:
  StaticPushLut(const ImpactCoefficients& coeffs, double step);
  // Incidence theta in (-pi/2, pi/2) for a signed push angle, interpolated linearly.
  double incidence_for(double signed_push_angle) const;
  PushSolution solve(const Vec2& v1, const Vec2& v2_direction) const;
  std::size_t size() const { return push_angles_.size(); }

 private:
  ImpactCoefficients coeffs_;
  std::vector<double> incidences_;
  std::vector<double> push_angles_;  // increasing
};

// Push-surface angle for a given robot velocity vr: only v2's direction is matched.
enum class PushAngleMethod : std::uint8_t {
  Brute,   // Algorithm 3.1 over [0, pi) at `step`, with its missing smallestDiff update
  Search,  // exact: the forward model is P + Q cos 2phi + S sin 2phi (fitted from three
           // evaluations of it), so the cross product with v2 has closed-form roots; when no
           // rotation matches, a scan + golden section gives the closest direction
};
struct PushAngleRequest {
  Vec2 v1 = Vec2::Zero();
  Vec2 v2 = Vec2::Zero();  // only its direction is used
  Vec2 vr = Vec2::Zero();
  ImpactModel model = ImpactModel::Thesis;
  ImpactCoefficients coeffs;
  PushAngleMethod method = PushAngleMethod::Search;
  double step = 0.01;                 // Brute only, rad
  double max_direction_error = 0.05;  // feasible only when direction_error <= this, rad
};
// Both methods return phi_s in [0, 2 pi) on the side where the ball arrives (the forward model
// is pi-periodic in phi_s); feasible also requires the ball to leave the surface.
PushSolution solve_push_angle(const PushAngleRequest& request);

// (3.28) Surface offset and ball-diameter correction: a push surface of the robot, in the robot
// frame (x forward), and the robot pose that puts the ball's centre at the POI on that surface.
struct PushSurface {
  Vec2 centre = Vec2::Zero();  // surface centre relative to the robot centre, robot frame
  double normal_angle = 0.0;   // outward normal angle in the robot frame (phi_f), rad
};
struct RobotPose {
  Vec2 pos = Vec2::Zero();
  double heading = 0.0;
};
// The robot heading that gives `surface` the rotation phi_s, and the robot centre so that a
// ball of `ball_radius` touching the surface centre has its centre at `poi`.
RobotPose pose_for_push(const Vec2& poi, double phi_s, const PushSurface& surface,
                        double ball_radius);

// ---------------------------------------------------------------------------------------------
// 4. Rankings (§3.3.1)
// ---------------------------------------------------------------------------------------------

// (3.2): min(lambda_max, max(0, -lambda_max / zero_at * x + lambda_max)).
struct PartialRankingParams {
  double lambda_max = 0.0;
  double zero_at = 1.0;  // > 0
};
double partial_ranking(double x, const PartialRankingParams& p);

struct Circle {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
};

// §3.3.1.1 obstacle trapezium from `from` to `to`: half-width start_half_width at `from`,
// growing by `expansion` per metre (the tangent of the push's angular accuracy). True when no
// circle overlaps it.
struct Trapezium {
  double start_half_width = 0.0;
  double expansion = 0.0;
};
bool trapezium_free(const Vec2& from, const Vec2& to, const Trapezium& shape,
                    std::span<const Circle> obstacles);
// The expansion rate that covers an average offset `offset` at `distance` (3.26).
double expansion_from_accuracy(double offset, double distance);

struct PushRankingParams {
  PartialRankingParams dist{0.4, 6.0};            // distance POI -> target, m
  PartialRankingParams push_angle{0.3, 2.5};      // |push angle|, rad
  PartialRankingParams orientation{0.3, 3.1416};  // |required rotation|, rad
  // Not the thesis': the keeper's overlap on the pushed ball's path, m (docs/design.md §4).
  // lambda_max 0 (the default) leaves the thesis' ranking as it is.
  PartialRankingParams keeper{0.0, 1.0};
  Trapezium ball_path{0.15, 0.0};     // ball -> POI
  Trapezium pushed_path{0.15, 0.05};  // pusher -> target
  Trapezium pusher_path{0.3, 0.0};    // pusher -> POI (the robot's body)
  // The trapezium before the opponent goal the pusher must be in (team frame, goal line at
  // y = goal_line_y): half-width near_half_width at the goal line, far_half_width at
  // goal_line_y - depth.
  double zone_depth = 4.0;
  double zone_near_half_width = 2.0;
  double zone_far_half_width = 4.0;
  double min_shooter_distance = 1.5;  // before the shot, m
  double max_pusher_speed = 0.5;      // before the shot, m/s
  ImpactCoefficients coeffs;          // for the required orientation (static push)
};

enum class PushHardCondition : std::uint8_t {
  None,
  BallPathBlocked,    // ball -> POI
  PushedPathBlocked,  // pusher -> target
  PusherPathBlocked,  // pusher -> POI
  PoiInOwnHalf,
  PusherOutsideZone,  // not inside the trapezium before the goal
  ShooterTooClose,    // before the shot only
  PusherTooFast,      // before the shot only
};
const char* to_string(PushHardCondition c);

// Everything in the team frame (+y towards the opponent goal, centre line y = 0). Obstacles
// are the other robots (not the shooter or the pusher).
struct PushSituation {
  Vec2 ball = Vec2::Zero();  // where the ball is (at the shooter before the shot)
  Vec2 shooter = Vec2::Zero();
  RobotPose pusher;
  Vec2 pusher_vel = Vec2::Zero();
  Vec2 target = Vec2::Zero();
  Vec2 poi = Vec2::Zero();
  std::vector<Circle> obstacles;
  std::vector<PushSurface>
      surfaces;  // the pusher's push surfaces; empty = one at the centre facing +x
  double ball_radius = 0.11;
  double goal_line_y = 9.0;
  bool ball_shot = false;
  // m: how far the keeper, as the pusher sees it, reaches past the pushed ball's path (the
  // caller's measure, agents/keeper_partial.h); -inf: no keeper can reach it. Read only when
  // the keeper partial's lambda_max is above 0.
  double keeper_overlap = -std::numeric_limits<double>::infinity();
};
struct PushRanking {
  double value = 0.0;  // 0 when a hard condition fails, else the sum of the partials
  PushHardCondition failed = PushHardCondition::None;
  double dist = 0.0, push_angle = 0.0, required_rotation = 0.0;  // measured variables
  double dist_rank = 0.0, push_angle_rank = 0.0, orientation_rank = 0.0;
  double keeper_rank = 0.0;  // 0 unless the keeper partial is on (its lambda_max above 0)
  double phi_s = 0.0;        // the static-push surface rotation used for the orientation
};
PushRanking push_ranking(const PushSituation& s, const PushRankingParams& p);

// §3.3.1.1 push mu-field: rank n >= 2 POI candidates on the line pusher -> target (excluding
// both ends) and take the largest local maximum. found = false when all rank 0.
struct PoiChoice {
  bool found = false;
  Vec2 poi = Vec2::Zero();
  PushRanking ranking;
  std::vector<double> values;  // the line mu-field, one per candidate
};
PoiChoice choose_poi(const PushSituation& s, const PushRankingParams& p, int n);

// ---------------------------------------------------------------------------------------------
// 5. Mu-fields (§2.2.4)
// ---------------------------------------------------------------------------------------------

enum class MuKind : std::uint8_t {
  GaussianBell,  // beta * exp(-|p - a|^2 / (2 sigma^2)), separable on grids
  RampNear,      // fuzzy "close to a": beta for d <= r0, linear to 0 at r1 (d = |p - a|)
  RampFar,       // fuzzy "far from a": 0 for d <= r0, linear to beta at r1
  LineDistance,  // fuzzy "close to segment a-b": beta for d <= r0, 0 from r1
  LineOfSight,   // beta when the segment p -> a is free of `blockers` (circles), else 0
  Region,        // beta inside the rectangle [a, b] (corners), fading to 0 over r0 outside
};
struct MuFunction {
  MuKind kind = MuKind::GaussianBell;
  double beta = 1.0;  // weight (may be negative: an unfavourable place)
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  double sigma = 1.0;
  double r0 = 0.0, r1 = 1.0;
  std::vector<Circle> blockers;
};
// The weighted sum of its sub-fields.
struct MuField {
  std::vector<MuFunction> sub_fields;
};
double mu_value(const MuFunction& f, const Vec2& p);

// Cell centres x_i = x_min + (i + 0.5) (x_max - x_min) / nx, likewise y.
struct FieldGrid {
  double x_min = -6.0, x_max = 6.0, y_min = -9.0, y_max = 9.0;
  int nx = 120, ny = 180;
  Vec2 cell(int i, int j) const;
};
// values(i, j) at grid.cell(i, j); Eigen column-major, nx rows and ny columns.
Eigen::ArrayXXd evaluate_grid(const MuField& field, const FieldGrid& grid);
Eigen::ArrayXd evaluate_points(const MuField& field, std::span<const Vec2> points);
// n >= 2 points evenly from a to b inclusive; an n x m square of points.
std::vector<Vec2> line_points(const Vec2& a, const Vec2& b, int n);
std::vector<Vec2> square_points(const Vec2& corner, const Vec2& size, int n, int m);

struct MuMaximum {
  Vec2 pos = Vec2::Zero();
  double value = 0.0;
  int i = 0, j = 0;  // grid indices (j = 0 for point lists)
};
// Local maxima over the 8-neighbourhood (a plateau counts once, at its first cell in index order),
// best first, at most top_n (0 = all).
std::vector<MuMaximum> grid_maxima(const Eigen::ArrayXXd& values, const FieldGrid& grid, int top_n);
// Local maxima of values along an ordered point list (a line), best first.
std::vector<MuMaximum> line_maxima(const Eigen::ArrayXd& values, std::span<const Vec2> points,
                                   int top_n);

// ---------------------------------------------------------------------------------------------
// 6. Trajectory planners (§2.2.3, §4.3, §4.4, §6.2)
// ---------------------------------------------------------------------------------------------

// A 1D profile of constant-acceleration pieces from (x0, v0).
struct Profile1D {
  struct Piece {
    double duration = 0.0;
    double accel = 0.0;
  };
  double x0 = 0.0, v0 = 0.0;
  std::vector<Piece> pieces;
  double duration() const;
  // Position, velocity and acceleration at t (clamped to [0, duration]; after the end the
  // final velocity continues).
  void evaluate(double t, double& x, double& v, double& a) const;
};

// The trapezoidal planner (§2.2.3): one control step towards rest at x_target with its four
// cases, and the whole minimum-time plan to rest.
enum class TrapezoidCase : std::uint8_t {
  Accelerate,  // 1: moving away from the target (or starting): full effort towards it
  Cruise,      // 2: at vmax until braking must begin
  Decelerate,  // 3: braking to zero at the target
  OverSpeed,   // 4: above vmax: braking to vmax
  Arrived,
};
struct TrapezoidCommand {
  TrapezoidCase which = TrapezoidCase::Arrived;
  double accel = 0.0;
};
TrapezoidCommand trapezoid_command(double x, double v, double x_target, double vmax, double amax,
                                   double dt);
Profile1D plan_trapezoid(double x0, double v0, double x_target, double vmax, double amax);

// 1D bang-bang with |v| <= vmax, |a| <= amax. A start above vmax first brakes to vmax.
struct Limits1D {
  double vmax = 0.0;
  double amax = 0.0;
};
// Minimum time from (x0, v0) to (x1, v1); +inf when |v1| > vmax.
double min_time_1d(double x0, double v0, double x1, double v1, const Limits1D& lim);
// Whether (x1, v1) can be reached at exactly T.
bool feasible_at_time_1d(double x0, double v0, double x1, double v1, const Limits1D& lim, double T);
// A profile that arrives exactly at T (nullopt when infeasible).
std::optional<Profile1D> plan_at_time_1d(double x0, double v0, double x1, double v1,
                                         const Limits1D& lim, double T);

// Cubic polynomial (4.1)-(4.8) and its checks.
struct Cubic1D {
  double a0 = 0, a1 = 0, a2 = 0, a3 = 0;
  double t0 = 0, tf = 0;
  double q(double t) const;
  double qd(double t) const;
  double qdd(double t) const;
};
Cubic1D cubic_1d(double t0, double q0, double qd0, double tf, double qf, double qdf);  // (4.8)
double cubic_max_speed(const Cubic1D& c);  // (4.9)-(4.11), as magnitudes
double cubic_max_accel(const Cubic1D& c);  // (4.12), (4.13)
// Algorithm 4.1 (sampled at time_step) and the exact check (critical points of |v|^2; |a| is
// maximal at an end because it is convex in t).
bool cubic_2d_feasible_sampled(const Cubic1D& x, const Cubic1D& y, double vmax, double amax,
                               double time_step);
bool cubic_2d_feasible_exact(const Cubic1D& x, const Cubic1D& y, double vmax, double amax);
double cubic_2d_max_speed(const Cubic1D& x, const Cubic1D& y);

// (4.16) velocity limiting with the target projected `projection` behind the POI (§4.4).
struct VelocityLimit {
  Vec2 velocity = Vec2::Zero();  // desired velocity: dist_tp / t_bp towards the POI
  Vec2 target = Vec2::Zero();    // the projected target for the trapezoidal planner
  double speed = 0.0;
};
VelocityLimit velocity_limiting(const Vec2& robot, const Vec2& poi, double t_ball_to_poi,
                                double projection);

// §6.2: reach a position and velocity (and optionally a heading and rotation speed) at a given
// time, or as fast as possible, within norm bounds |v| <= vmax, |a| <= amax, and |omega| <=
// omega_max, |alpha| <= alpha_max. Axes x, y share an acceleration/speed split
// (cos alpha, sin alpha) searched for the earliest common time (Purwin & D'Andrea 2005), the
// faster axis re-planned to arrive exactly then; when no speed box holds both end velocities
// (or only a thin one), a straight braking phase along v0 and/or a straight final acceleration
// along v1 at amax frame the split. Rotation is synchronised to the same time. The result
// never exceeds the bounds (up to 1e-9 relative) unless the start itself does.
struct MotionState {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double theta = 0.0;
  double omega = 0.0;
};
struct TrajectoryRequest {
  MotionState from, to;
  std::optional<double> time;  // arrive exactly then; absent = fastest
  double vmax = 0.0, amax = 0.0;
  bool plan_rotation = false;
  double omega_max = 0.0, alpha_max = 0.0;
};
struct TrajectorySample {
  double t = 0.0;
  MotionState state;
};
struct Trajectory {
  bool feasible = false;
  std::string reason;  // why not feasible; empty otherwise
  double duration = 0.0;
  Profile1D x, y, theta;
  MotionState at(double t) const;
  // Samples from 0 to duration inclusive every dt (the last one at exactly duration).
  std::vector<TrajectorySample> samples(double dt) const;
};
// Always returns a trajectory: the requested one, or (infeasible) the best effort: the fastest
// one, towards the target velocity clipped to vmax when it exceeds it.
Trajectory plan_trajectory(const TrajectoryRequest& request);

}  // namespace mslsim::strategy
