#include "agents/corner_decision.h"

#include <algorithm>

namespace mslsim::agents {

RestartKickChoice restart_push_or_pass(const RestartRanks& r, const SkillSelector& selector,
                                       const SetPlayParams& p) {
  SkillValues v{};
  v[static_cast<int>(Skill::Push)] = r.push;
  v[static_cast<int>(Skill::Pass)] = r.pass;
  if (r.push <= 0.0 && r.pass <= 0.0) {
    v[static_cast<int>(Skill::Push)] = p.fallback_scale * r.push_soft;
    v[static_cast<int>(Skill::Pass)] = p.fallback_scale * r.pass_soft;
  }
  v[static_cast<int>(Skill::Pass)] = std::max(v[static_cast<int>(Skill::Pass)], p.pass_floor);
  const std::optional<SkillChoice> c = selector.choose(v);
  return {c && c->skill == Skill::Push, true, c};
}

CornerDecision decide_corner_play(double t, bool at_setup, const RestartRanks& ranks,
                                  CornerStrategy strategy, const SkillSelector& selector,
                                  const SetPlayParams& p, const CornerHook* hook,
                                  const CornerFeatures& features, const CornerModel* model) {
  const RestartKickChoice free = restart_push_or_pass(ranks, selector, p);
  CornerDecision d;
  d.t = t;
  d.at_setup = at_setup;
  d.ranks = ranks;
  d.features = features;
  d.selection = free.choice;
  d.free_choice = free.push ? Skill::Push : Skill::Pass;
  if (model) d.free_choice = corner_model_choice(*model, features);
  d.chosen = strategy == CornerStrategy::Push     ? Skill::Push
             : strategy == CornerStrategy::Handle ? Skill::Pass
                                                  : d.free_choice;
  if (strategy == CornerStrategy::Auto && hook && *hook)
    d.chosen = (*hook)(d) == Skill::Push ? Skill::Push : Skill::Pass;
  return d;
}

CornerPositioning corner_positioning(CornerDecide decide, const CornerDecision& d) {
  if (decide == CornerDecide::Taker) return CornerPositioning::Shared;
  if (!d.made()) return CornerPositioning::Nominal;
  return d.chosen == Skill::Push ? CornerPositioning::Push : CornerPositioning::Pass;
}

bool shoots_after_reception(bool corner_play, const CornerDecision& d) {
  return corner_play && d.made() && d.chosen == Skill::Pass;
}

}  // namespace mslsim::agents
