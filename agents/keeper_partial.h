// The push ranking's keeper partial: (3.2) of how far the keeper, as the pusher's worldmodel sees
// it, reaches past the pushed ball's path before the ball crosses the goal line (docs/design.md
// §4). Not in the thesis: named by the learned corner selector's weights (docs/corners.md).
#pragma once

#include "agents/keeper_aim.h"

namespace mslsim::agents {

struct KeeperPartial {
  double overlap = 0.0;  // m: -keeper_margin; > 0 the keeper gets this far past the ball's path
  double rank = 0.0;     // (3.2) of the overlap: lambda_max when the keeper cannot reach the path
};
// The keeper's overlap on a ball pushed from in.poi at `aim`, and its partial ranking (3.2).
KeeperPartial keeper_partial(const KeeperAimInput& in, const V2& aim,
                             const strategy::PartialRankingParams& p);

// The overlap for a push at `poi` towards `aim` of a ball that reaches the POI with velocity `v1`
// in `t_to_push` s, from the pusher's scene: the keeper is keeper_index's at its tracked velocity,
// the pushed ball leaves at the static push's speed (the believed impact model). -inf when no
// keeper is seen (nothing reaches the path); +inf when no static push sends the ball to `aim`.
double push_keeper_overlap(const Scene& s, const V2& poi, const V2& aim, const V2& v1,
                           double t_to_push);

}  // namespace mslsim::agents
