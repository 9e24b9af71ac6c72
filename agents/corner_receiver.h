// The corner play's receiver / pusher (thesis Fig. 3.1): before START it looks for a spot whose
// passing lanes from the ball stay free of the defenders (the spot search), standing where the
// taker's push would rank when the play may push (the push forecast), and a pusher pre-orients
// in its push pose (§3.2). How it positions follows the corner play's decision
// (agents/corner_decision.h): one positioning for both plays before a decision at the taker, or
// the decided play's own.
#pragma once

#include <limits>
#include <optional>

#include "agents/corner_decision.h"
#include "agents/motion.h"
#include "agents/scene.h"
#include "agents/set_plays.h"
#include "agents/skill_rankings.h"

namespace mslsim::agents {

// ---- the spot search ---------------------------------------------------------------------------

// The corner pass's margin to a receiver at `spot`: the worse of the lanes to the spot and to
// a push POI before it (agents.kick.pass_speed_max, agents.set_play.defender_reaction).
double corner_lane_margin(const Scene& s, const SetPiece& sp, const V2& spot,
                          double stop_below = -std::numeric_limits<double>::infinity());

// The corner receiver's / pusher's spot: within agents.set_play.corner_spot_search of its
// nominal spot, the one whose passing lanes from the ball (corner_lane_margin) clear the
// opponents by agents.set_play.corner_lane_clearance, drifting as little
// as possible; `current` is kept unless another is clearly better (no wandering). Its search: a
// grid of agents.set_play.corner_spot_grid, `drift_cost` (m of lane margin) per metre of drift
// (corner_spot_drift_cost for a corner play that must pass, corner_push_drift_cost for one that may
// push) and a bonus for staying (corner_spot_keep_bonus).
V2 best_corner_spot(const Scene& s, const SetPiece& sp, const V2& nominal, const V2& current,
                    double drift_cost);

// ---- the push forecast -------------------------------------------------------------------------

// Would the taker's push to the receiver `receiver_id` rank (no hard condition fails,
// §3.3.1.1) with it standing still at `spot`, facing `heading`? `taker_view`: the scene the
// taker decides on (null: no taker chosen yet, then the push's spot, as without the forecast).
bool push_would_rank(const Scene* taker_view, const V2& ball, int taker, int receiver_id,
                     double heading, const V2& spot);

// ---- the receiver's spot before START ----------------------------------------------------------

struct CornerReceiverState {
  V2 spot = V2::Zero();  // the chosen spot
  bool spot_set = false;
  bool for_push = true;  // shared positioning: it stands where the push would rank
};
struct CornerSpotInputs {
  const Scene& receiver;  // its scene
  const SetPiece& set_piece;
  V2 nominal = V2::Zero();  // its set-play pose's position
  CornerPositioning positioning = CornerPositioning::Shared;
  // An evaluation tick before START: the spot is judged again (after START it holds still for
  // the pass: a moving pusher cannot push).
  bool judge = false;
  // The push forecast's inputs (push_would_rank).
  const Scene* taker_view = nullptr;
  int taker = 0;
  V2 live_ball = V2::Zero();
};
// The spot for this tick. A spot once chosen is kept while its lanes stay open (the defence
// reacts to every move); its lanes are judged only on the ticks its spot is (a lane margin is
// costly). While a setup decision is pending it stands at its nominal spot. A positioning shared
// by both plays (with agents.set_play.corner_push_forecast) stands at the push's spot if the push
// would rank there, else at the pass's (the push's spot is a poor receiver's spot,
// docs/defaults.md).
// Otherwise only a pass play needs the free lane enough to drift far for it.
CornerReceiverState corner_receiver_spot(CornerReceiverState st, const CornerSpotInputs& in);

// The corner play in the team: the strategy it is played with (the corner benchmark's; auto
// in a match), when the CORNER came, the play's decision (kept after the corner for the
// benchmark's record), whether the current plan comes from an own corner, and the receiver's spot.
struct CornerPlay {
  CornerStrategy strategy = CornerStrategy::Auto;
  double t_given = 0.0;  // s: the CORNER command
  CornerDecision decision;
  bool active = false;
  CornerReceiverState receiver;
};
// A new set piece given at `t`: no corner play active, the receiver's spot to be chosen again;
// an own corner starts a new decision.
inline CornerPlay reset_on_set_piece(CornerPlay c, bool our_corner, double t) {
  c.receiver = {};
  c.active = false;
  if (our_corner) {
    c.decision = {};
    c.t_given = t;
  }
  return c;
}

// ---- the decision before START (agents.set_play.corner_decide setup) ---------------------------

// The rankings each play would have from its own spot: the push pass to the receiver standing at
// the push's spot (corner_push_drift_cost), the pass to it at the pass's (corner_spot_drift_cost);
// both spots are the nominal one while its lanes are open. From the taker's view `taker_view`
// (`receiver`: the receiver's scene, `nominal`: its nominal spot, `ball`: the ball as seen).
struct SetupRanks {
  RestartRanks ranks;
  V2 spot_push = V2::Zero(), spot_pass = V2::Zero();
  PushPlan push;  // the push's plan from spot_push
};
SetupRanks corner_setup_ranks(const Scene& receiver, const Scene& taker_view, int taker,
                              const SetPiece& sp, const V2& nominal, const V2& ball);

// ---- pre-orienting before START and the shot after a reception ---------------------------------

// Before START of an own corner: the attacker assist, the plan's pusher, already pre-orients
// at its spot (`goal`: its positioning goal; `for_push`: the receiver's state). A push play
// waits in the push pose (3.28) for the planned POI; while the taker may still pass instead
// (a shared positioning), the pusher keeps its spot (a receiver there) and only turns. Nothing
// when it does not pre-orient (no own corner, another role, a pass play, a pending decision).
std::optional<MotionGoal> corner_preorient(const Scene& s, const MotionGoal& goal,
                                           const SetPiece& sp, std::optional<Role> role,
                                           CornerPositioning positioning, bool for_push);

}  // namespace mslsim::agents
