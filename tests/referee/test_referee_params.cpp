// The referee.* configuration keys: embedded defaults are the rulebook values (docs/design.md §3b),
// every key is documented with unit and source, and bad values are input errors.
#include <string>

#include "matches/config/config.h"
#include "matches/config/referee_params.h"
#include "tests/param_binding_checks.h"
#include "tests/referee/referee_test_util.h"

namespace mslsim::referee::test {
namespace {

TEST(RefereeParamsFromConfig, DefaultsAreTheRulebookValues) {
  const RefereeParams got = referee_params(Config::defaults());
  const RefereeParams want = rule_params();
  EXPECT_EQ(got.half_duration, 900.0);  // 15 min
  EXPECT_EQ(got.opponent_distance, 3.0);
  EXPECT_EQ(got.teammate_distance, 2.0);
  EXPECT_EQ(got.dropped_ball_distance, 1.0);
  EXPECT_EQ(got.in_play_distance, 0.5);
  EXPECT_EQ(got.kick_limit, 7.0);
  EXPECT_EQ(got.max_dribble_distance, 3.0);
  EXPECT_EQ(got.max_backward_dribble, 2.0);
  EXPECT_EQ(got.max_hold_still_time, 1.0);
  EXPECT_NEAR(got.max_intrusion_fraction, 1.0 / 3.0, 1e-15);
  EXPECT_EQ(got.goalkeeper_id, 1);
  EXPECT_EQ(got.first_kickoff, Team::Home);
  // The judgement values as the test suite assumes them.
  EXPECT_EQ(got.half_time_break, want.half_time_break);
  EXPECT_EQ(got.stop_duration, want.stop_duration);
  EXPECT_EQ(got.positioning_min_time, want.positioning_min_time);
  EXPECT_EQ(got.positioning_time, want.positioning_time);
  EXPECT_EQ(got.placement_tolerance, want.placement_tolerance);
  EXPECT_EQ(got.placed_speed, want.placed_speed);
  EXPECT_EQ(got.placed_hold, want.placed_hold);
  EXPECT_EQ(got.stuck_time, want.stuck_time);
  EXPECT_EQ(got.stuck_distance, want.stuck_distance);
  EXPECT_EQ(got.still_speed, want.still_speed);
  EXPECT_EQ(got.still_omega, want.still_omega);
  EXPECT_EQ(got.charging_closing_speed, want.charging_closing_speed);
  EXPECT_EQ(got.area_violation_time, want.area_violation_time);
  EXPECT_EQ(got.restart_spot_x, want.restart_spot_x);
  EXPECT_EQ(got.corner_ball_inset, want.corner_ball_inset);
  // And a referee can be built from them.
  EXPECT_NO_THROW(Referee(got, kFieldMsl2024, kBallRadius));
}

TEST(RefereeParamsFromConfig, EveryKeyHasUnitSourceAndDoc) {
  int n = 0;
  for (const auto& k : Config::schema()) {
    if (k.key.rfind("referee.", 0) != 0) continue;
    ++n;
    EXPECT_FALSE(k.source.empty()) << k.key;
    EXPECT_FALSE(k.doc.empty()) << k.key;
    if (k.type == ConfigType::Number || k.type == ConfigType::Integer) {
      EXPECT_FALSE(k.unit.empty()) << k.key;
    }
  }
  EXPECT_EQ(n, 27);
}

TEST(RefereeParamsFromConfig, OverridesAndBadValues) {
  Config c = Config::defaults();
  c.set("referee.first_kickoff=away");
  c.set("referee.half_duration=60");
  c.set("referee.goalkeeper_id=5");
  const RefereeParams p = referee_params(c);
  EXPECT_EQ(p.first_kickoff, Team::Away);
  EXPECT_EQ(p.half_duration, 60.0);
  EXPECT_EQ(p.goalkeeper_id, 5);
  EXPECT_THROW(c.set("referee.goalkeeper_id=6"), InputError);
  EXPECT_THROW(c.set("referee.half_duration=0"), InputError);
  EXPECT_THROW(c.set("referee.first_kickoff=left"), InputError);
  c.set("referee.positioning_time=0.2");  // below positioning_min_time (0.5 s)
  try {
    (void)referee_params(c);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("referee.positioning_time"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("referee.positioning_min_time"), std::string::npos);
  }
}

// The referee's one binding table (matches/config/referee_params.cpp) against the schema:
// RefereeParams{} is the default referee, field by field, and it is the rulebook's (written out
// independently in rule_params()).
TEST(RefereeParamsFromConfig, InClassDefaultsAreTheSchemaDefaults) {
  param_checks::expect_in_class_defaults_are_the_schemas(referee_param_bindings());
  const RefereeParams d;
  const RefereeParams rule = rule_params();
  for (const RefereeParamBinding& b : referee_param_bindings()) {
    RefereeParams a = d, r = rule;
    EXPECT_EQ(param_checks::field_value(b, a), param_checks::field_value(b, r)) << b.key;
  }
  EXPECT_NO_THROW(Referee(d, kFieldMsl2024, kBallRadius));
}

TEST(RefereeParamsFromConfig, EverySchemaKeyIsBoundOnce) {
  param_checks::expect_every_key_bound_once(
      referee_param_bindings(), std::function<bool(const ConfigKey&)>([](const ConfigKey& k) {
        return k.key.rfind("referee.", 0) == 0;
      }));
}

TEST(RefereeParamsFromConfig, EachKeyReachesItsOwnField) {
  param_checks::expect_each_key_reaches_its_own_field(referee_param_bindings(), &referee_params);
}

}  // namespace
}  // namespace mslsim::referee::test
