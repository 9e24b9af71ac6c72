// The World: Box2D for robot bodies, walls, posts and nets; the engine's own laws for the
// ball's rolling and flight, ball-housing impacts, the ball handler, events and sensors.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "engine/ball_motion.h"
#include "engine/box2d_overrides/box2d_overrides.h"
#include "engine/box2d_overrides/fixture_boxes.h"
#include "engine/drive_limits.h"
#include "engine/engine.h"
#include "engine/housing_contact.h"
#include "engine/random_stream.h"
#include "engine/vec2_math.h"
#include "engine/vision.h"

namespace mslsim::engine {

namespace {

constexpr int kRobotCount = 2 * kRobotsPerTeam;

// Box2D solver iterations: the values Box2D's testbed and manual recommend.
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
// A ball pushed out of a housing is left this far outside it (m), so the next step starts apart.
constexpr double kSeparation = 1e-4;
// Rounding allowance (m) of the quick "too far apart" tests below: a distance taken in the
// global frame differs from the same distance in the robot frame by ~1e-16 relative, so with
// this margin the quick test never rejects what the exact test would accept.
constexpr double kQuickRejectMargin = 1e-6;

// Rounding allowance (m) of robot_clearance's nearest-first cut: Box2D measures in float
// (~1e-6 m over the field), far below this, so a robot cut off could never have a smaller gap.
constexpr double kClearanceRejectMargin = 1e-3;

// The housing's circumradius: no vertex is farther from the robot centre.
double housing_circumradius() {
  double r2 = 0.0;
  for (const Vec2& v : kHousingOutline) r2 = std::max(r2, dot(v, v));
  return std::sqrt(r2);
}
// Box2D treats contacts slower than this as inelastic (its default is 1 m/s, which would make
// a slow ball stick to a post); small enough for any rolling ball to bounce.
constexpr float kRestitutionThreshold = 0.05f;

// Collision categories: the ball never meets a robot inside Box2D (the engine applies the
// impact law itself, as PreSolve SetEnabled(false) on every ball-housing contact would, but
// without the contact cost).
constexpr std::uint16_t kCatBall = 0x1, kCatRobot = 0x2, kCatWall = 0x4, kCatGoal = 0x8;

enum class FixtureKind : std::uintptr_t { None = 0, Ball = 1, Robot = 2, Wall = 3, Goal = 4 };

std::uintptr_t tag(FixtureKind kind, int index = 0) {
  return (static_cast<std::uintptr_t>(kind) << 8) | static_cast<std::uintptr_t>(index);
}
FixtureKind kind_of(b2Fixture* f) {
  return static_cast<FixtureKind>(f->GetUserData().pointer >> 8);
}
int index_of(b2Fixture* f) { return static_cast<int>(f->GetUserData().pointer & 0xff); }

int robot_index(Team team, int id) {
  if (id < 1 || id > kRobotsPerTeam)
    throw std::out_of_range("robot id " + std::to_string(id) + " is not in 1.." +
                            std::to_string(kRobotsPerTeam));
  return (team == Team::Home ? 0 : kRobotsPerTeam) + id - 1;
}

b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 from_b2(const b2Vec2& v) { return {v.x, v.y}; }

void validate(const EngineParams& p) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("engine parameters: ") + what);
  };
  require(p.dt > 0.0 && std::isfinite(p.dt), "dt must be > 0");
  require(p.ball.radius > 0.0 && p.ball.mass > 0.0, "ball radius and mass must be > 0");
  require(p.ball.bdf < 0.0, "ball bdf must be < 0 (thesis (3.4))");
  require(p.ball.gravity > 0.0, "gravity must be > 0");
  require(p.ball.model == BallModel::ConstantDeceleration ||
              (p.ball.slide_to_roll_ratio > 0.0 && p.ball.slide_to_roll_ratio < 1.0 &&
               p.ball.slip_deceleration > 0.0),
          "slip_roll needs 0 < slide_to_roll_ratio < 1 and slip_deceleration > 0");
  require(p.robot.mass > 0.0 && p.robot.max_speed > 0.0, "robot mass and max speed must be > 0");
  require(p.sensors.rate_hz > 0.0 && p.sensors.latency >= 0.0, "sensor rate > 0, latency >= 0");
  require(p.field.length > 0.0 && p.field.width > 0.0, "field dimensions must be > 0");
}

struct RobotSlot {
  Team team = Team::Home;
  int id = 0;
  b2Body* body = nullptr;
  bool active = true;
  DriveCommand cmd;
  bool kick_armed = false;
  bool in_zone = false;  // the ball was in the capture zone last step: one decision per approach
  bool kicked_in_zone = false;  // this robot kicked the ball, which has not left its zone yet
  std::deque<Observation> frames;
  std::vector<Observation> spare;  // delivered or dropped frames, their storage reused
  FixtureBoxMemo boxes;  // the housing halves' last broad-phase boxes (box2d_overrides/fixture_boxes.h)
};

