// The engine's keys in the configuration: the docs/design.md §5 names exist, values reach the
// EngineParams in the engine's units (angles in rad), bad combinations are InputErrors.
#include <gtest/gtest.h>

#include <limits>

#include "engine_test_support.h"
#include "tests/param_binding_checks.h"

namespace mslsim::engine::testing {
namespace {

TEST(EngineParams, FixedKeysExistWithTheirDefaults) {
  for (const char* key : {"sim.dt", "field.preset", "ball.bdf", "impact.e_n", "impact.e_t",
                          "impact.noise", "sensors.noise"})
    EXPECT_NE(Config::find_key(key), nullptr) << key;
  const EngineParams p = default_params();
  EXPECT_EQ(p.field.preset, "msl2024");
  EXPECT_DOUBLE_EQ(p.ball.bdf, -0.6);
  EXPECT_DOUBLE_EQ(p.impact.e_n, 0.71);
  EXPECT_DOUBLE_EQ(p.robot.mass, 35.0);
  EXPECT_DOUBLE_EQ(p.robot.max_speed, 5.0);
  EXPECT_NEAR(p.robot.capture_half_angle, 20.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(p.robot.max_lob_angle, 48.0 * kPi / 180.0, 1e-15);
  EXPECT_GE(p.dt, 0.002);
  EXPECT_LE(p.dt, 0.005);
  // Every engine key has a unit, a source and a doc.
  int engine_keys = 0;
  for (const ConfigKey& k : Config::schema()) {
    if (k.fragment.find("engine") == std::string::npos) continue;
    ++engine_keys;
    EXPECT_FALSE(k.source.empty()) << k.key;
    EXPECT_FALSE(k.doc.empty()) << k.key;
  }
  EXPECT_GT(engine_keys, 40);
}

TEST(EngineParams, SetValuesReachTheParams) {
  Config c = Config::defaults();
  c.set("field.preset=msl2016");
  c.set("ball.model=slip_roll");
  c.set("ball.bdf=-1.2");
  c.set("robot.min_lob_angle=30");
  c.set("sim.dt=0.004");
  const EngineParams p = engine_params(c);
  EXPECT_EQ(p.field.preset, "msl2016");
  EXPECT_DOUBLE_EQ(p.field.length, 18.0);
  EXPECT_EQ(p.ball.model, BallModel::SlipThenRoll);
  EXPECT_DOUBLE_EQ(p.ball.bdf, -1.2);
  EXPECT_NEAR(p.robot.min_lob_angle, kPi / 6.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.dt, 0.004);
}

TEST(EngineParams, BadValuesAreInputErrors) {
  Config c = Config::defaults();
  EXPECT_THROW(c.set("ball.bdf=0.3"), InputError);  // the BDF is < 0
  EXPECT_THROW(c.set("field.preset=msl1999"), InputError);
  EXPECT_THROW(c.set("ball.model=magnus"), InputError);
  EXPECT_THROW(c.set("sim.dt=0"), InputError);
  c.set("robot.min_lob_angle=60");
  EXPECT_THROW(engine_params(c), InputError);  // above robot.max_lob_angle (48)
  Config d = Config::defaults();
  d.set("robot.capture_speed_certain=8");
  EXPECT_THROW(engine_params(d), InputError);  // above robot.capture_speed_max (7)
}

}  // namespace
}  // namespace mslsim::engine::testing

// The engine's one binding table (matches/config/engine_params.cpp) against the schema
// (matches/config/engine.json), as the agents' and the referee's are checked.
namespace mslsim::engine::testing {
namespace {

bool is_engine_key(const ConfigKey& k) { return k.fragment.find("engine") != std::string::npos; }

// EngineParams{} is the default world: every field holds the schema's default in the engine's
// units. Written out for a few, from the sources (thesis §1.1, §3.3.2.3; CAMBADA; the rulebook).
TEST(EngineParams, InClassDefaultsAreTheSchemaDefaults) {
  param_checks::expect_in_class_defaults_are_the_schemas(engine_param_bindings());
  const EngineParams d;
  EXPECT_EQ(d.dt, 0.005);
  EXPECT_EQ(d.field.preset, "msl2024");
  EXPECT_EQ(d.field.length, 22.0);
  EXPECT_EQ(d.robot.mass, 35.0);
  EXPECT_EQ(d.robot.max_kick_speed, 10.0);
  EXPECT_EQ(d.impact.e_n, 0.71);
  EXPECT_EQ(d.ball.model, BallModel::ConstantDeceleration);
  EXPECT_NEAR(d.robot.min_lob_angle, 17.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(d.robot.capture_half_angle, kPi / 9.0, 1e-15);  // 20 deg
  EXPECT_EQ(d.sensors.ball_sigma_c, 0.039);
  EXPECT_EQ(d.sensors.noise, 1.0);
  // And a world can be built from them.
  EXPECT_NO_THROW(World(d, 1));
}

TEST(EngineParams, EverySchemaKeyIsBoundOnce) {
  param_checks::expect_every_key_bound_once(engine_param_bindings(),
                                            std::function<bool(const ConfigKey&)>(is_engine_key));
}

TEST(EngineParams, EachKeyReachesItsOwnField) {
  param_checks::expect_each_key_reaches_its_own_field(engine_param_bindings(), &engine_params);
}

}  // namespace
}  // namespace mslsim::engine::testing
