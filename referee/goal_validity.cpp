// Goal validity (docs/design.md §3b): the whole ball over the goal line between the posts and under
// the crossbar; no restart scores directly (MSL set pieces are indirect: a second robot of the team
// must touch, unless an opponent touched it — FIFA Law 13 "touched another player"); the
// shooter must be in the opponent half; own goals count. A penalty (FIFA Law 14) may score
// directly: the caller then passes no restart team. An invalid goal restarts as the ball
// over the goal line would: a goal kick for the defenders (a corner for the attackers when a
// team put its own restart straight into its own goal, FIFA Law 13.2).
#include <algorithm>

#include "referee/rules.h"

namespace mslsim::referee {

namespace {
int count_team(std::span<const RobotRef> touchers, Team t) {
  return static_cast<int>(std::count_if(touchers.begin(), touchers.end(),
                                        [t](const RobotRef& r) { return r.team == t; }));
}
}  // namespace

GoalDecision judge_goal(const FieldGeometry& f, const RefereeParams& p, double ball_radius,
                        Vec2 where, double z, const GoalContext& ctx) {
  GoalDecision d;
  const Team defending = where.y < 0.0 ? Team::Home : Team::Away;
  d.credited = other(defending);
  d.scorer = ctx.last_touch;
  const auto invalid = [&](GoalInvalidReason reason, bool corner) {
    d.valid = false;
    d.reason = reason;
    d.restart = corner ? Restart{RefboxCommandKind::Corner, d.credited,
                                 corner_spot(f, p.corner_ball_inset, defending, where)}
                       : Restart{RefboxCommandKind::Goalkick, defending,
                                 nearest_restart_spot(f, p.restart_spot_x, defending, where)};
    return d;
  };

  // The whole ball must pass under the crossbar: its top below the bar's underside.
  if (z + 2.0 * ball_radius > f.goal_height) return invalid(GoalInvalidReason::OverCrossbar, false);

  if (ctx.last_touch) {
    const RobotRef& shooter = *ctx.last_touch;
    const bool opponent_touched =
        ctx.restart_team && count_team(ctx.touchers, other(*ctx.restart_team)) > 0;
    if (shooter.team == d.credited) {
      if (ctx.restart_team == d.credited && !opponent_touched &&
          count_team(ctx.touchers, d.credited) < 2) {
        return invalid(GoalInvalidReason::Indirect, false);
      }
      if (!in_own_half(other(shooter.team), ctx.last_touch_robot_position)) {
        return invalid(GoalInvalidReason::ShooterOwnHalf, false);
      }
    } else {
      // Own goal: counts, unless the team's own restart went straight in untouched by others.
      if (ctx.restart_team == shooter.team && ctx.touchers.size() <= 1) {
        return invalid(GoalInvalidReason::Indirect, true);
      }
    }
  } else if (ctx.restart_team) {
    // Nobody touched it since the restart (e.g. the 7 s limit passed, the ball rolled in).
    return invalid(GoalInvalidReason::Indirect, false);
  }

  d.valid = true;
  d.reason = GoalInvalidReason::None;
  d.restart = kickoff_restart(defending);
  return d;
}

}  // namespace mslsim::referee
