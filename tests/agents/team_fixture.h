// A team of five on the 2024 field for the tests of the agents' parts: scenes filled by hand
// (no worldmodel behind them, its flags all clear), every robot in play with a role, the
// default parameters (the in-class defaults are the schema's, test_agent_params.cpp).
#pragma once

#include <array>

#include "agents/team_view.h"

namespace mslsim::agents::test {

struct TeamFixture {
  AgentParams p;
  FieldGeometry f = kFieldMsl2024;
  std::array<Scene, kRobotsPerTeam> scenes;
  std::array<WorldModel, kRobotsPerTeam> wm;
  std::array<bool, kRobotsPerTeam> active{true, true, true, true, true};
  // Robot 1 keeps goal, 2 is attacker main, 3 attacker assist, 4 and 5 defend.
  RoleTable roles{Role::Goalkeeper, Role::AttackerMain, Role::AttackerAssist, Role::DefenderMain,
                  Role::DefenderAssist};
  std::array<strategy::RobotPose, kRobotsPerTeam> set_pose{};
  GamePhase game;
  AssistSpot assist;
  TeamView view{p, f, scenes, wm, active, roles, set_pose, game, assist};

  TeamFixture() {
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      Scene& s = scenes[i];
      s.field = &f;
      s.params = &p;
      s.self_id = i + 1;
      s.bdf = p.model.bdf;
      for (int j = 0; j < kRobotsPerTeam; ++j) s.mates[j].id = j + 1;
    }
    place(1, V2(0.0, -f.half_length() + 0.5), 0.5 * 3.141592653589793);
  }
  TeamFixture(const TeamFixture&) = delete;  // the view and the scenes point into this object
  TeamFixture& operator=(const TeamFixture&) = delete;

  Scene& scene(int id) { return scenes[id - 1]; }
  // Robot `id` at `pos` facing `theta`, standing, as every team-mate sees it.
  void place(int id, const V2& pos, double theta, bool has_ball = false) {
    scenes[id - 1].self = {pos, V2::Zero(), theta, has_ball};
    for (Scene& s : scenes) {
      RobotTrack& m = s.mates[id - 1];
      m.valid = true;
      m.pos = pos;
      m.vel = V2::Zero();
      m.theta = theta;
      m.has_ball = has_ball;
    }
  }
  // The ball as every robot sees it.
  void ball(const V2& pos, const V2& vel = V2::Zero()) {
    for (Scene& s : scenes) {
      s.ball.valid = true;
      s.ball.own = true;
      s.ball.pos = pos;
      s.ball.vel = vel;
    }
  }
  void opponent(const V2& pos) {
    for (Scene& s : scenes) {
      s.opponents.push_back({pos, p.robot.radius});
      s.obstacles.push_back({pos, p.robot.radius});
      s.obstacle_vel.push_back(V2::Zero());
    }
  }
};

}  // namespace mslsim::agents::test
