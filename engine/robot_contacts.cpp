// Box2D's contact callbacks: two robots that start touching become a RobotContact event with
// their closing speed, and a ball above the crossbar flies over the posts and nets.
#include <algorithm>

#include "engine/world_impl.h"

namespace mslsim::engine {

void ContactListener::PreSolve(b2Contact* contact, const b2Manifold*) {
  // A ball above the crossbar flies over the posts and nets.
  const FixtureKind a = kind_of(contact->GetFixtureA()), b = kind_of(contact->GetFixtureB());
  if (((a == FixtureKind::Ball && b == FixtureKind::Goal) ||
       (a == FixtureKind::Goal && b == FixtureKind::Ball)) &&
      ball_z > goal_height)
    contact->SetEnabled(false);
}

void ContactListener::BeginContact(b2Contact* contact) {
  auto pair = robot_pair(contact);
  if (!pair) return;
  if (touching[*pair]++ > 0) return;
  b2WorldManifold wm;
  contact->GetWorldManifold(&wm);
  const b2Vec2 point = contact->GetManifold()->pointCount > 0
                           ? wm.points[0]
                           : contact->GetFixtureA()->GetBody()->GetPosition();
  const b2Vec2 va = contact->GetFixtureA()->GetBody()->GetLinearVelocityFromWorldPoint(point);
  const b2Vec2 vb = contact->GetFixtureB()->GetBody()->GetLinearVelocityFromWorldPoint(point);
  double closing = static_cast<double>(b2Dot(va - vb, wm.normal));  // normal points A -> B
  begun.push_back({*pair, closing});
}

void ContactListener::EndContact(b2Contact* contact) {
  auto pair = robot_pair(contact);
  if (!pair) return;
  auto it = touching.find(*pair);
  if (it != touching.end() && --it->second <= 0) touching.erase(it);
}

std::optional<std::pair<int, int>> ContactListener::robot_pair(b2Contact* contact) {
  b2Fixture* fa = contact->GetFixtureA();
  b2Fixture* fb = contact->GetFixtureB();
  if (kind_of(fa) != FixtureKind::Robot || kind_of(fb) != FixtureKind::Robot) return std::nullopt;
  const int a = index_of(fa), b = index_of(fb);
  if (a == b) return std::nullopt;
  return std::pair{std::min(a, b), std::max(a, b)};
}

// The contacts begun in this step's Box2D step, as events between the two robots' centres.
void World::Impl::robot_contact_events() {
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
}

}  // namespace mslsim::engine