class ContactListener : public b2ContactListener {
 public:
  double ball_z = 0.0;
  double goal_height = 0.0;
  std::map<std::pair<int, int>, int> touching;  // robot pair -> touching fixture contacts
  std::vector<std::pair<std::pair<int, int>, double>> begun;  // this step: pair, closing speed

  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    // A ball above the crossbar flies over the posts and nets.
    const FixtureKind a = kind_of(contact->GetFixtureA()), b = kind_of(contact->GetFixtureB());
    if (((a == FixtureKind::Ball && b == FixtureKind::Goal) ||
         (a == FixtureKind::Goal && b == FixtureKind::Ball)) &&
        ball_z > goal_height)
      contact->SetEnabled(false);
  }

  void BeginContact(b2Contact* contact) override {
    auto pair = robot_pair(contact);
    if (!pair) return;
    if (touching[*pair]++ > 0) return;
    b2WorldManifold wm;
    contact->GetWorldManifold(&wm);
    const b2Vec2 point = contact->GetManifold()->pointCount > 0 ? wm.points[0]
                                                                 : contact->GetFixtureA()->GetBody()->GetPosition();
    const b2Vec2 va = contact->GetFixtureA()->GetBody()->GetLinearVelocityFromWorldPoint(point);
    const b2Vec2 vb = contact->GetFixtureB()->GetBody()->GetLinearVelocityFromWorldPoint(point);
    double closing = static_cast<double>(b2Dot(va - vb, wm.normal));  // normal points A -> B
    begun.push_back({*pair, closing});
  }

  void EndContact(b2Contact* contact) override {
    auto pair = robot_pair(contact);
    if (!pair) return;
    auto it = touching.find(*pair);
    if (it != touching.end() && --it->second <= 0) touching.erase(it);
  }

 private:
  static std::optional<std::pair<int, int>> robot_pair(b2Contact* contact) {
    b2Fixture* fa = contact->GetFixtureA();
    b2Fixture* fb = contact->GetFixtureB();
    if (kind_of(fa) != FixtureKind::Robot || kind_of(fb) != FixtureKind::Robot) return std::nullopt;
    const int a = index_of(fa), b = index_of(fb);
    if (a == b) return std::nullopt;
    return std::pair{std::min(a, b), std::max(a, b)};
  }
};

}  // namespace

struct World::Impl {
  EngineParams p;
  std::unique_ptr<b2World> b2;
  ContactListener listener;
  b2Body* ball_body = nullptr;
  std::array<RobotSlot, kRobotCount> robots;

  PlanarBall planar;
  VerticalBall vertical;
  bool in_goal = false;
  int holder = -1;
  bool out_goal = false, out_touch = false;

  struct Segment {
    Vec2 a, b;
  };
  std::vector<Segment> nets;  // the goal nets as Box2D has them, for keep_outside_nets()
  std::vector<Vec2> posts;    // the goal posts' centres

  RandomStream impact_rng, capture_rng, kick_rng;
  std::array<RandomStream, kRobotCount> sensor_rng;
  // Squared centre distances beyond which a ball cannot touch a housing / be in a capture zone.
  double contact_reach2 = 0.0;
  double zone_reach2 = 0.0;
  bool surely_apart(int i) const {
    const Vec2 d = ball_pos() - robot_pos(i);
    return dot(d, d) > contact_reach2;
  }
  std::int64_t frame_index = 0;

  std::int64_t steps = 0;
  WorldState state;
  std::vector<Event> events;

  Impl(const EngineParams& params, std::uint64_t seed, std::uint64_t episode) : p(params) {
    validate(p);
    const double contact_reach = housing_circumradius() + p.ball.radius + kQuickRejectMargin;
    contact_reach2 = contact_reach * contact_reach;
    const double zone_reach = p.robot.capture_range + kQuickRejectMargin;
    zone_reach2 = zone_reach * zone_reach;
    box2d_overrides_linked();
    impact_rng = RandomStream(derive_stream_seed(seed, episode, kStreamImpacts));
    capture_rng = RandomStream(derive_stream_seed(seed, episode, kStreamCaptures));
    kick_rng = RandomStream(derive_stream_seed(seed, episode, kStreamKicks));
    for (int i = 0; i < kRobotCount; ++i)
      sensor_rng[i] = RandomStream(derive_stream_seed(seed, episode, kStreamSensorsBase + i));
    listener.goal_height = p.field.goal_height;

    b2 = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // top view: no gravity in the plane
    b2->SetAllowSleeping(false);
    b2->SetContactListener(&listener);
    build_field();
    build_ball();
    for (int i = 0; i < kRobotCount; ++i) build_robot(i);
    sync_state();
    refresh_line_flags();
  }

  // ---- construction ----

