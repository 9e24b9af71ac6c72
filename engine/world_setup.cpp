// The world's set-up: its parameters checked, and its Box2D bodies: the barrier at the edge of
// the safety border, the goals' posts and nets, the ball, and the robots' housings.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/housing_contact.h"
#include "engine/housing_halves.h"
#include "engine/world_impl.h"

namespace mslsim::engine {

namespace {

// Box2D treats contacts slower than this as inelastic (its default is 1 m/s, which would make
// a slow ball stick to a post); small enough for any rolling ball to bounce.
constexpr float kRestitutionThreshold = 0.05f;

// Collision categories: the ball never meets a robot inside Box2D (the engine applies the
// impact law itself, as PreSolve SetEnabled(false) on every ball-housing contact would, but
// without the contact cost).
constexpr std::uint16_t kCatBall = 0x1, kCatRobot = 0x2, kCatWall = 0x4, kCatGoal = 0x8;

}  // namespace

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

void World::Impl::build_field() {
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

void World::Impl::build_ball() {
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

void World::Impl::build_robot(int i) {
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
  // The 10-sided housing as two convex halves (housing_halves.h).
  const double density = p.robot.mass / housing_area();
  for (const b2PolygonShape& half : housing_halves()) {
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

}  // namespace mslsim::engine
