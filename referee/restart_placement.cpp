// Where each restart puts the ball (docs/design.md §3b "Placement"): kick-off on the centre mark, a
// free kick where the foul happened (the nearest restart spot if inside a penalty area), a penalty
// on the penalty mark, a dropped ball where the ball was.
#include "referee/rules.h"

namespace mslsim::referee {

Restart kickoff_restart(Team team) { return {RefboxCommandKind::Kickoff, team, {0.0, 0.0}}; }

Restart foul_restart(const FieldGeometry& f, const RefereeParams& p, Team offender, Vec2 where,
                     bool penalty_offence) {
  const Team awarded = other(offender);
  const Vec2 at = clamp_to_field(f, where);
  if (in_penalty_area(f, offender, at)) {
    // A physical foul by the defenders in their own penalty area: penalty kick (FIFA Law 12/14
    // as adopted by the MSL rules); any other foul there: free kick from the nearest restart spot.
    if (penalty_offence) return {RefboxCommandKind::Penalty, awarded, penalty_mark(f, offender)};
    return {RefboxCommandKind::Freekick, awarded,
            nearest_restart_spot(f, p.restart_spot_x, offender, at)};
  }
  if (in_penalty_area(f, awarded, at)) {
    return {RefboxCommandKind::Freekick, awarded,
            nearest_restart_spot(f, p.restart_spot_x, awarded, at)};
  }
  return {RefboxCommandKind::Freekick, awarded, at};
}

Restart dropped_ball_restart(const FieldGeometry& f, const RefereeParams& p, Vec2 ball) {
  const Vec2 at = clamp_to_field(f, ball);
  for (Team t : {Team::Home, Team::Away}) {
    if (in_penalty_area(f, t, at)) {
      return {RefboxCommandKind::DropBall, std::nullopt,
              nearest_restart_spot(f, p.restart_spot_x, t, at)};
    }
  }
  return {RefboxCommandKind::DropBall, std::nullopt, at};
}

}  // namespace mslsim::referee