  void build_field() {
    const FieldGeometry& f = p.field;
    b2BodyDef def;
    b2Body* field = b2->CreateBody(&def);
    b2FixtureDef fd;
    fd.friction = static_cast<float>(p.robot.contact_friction);
    fd.restitution = 0.0f;
    // Barrier at the outer edge of the safety border.
    const float bx = static_cast<float>(f.half_width() + f.border);
    const float by = static_cast<float>(f.half_length() + f.border);
    // Clockwise: Box2D 2.4 chains are one-sided and collide on the right of each edge.
    const b2Vec2 corners[4] = {{-bx, -by}, {-bx, by}, {bx, by}, {bx, -by}};
    b2ChainShape barrier;
    barrier.CreateLoop(corners, 4);
    fd.shape = &barrier;
    fd.filter.categoryBits = kCatWall;
    fd.filter.maskBits = kCatBall | kCatRobot;
    fd.userData.pointer = tag(FixtureKind::Wall);
    field->CreateFixture(&fd);
    // Goals: two posts on the goal line (their diameter is the line width), side nets along
    // the posts' centres and a back net goal_depth behind the line.
    fd.filter.categoryBits = kCatGoal;
    fd.userData.pointer = tag(FixtureKind::Goal);
    const double px = 0.5 * f.goal_width + f.goal_post_radius;
    for (double s : {-1.0, 1.0}) {
      const double post_y = s * (f.half_length() - 0.5 * f.line_width);
      const double back_y = s * (f.half_length() + f.goal_depth);
      for (double sx : {-1.0, 1.0}) {
        b2CircleShape post;
        post.m_p = to_b2({sx * px, post_y});
        post.m_radius = static_cast<float>(f.goal_post_radius);
        posts.push_back({sx * px, post_y});
        fd.shape = &post;
        field->CreateFixture(&fd);
        b2EdgeShape side;
        side.SetTwoSided(to_b2({sx * px, post_y}), to_b2({sx * px, back_y}));
        nets.push_back({{sx * px, post_y}, {sx * px, back_y}});
        fd.shape = &side;
        field->CreateFixture(&fd);
      }
      b2EdgeShape back;
      back.SetTwoSided(to_b2({-px, back_y}), to_b2({px, back_y}));
      nets.push_back({{-px, back_y}, {px, back_y}});
      fd.shape = &back;
      field->CreateFixture(&fd);
    }
  }

