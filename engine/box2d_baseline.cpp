#include "engine/box2d_baseline.h"

#include <array>
#include <numbers>

#include <box2d/box2d.h>

#include "engine/box2d_overrides/box2d_overrides.h"
#include "engine/housing_contact.h"
#include "engine/housing_halves.h"

namespace mslsim::engine {

namespace {
b2Vec2 v2(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }
}  // namespace

struct Box2dBaseline::Impl {
  EngineParams p;
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::array<b2Body*, 2 * kRobotsPerTeam> robots{};
  b2Body* ball = nullptr;

  explicit Impl(const EngineParams& params) : p(params) {
    box2d_overrides_linked();
    world.SetAllowSleeping(false);
    const FieldGeometry& f = p.field;
    b2BodyDef fdef;
    b2Body* field = world.CreateBody(&fdef);
    const double bx = f.half_width() + f.border, by = f.half_length() + f.border;
    const b2Vec2 corners[4] = {v2(-bx, -by), v2(-bx, by), v2(bx, by), v2(bx, -by)};
    b2ChainShape barrier;
    barrier.CreateLoop(corners, 4);
    field->CreateFixture(&barrier, 0.0f);
    const double px = 0.5 * f.goal_width + f.goal_post_radius;
    for (double s : {-1.0, 1.0}) {
      const double py = s * (f.half_length() - 0.5 * f.line_width),
                   back = s * (f.half_length() + f.goal_depth);
      for (double sx : {-1.0, 1.0}) {
        b2CircleShape post;
        post.m_p = v2(sx * px, py);
        post.m_radius = static_cast<float>(f.goal_post_radius);
        field->CreateFixture(&post, 0.0f);
        b2EdgeShape side;
        side.SetTwoSided(v2(sx * px, py), v2(sx * px, back));
        field->CreateFixture(&side, 0.0f);
      }
      b2EdgeShape net;
      net.SetTwoSided(v2(-px, back), v2(px, back));
      field->CreateFixture(&net, 0.0f);
    }
    const float density = static_cast<float>(p.robot.mass / housing_area());
    for (int i = 0; i < 2 * kRobotsPerTeam; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.position = v2(-4.0 + 2.0 * (i % kRobotsPerTeam),
                        (i < kRobotsPerTeam ? -1.0 : 1.0) * (2.0 + 0.5 * i));
      robots[i] = world.CreateBody(&def);
      for (const b2PolygonShape& half : housing_halves()) robots[i]->CreateFixture(&half, density);
    }
    b2BodyDef bdef;
    bdef.type = b2_dynamicBody;
    bdef.bullet = true;
    bdef.fixedRotation = true;
    ball = world.CreateBody(&bdef);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(p.ball.radius);
    ball->CreateFixture(&circle, static_cast<float>(p.ball.mass / (std::numbers::pi *
                                                                   p.ball.radius * p.ball.radius)));
    ball->SetLinearVelocity(v2(1.0, 2.0));
  }
};

Box2dBaseline::Box2dBaseline(const EngineParams& params) : impl_(std::make_unique<Impl>(params)) {}
Box2dBaseline::~Box2dBaseline() = default;

void Box2dBaseline::set_robot_velocity(int i, double vx, double vy, double omega) {
  impl_->robots[i]->SetLinearVelocity(v2(vx, vy));
  impl_->robots[i]->SetAngularVelocity(static_cast<float>(omega));
}

void Box2dBaseline::step() { impl_->world.Step(static_cast<float>(impl_->p.dt), 8, 3); }

double Box2dBaseline::checksum() const {
  double s = impl_->ball->GetPosition().x;
  for (const b2Body* r : impl_->robots) s += r->GetPosition().x + r->GetPosition().y;
  return s;
}

double Box2dBaseline::profile_step_ms() const { return impl_->world.GetProfile().step; }

}  // namespace mslsim::engine