  void build_ball() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.bullet = true;
    def.fixedRotation = true;  // the ball's spin is the engine's (PlanarBall::roll)
    ball_body = b2->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(p.ball.radius);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = static_cast<float>(p.ball.mass / (std::numbers::pi * p.ball.radius * p.ball.radius));
    fd.friction = 0.0f;
    fd.restitution = static_cast<float>(p.ball.wall_restitution);
    fd.restitutionThreshold = kRestitutionThreshold;
    fd.filter.categoryBits = kCatBall;
    fd.filter.maskBits = kCatWall | kCatGoal;
    fd.userData.pointer = tag(FixtureKind::Ball);
    ball_body->CreateFixture(&fd);
  }

  void build_robot(int i) {
    RobotSlot& r = robots[i];
    r.team = i < kRobotsPerTeam ? Team::Home : Team::Away;
    r.id = i % kRobotsPerTeam + 1;
    // Until placed, robots wait in the safety border beside their own half, 1 m apart.
    const double side = r.team == Team::Home ? -1.0 : 1.0;
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position = to_b2({-(p.field.half_width() + 0.5 * p.field.border), side * (1.0 + (r.id - 1))});
    def.userData.pointer = reinterpret_cast<std::uintptr_t>(&r.boxes);
    r.body = b2->CreateBody(&def);
    // The 10-sided housing as two convex halves (Box2D allows 8 vertices per polygon).
    const double density = p.robot.mass / housing_area();
    for (double s : {1.0, -1.0}) {
      b2Vec2 v[7];
      int n = 0;
      v[n++] = to_b2({kHousingOutline[1].x, 0.0});
      for (int k = 1; k <= 5; ++k) v[n++] = to_b2({kHousingOutline[k].x, s * kHousingOutline[k].y});
      v[n++] = to_b2({kHousingOutline[5].x, 0.0});
      b2PolygonShape half;
      half.Set(v, n);
      b2FixtureDef fd;
      fd.shape = &half;
      fd.density = static_cast<float>(density);
      fd.friction = static_cast<float>(p.robot.contact_friction);
      fd.restitution = static_cast<float>(p.robot.contact_restitution);
      fd.filter.categoryBits = kCatRobot;
      fd.filter.maskBits = kCatRobot | kCatWall | kCatGoal;
      fd.userData.pointer = tag(FixtureKind::Robot, i);
      r.body->CreateFixture(&fd);
    }
  }

  // ---- geometry helpers ----

  // The ball's velocity is kept in double (planar.v): Box2D stores floats, and rounding each
  // step's constant deceleration through them would drift by 1e-4 m/s over a roll.
  Vec2 ball_pos() const { return from_b2(ball_body->GetPosition()); }
  Vec2 ball_vel() const { return planar.v; }
  void set_ball_velocity(Vec2 vel) {
    planar.v = vel;
    ball_body->SetLinearVelocity(to_b2(vel));
  }
  void set_ball(Vec2 pos, Vec2 vel) {
    ball_body->SetTransform(to_b2(pos), 0.0f);
    set_ball_velocity(vel);
  }
  // After a Box2D step: a changed velocity means a post, net or barrier contact.
  void adopt_box2d_ball_velocity() {
    const b2Vec2 now = ball_body->GetLinearVelocity();
    const b2Vec2 set = to_b2(planar.v);
    if (now.x != set.x || now.y != set.y) planar.v = from_b2(now);
  }
  Vec2 robot_pos(int i) const { return from_b2(robots[i].body->GetPosition()); }
  double robot_theta(int i) const { return robots[i].body->GetAngle(); }
  DriveState robot_motion(int i) const {
    return {from_b2(robots[i].body->GetLinearVelocity()), robots[i].body->GetAngularVelocity()};
  }
  Vec2 point_velocity(int i, Vec2 world_point) const {
    const DriveState m = robot_motion(i);
    return m.v + cross(m.omega, world_point - robot_pos(i));
  }
  Vec2 to_world(int i, Vec2 local) const { return robot_pos(i) + rotate(local, robot_theta(i)); }

  void push_event(Event e) {
    e.t = state.t;
    if (e.kind != EventKind::RobotContact && e.x == 0.0 && e.y == 0.0) {
      const Vec2 b = ball_pos();
      e.x = b.x;
      e.y = b.y;
    }
    events.push_back(e);
  }
  Event robot_event(EventKind kind, int i) const {
    Event e;
    e.kind = kind;
    e.team = robots[i].team;
    e.id = robots[i].id;
    const Vec2 b = ball_pos();
    e.x = b.x;
    e.y = b.y;
    return e;
  }

  // ---- the ball handler ----

  void hold_at_mouth(int i) {
    const Vec2 centre = to_world(i, {kMouth.x + p.ball.radius - p.robot.handler_depth, 0.0});
    const Vec2 v = point_velocity(i, centre);
    set_ball(centre, v);
    planar = {v, v};  // the handler wheels roll the ball in its natural direction
    vertical = {};
  }

  // The ball leaves the mouth: just outside the front face, moving with the front face.
  Vec2 release_to_front(int i) {
    const Vec2 centre = to_world(i, {kMouth.x + p.ball.radius + kSeparation, 0.0});
    const Vec2 v = point_velocity(i, centre);
    set_ball(centre, v);
    planar = {v, v};
    vertical = {};
    holder = -1;
    robots[i].in_zone = true;  // no new capture until the ball has left the zone
    return v;
  }

  void release(int i) {
    release_to_front(i);
    push_event(robot_event(EventKind::Release, i));
  }

  bool in_capture_zone(int i) const {
    const Vec2 rel = ball_pos() - robot_pos(i);
    if (dot(rel, rel) > zone_reach2) return false;  // beyond capture_range (quick test)
    const Vec2 local = rotate(rel, -robot_theta(i));
    const double d = norm(local);
    return vertical.z < p.ball.radius && d <= p.robot.capture_range &&
           std::abs(std::atan2(local.y, local.x)) <= p.robot.capture_half_angle;
  }

  void kick(int i) {
    const RobotSlot& r = robots[i];
    const bool was_held = holder == i;
    const Vec2 spin = planar.roll;
    double speed = std::clamp(std::isfinite(r.cmd.kick_speed) ? r.cmd.kick_speed : 0.0, 0.0,
                              p.robot.max_kick_speed);
    double angle = std::isfinite(r.cmd.kick_lob_angle) ? r.cmd.kick_lob_angle : 0.0;
    if (angle > 0.0) {
      angle = std::clamp(angle, p.robot.min_lob_angle, p.robot.max_lob_angle);
      speed = std::min(speed, p.robot.max_lob_speed);
    } else {
      angle = 0.0;
    }
    // The kicker's spread (robot.kick_*_noise): drawn only when configured, from its own stream,
    // so that an exact kicker leaves every other stream's draws as they were.
    double spread = 0.0;
    if (p.robot.kick_speed_noise > 0.0) speed = std::max(0.0, speed * (1.0 + p.robot.kick_speed_noise * kick_rng.normal()));
    if (p.robot.kick_angle_noise > 0.0) spread = p.robot.kick_angle_noise * kick_rng.normal();
    const Vec2 heading = rotate({1.0, 0.0}, robot_theta(i) + spread);
    Vec2 v;
    if (was_held) {
      v = release_to_front(i);
    } else {
      v = point_velocity(i, ball_pos());
      robots[i].in_zone = true;
    }
    robots[i].kicked_in_zone = true;
    v = v + (speed * std::cos(angle)) * heading;
    set_ball_velocity(v);
    // A held ball leaves with the handler's roll; a ball kicked from reach keeps its own spin.
    planar.roll = was_held ? planar.roll : spin;
    if (p.ball.model == BallModel::ConstantDeceleration) planar.roll = v;
    vertical = {0.0, speed * std::sin(angle)};
    holder = -1;
    Event e = robot_event(EventKind::Touch, i);
    e.how = TouchHow::Kick;
    push_event(e);
  }

  // One capture decision per approach: taken when the ball is in the zone with the handler on
  // and the robot within the with-ball limits (a handler switched on, or a robot slowing down,
  // while the ball waits in the zone still gets its decision); after a kick, a release or a
  // failed decision, the ball must leave the zone first.
  void try_capture() {
    bool captured = false;
    for (int i = 0; i < kRobotCount; ++i) {
      RobotSlot& r = robots[i];
      if (!r.active) continue;
      if (captured) continue;  // the ball is in another mouth now
      if (!in_capture_zone(i)) {
        r.in_zone = false;
        continue;
      }
      if (r.in_zone || !r.cmd.handler_on) continue;
      // Too fast for the handler: no decision yet (it comes once the robot has slowed down).
      if (!within_ball_limits(robot_motion(i), robot_theta(i), p.robot, norm(kMouth))) continue;
      r.in_zone = true;
      const Vec2 mouth = to_world(i, kMouth);
      const double rel = norm(ball_vel() - point_velocity(i, mouth));
      double probability = 0.0;
      if (rel <= p.robot.capture_speed_certain) probability = 1.0;
      else if (rel < p.robot.capture_speed_max)
        probability = (p.robot.capture_speed_max - rel) /
                      (p.robot.capture_speed_max - p.robot.capture_speed_certain);
      if (!(probability >= 1.0 || (probability > 0.0 && capture_rng.uniform() < probability))) continue;
      holder = i;
      captured = true;
      hold_at_mouth(i);
      Event e = robot_event(EventKind::Touch, i);
      e.how = TouchHow::Capture;
      push_event(e);
    }
  }

  // ---- ball-housing impacts (DESIGN §3: rigid-body restitution at the contact point) ----

  bool impact_with(int i) {
    const double r_ball = p.ball.radius;
    const double theta = robot_theta(i);
    const Vec2 pos = robot_pos(i);
    const auto contact = housing_contact(rotate(ball_pos() - pos, -theta), r_ball);
    if (!contact) return false;
    const Vec2 n = rotate(contact->normal, theta);
    const Vec2 cp = pos + rotate(contact->point, theta);
    const Vec2 v_s = point_velocity(i, cp);
    const Vec2 v_b = ball_vel();
    const Vec2 u = v_b - v_s;
    const double u_n = dot(u, n);
    Vec2 v_after = v_b;
    if (u_n < 0.0) {  // approaching: one impact per approach
      double e_n = p.impact.e_n, e_t = p.impact.e_t;
      if (p.impact.noise > 0.0) {
        e_n = std::clamp(e_n + p.impact.noise * impact_rng.normal(), 0.0, 1.0);
        e_t = std::clamp(e_t + p.impact.noise * impact_rng.normal(), 0.0, 1.0);
      }
      const Vec2 u_t = u - u_n * n;
      v_after = v_s + (-e_n * u_n) * n + e_t * u_t;
      const TouchHow how = dot(v_s, n) >= p.impact.push_speed ? TouchHow::Push : TouchHow::Bounce;
      Event impact = robot_event(EventKind::Impact, i);
      impact.how = how;
      impact.v_before = v_b;
      impact.v_after = v_after;
      impact.v_surface = v_s;
      impact.normal = n;
      impact.face = contact->face;
      push_event(impact);
      Event touch = robot_event(EventKind::Touch, i);
      touch.how = how;
      touch.face = contact->face;
      push_event(touch);
    }
    // Never leave the ball inside the housing: out along the normal.
    set_ball(cp + (r_ball + kSeparation) * n, v_after);
    if (p.ball.model == BallModel::ConstantDeceleration) planar.roll = v_after;
    return u_n < 0.0;
  }

  // A ball pushed out of a housing against the barrier would be pushed through it (Box2D's
  // chain is one-sided): keep it inside, bouncing off as Box2D would.
  void keep_inside_barrier() {
    const double lim_x = p.field.half_width() + p.field.border - p.ball.radius;
    const double lim_y = p.field.half_length() + p.field.border - p.ball.radius;
    Vec2 pos = ball_pos(), v = ball_vel();
    bool moved = false;
    auto clamp_axis = [&](double& x, double& vx, double lim) {
      if (std::abs(x) <= lim) return;
      const double side = x > 0.0 ? 1.0 : -1.0;
      x = side * lim;
      if (vx * side > 0.0) vx = -p.ball.wall_restitution * vx;
      moved = true;
    };
    clamp_axis(pos.x, v.x, lim_x);
    clamp_axis(pos.y, v.y, lim_y);
    if (moved) set_ball(pos, v);
  }

  // Likewise a ball squeezed between a housing and a net or post must not be pushed through
  // it (into the goal from outside, or out of it): back to the side it came from, touching.
  void keep_outside_nets(Vec2 before) {
    if (vertical.z > p.field.goal_height) return;  // above the nets
    Vec2 pos = ball_pos(), v = ball_vel();
    bool moved = false;
    for (const Segment& net : nets) {
      const Vec2 d = net.b - net.a;
      const double len = norm(d);
      const Vec2 nrm{-d.y / len, d.x / len};
      const double s0 = dot(before - net.a, nrm), s1 = dot(pos - net.a, nrm);
      if (s0 == 0.0 || s0 * s1 > 0.0) continue;  // still on its side
      const Vec2 x = before + (s0 / (s0 - s1)) * (pos - before);
      const double u = dot(x - net.a, d) / (len * len);
      if (u < 0.0 || u > 1.0) continue;  // passed beside the net, not through it
      const double side = s0 > 0.0 ? 1.0 : -1.0;
      pos = pos + (side * p.ball.radius - s1) * nrm;
      const double vn = dot(v, nrm);
      if (vn * side < 0.0) v = v - ((1.0 + p.ball.wall_restitution) * vn) * nrm;
      moved = true;
    }
    // A post: out on the side the ball came from.
    const double reach = p.field.goal_post_radius + p.ball.radius;
    for (const Vec2& post : posts) {
      const Vec2 off = pos - post;
      if (dot(off, off) >= reach * reach) continue;
      Vec2 from = before - post;
      const double len = norm(from);
      if (len == 0.0) continue;
      from = (1.0 / len) * from;
      pos = post + (reach + kSeparation) * from;
      const double vn = dot(v, from);
      if (vn < 0.0) v = v - ((1.0 + p.ball.wall_restitution) * vn) * from;
      moved = true;
    }
    if (moved) set_ball(pos, v);
  }

  void impacts() {
    if (in_goal || vertical.z > p.robot.height) return;  // a lob flies over the robots
    const Vec2 before = ball_pos();
    for (int i = 0; i < kRobotCount; ++i) {
      if (!robots[i].active) continue;
      if (holder == i) continue;
      if (surely_apart(i)) continue;  // no contact: the exact tests below would find none
      if (holder >= 0) {
        // Another housing reaching a held ball knocks it out of the handler.
        const auto c = housing_contact(rotate(ball_pos() - robot_pos(i), -robot_theta(i)), p.ball.radius);
        if (!c) continue;
        release(holder);
      }
      impact_with(i);
    }
    keep_outside_nets(before);
    keep_inside_barrier();
  }

  // ---- lines and goals ----

  void refresh_line_flags() {
    const Vec2 b = ball_pos();
    out_goal = std::abs(b.y) - p.ball.radius > p.field.half_length();
    out_touch = std::abs(b.x) - p.ball.radius > p.field.half_width();
  }

  void lines_and_goals() {
    const Vec2 b = ball_pos();
    const FieldGeometry& f = p.field;
    const bool goal_now = std::abs(b.y) - p.ball.radius > f.half_length();
    const bool touch_now = std::abs(b.x) - p.ball.radius > f.half_width();
    if (touch_now && !out_touch) {
      Event e;
      e.kind = EventKind::LineCrossed;
      e.line = Line::Touch;
      e.z = vertical.z;
      push_event(e);
    }
    if (goal_now && !out_goal) {
      Event e;
      e.kind = EventKind::LineCrossed;
      e.line = Line::Goal;
      e.z = vertical.z;
      push_event(e);
      if (!in_goal && vertical.z <= f.goal_height &&
          std::abs(b.x) < 0.5 * f.goal_width + f.goal_post_radius) {
        Event g = e;
        g.kind = EventKind::GoalEntered;
        push_event(g);
        in_goal = true;  // the net keeps the ball
        if (holder >= 0) holder = -1;
      }
    }
    out_goal = goal_now;
    out_touch = touch_now;
    if (in_goal) {
      set_ball_velocity({});
      planar = {};
      vertical = {};
    }
  }

  // ---- the step ----

  void step() {
    events.clear();
    const double dt = p.dt;
    // Drive: every command becomes a limited set-point from the current motion.
    for (int i = 0; i < kRobotCount; ++i) {
      RobotSlot& r = robots[i];
      if (!r.active) continue;
      const DriveState next = limit_drive(robot_motion(i), robot_theta(i), r.cmd, p.robot, holder == i, dt);
      r.body->SetLinearVelocity(to_b2(next.v));
      r.body->SetAngularVelocity(static_cast<float>(next.omega));
    }
    // The ball's own deceleration on the floor (Box2D damping is exponential, not constant).
    if (in_goal) {
      set_ball_velocity({});
    } else if (holder < 0 && !airborne(vertical)) {
      floor_step(planar, p.ball, dt);
      set_ball_velocity(planar.v);
    } else {
      set_ball_velocity(planar.v);
    }
    listener.ball_z = vertical.z;
    listener.begun.clear();
    b2->Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
    ++steps;
    state.t = static_cast<double>(steps) * dt;
    adopt_box2d_ball_velocity();
    if (holder < 0 && !in_goal) flight_step(vertical, p.ball, dt);

    for (const auto& [pair, closing] : listener.begun) {
      Event e;
      e.kind = EventKind::RobotContact;
      e.team = robots[pair.first].team;
      e.id = robots[pair.first].id;
      e.other_team = robots[pair.second].team;
      e.other_id = robots[pair.second].id;
      e.closing_speed = closing;
      const Vec2 a = robot_pos(pair.first), b = robot_pos(pair.second);
      e.x = 0.5 * (a.x + b.x);
      e.y = 0.5 * (a.y + b.y);
      push_event(e);
    }

    // The holder keeps the ball while the handler is on and the motion within its limits.
    if (holder >= 0) {
      const int h = holder;
      if (!robots[h].cmd.handler_on ||
          !within_ball_limits(robot_motion(h), robot_theta(h), p.robot, norm(kMouth)))
        release(h);
      else
        hold_at_mouth(h);
    }
    // Kicks: an armed kicker fires once the ball is in the mouth or within reach.
    for (int i = 0; i < kRobotCount; ++i) {
      RobotSlot& r = robots[i];
      if (!r.active) continue;
      if (r.kicked_in_zone && !in_capture_zone(i)) r.kicked_in_zone = false;
      if (!r.kick_armed || in_goal) continue;
      // A ball this robot has kicked must leave the zone first (a kick re-armed every tick
      // fires once per ball); a ball that merely waits in reach (a capture declined, the
      // handler off) is kicked when the kicker fires, as a real kicker would.
      if (holder == i || (holder < 0 && !r.kicked_in_zone && in_capture_zone(i))) {
        kick(i);
        r.kick_armed = false;
      }
    }
    if (holder < 0 && !in_goal) try_capture();
    impacts();
    lines_and_goals();
    sync_state();
    capture_frames();
  }

  // ---- state and sensors ----

  void sync_state() {
    const Vec2 b = ball_pos(), v = ball_vel();
    state.ball = {b.x, b.y, vertical.z, v.x, v.y, vertical.vz, in_goal,
                  p.ball.model == BallModel::SlipThenRoll && holder < 0 && is_sliding(planar)};
    state.robots.resize(kRobotCount);
    for (int i = 0; i < kRobotCount; ++i) {
      const RobotSlot& r = robots[i];
      RobotState& s = state.robots[i];
      const Vec2 pos = robot_pos(i);
      const DriveState m = robot_motion(i);
      s.team = r.team;
      s.id = r.id;
      s.x = pos.x;
      s.y = pos.y;
      s.theta = remainder_two_pi(robot_theta(i));
      s.vx = r.active ? m.v.x : 0.0;
      s.vy = r.active ? m.v.y : 0.0;
      s.omega = r.active ? m.omega : 0.0;
      s.has_ball = holder == i;
      s.active = r.active;
    }
  }

  void capture_frames() {
    const double period = 1.0 / p.sensors.rate_hz;
    if (state.t + 1e-9 < static_cast<double>(frame_index) * period) return;
    ++frame_index;
    for (int i = 0; i < kRobotCount; ++i) {
      RobotSlot& r = robots[i];
      if (!r.active) continue;
      Observation o;
      if (!r.spare.empty()) {
        o = std::move(r.spare.back());
        r.spare.pop_back();
      }
      capture_observation(state, static_cast<std::size_t>(i), p.sensors, sensor_rng[i], o);
      r.frames.push_back(std::move(o));
      // Frames superseded by a newer deliverable one are never returned: drop them, so the
      // queue stays at latency x rate frames even for a robot nobody observes.
      while (r.frames.size() >= 2 &&
             r.frames[1].t_capture + p.sensors.latency <= state.t + 1e-9) {
        r.spare.push_back(std::move(r.frames.front()));
        r.frames.pop_front();
      }
    }
  }

  std::optional<Observation> observe(int i) {
    Observation o;
    if (!observe(i, o)) return std::nullopt;
    return o;
  }

  bool observe(int i, Observation& out) {
    RobotSlot& r = robots[i];
    bool found = false;
    while (!r.frames.empty() && r.frames.front().t_capture + p.sensors.latency <= state.t + 1e-9) {
      std::swap(out, r.frames.front());
      r.spare.push_back(std::move(r.frames.front()));
      r.frames.pop_front();
      found = true;
    }
    return found;
  }
};

World::World(const EngineParams& params, std::uint64_t seed, std::uint64_t episode)
    : impl_(std::make_unique<Impl>(params, seed, episode)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const EngineParams& World::params() const { return impl_->p; }
const FieldGeometry& World::field() const { return impl_->p.field; }

void World::place_ball(double x, double y, double z, double vx, double vy, double vz) {
  for (double v : {x, y, z, vx, vy, vz})
    if (!std::isfinite(v)) throw std::invalid_argument("place_ball: non-finite value");
  Impl& w = *impl_;
  if (w.holder >= 0) w.holder = -1;
  w.set_ball({x, y}, {vx, vy});
  w.planar = {{vx, vy}, {vx, vy}};  // placed rolling
  w.vertical = {std::max(z, 0.0), vz};
  w.in_goal = false;
  for (auto& r : w.robots) r.in_zone = r.kicked_in_zone = false;
  w.refresh_line_flags();
  w.sync_state();
}

void World::place_robot(Team team, int id, Pose pose, Vec2 velocity, double omega) {
  for (double v : {pose.x, pose.y, pose.theta, velocity.x, velocity.y, omega})
    if (!std::isfinite(v)) throw std::invalid_argument("place_robot: non-finite value");
  Impl& w = *impl_;
  const int i = robot_index(team, id);
  if (w.holder == i) w.holder = -1;  // the ball stays where it was
  b2Body* body = w.robots[i].body;
  body->SetTransform(to_b2({pose.x, pose.y}), static_cast<float>(pose.theta));
  body->SetLinearVelocity(to_b2(velocity));
  body->SetAngularVelocity(static_cast<float>(omega));
  w.robots[i].in_zone = w.robots[i].kicked_in_zone = false;
  w.sync_state();
}

void World::set_robot_active(Team team, int id, bool active) {
  Impl& w = *impl_;
  const int i = robot_index(team, id);
  if (!active && w.holder == i) w.holder = -1;
  w.robots[i].active = active;
  w.robots[i].body->SetEnabled(active);
  if (!active) {
    w.robots[i].frames.clear();
    w.robots[i].body->SetLinearVelocity({0.0f, 0.0f});
    w.robots[i].body->SetAngularVelocity(0.0f);
  }
  w.sync_state();
}

void World::command(Team team, int id, const DriveCommand& cmd) {
  RobotSlot& r = impl_->robots[robot_index(team, id)];
  r.cmd = cmd;
  r.kick_armed = cmd.kick;
}

void World::step() { impl_->step(); }
double World::time() const { return impl_->state.t; }
const WorldState& World::state() const { return impl_->state; }
const RobotState& World::robot(Team team, int id) const {
  return impl_->state.robots[robot_index(team, id)];
}
std::span<const Event> World::events() const { return impl_->events; }
std::optional<Observation> World::observe(Team team, int id) {
  return impl_->observe(robot_index(team, id));
}

bool World::observe(Team team, int id, Observation& out) {
  return impl_->observe(robot_index(team, id), out);
}

double World::robot_clearance(Team team, int id, Pose pose) const {
  for (double v : {pose.x, pose.y, pose.theta})
    if (!std::isfinite(v)) throw std::invalid_argument("robot_clearance: non-finite pose");
  const Impl& w = *impl_;
  const int i = robot_index(team, id);
  const b2Transform at(to_b2({pose.x, pose.y}), b2Rot(static_cast<float>(pose.theta)));
  // The other robots nearest first, by a lower bound of their gap: the centre distance less
  // two housings' reach (circumradius and Box2D's skin). Once that bound exceeds the smallest
  // gap found (by more than Box2D's float rounding), no farther robot can lower it: the same
  // minimum as measuring every pair.
  const double reach = 2.0 * (housing_circumradius() + static_cast<double>(b2_polygonRadius));
  std::array<std::pair<double, int>, kRobotCount> near{};
  int n = 0;
  for (int j = 0; j < static_cast<int>(w.robots.size()); ++j) {
    if (j == i || !w.robots[j].active) continue;
    const b2Vec2 d = w.robots[j].body->GetPosition() - at.p;
    near[n++] = {std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)) - reach, j};
  }
  std::sort(near.begin(), near.begin() + n);
  double gap = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    if (near[k].first > gap + kClearanceRejectMargin) break;
    const b2Body* other = w.robots[near[k].second].body;
    for (const b2Fixture* a = w.robots[i].body->GetFixtureList(); a; a = a->GetNext())
      for (const b2Fixture* b = other->GetFixtureList(); b; b = b->GetNext()) {
        b2DistanceInput in;
        in.proxyA.Set(a->GetShape(), 0);
        in.proxyB.Set(b->GetShape(), 0);
        in.transformA = at;
        in.transformB = other->GetTransform();
        in.useRadii = true;  // the polygons' skin counts: Box2D keeps bodies that far apart
        b2SimplexCache cache;
        cache.count = 0;
        b2DistanceOutput out;
        b2Distance(&out, &cache, &in);
        gap = std::min(gap, static_cast<double>(out.distance));
      }
  }
  return gap;
}

std::optional<std::pair<Team, int>> World::ball_holder() const {
  if (impl_->holder < 0) return std::nullopt;
  const RobotSlot& r = impl_->robots[impl_->holder];
  return std::pair{r.team, r.id};
}

std::uint64_t World::state_hash() const {
  // FNV-1a 64 over the bit patterns of the truth.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    for (int k = 0; k < 8; ++k) {
      h ^= (bits >> (8 * k)) & 0xff;
      h *= 0x100000001b3ULL;
    }
  };
  const WorldState& s = impl_->state;
  mix(s.t);
  const BallState& b = s.ball;
  for (double v : {b.x, b.y, b.z, b.vx, b.vy, b.vz}) mix(v);
  mix(b.in_goal ? 1.0 : 0.0);
  for (const RobotState& r : s.robots) {
    for (double v : {r.x, r.y, r.theta, r.vx, r.vy, r.omega}) mix(v);
    mix((r.has_ball ? 1.0 : 0.0) + (r.active ? 2.0 : 0.0));
  }
  return h;
}

}  // namespace mslsim::engine
