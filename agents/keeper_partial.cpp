#include "agents/keeper_partial.h"

#include <limits>

namespace mslsim::agents {

KeeperPartial keeper_partial(const KeeperAimInput& in, const V2& aim,
                             const strategy::PartialRankingParams& p) {
  KeeperPartial k;
  k.overlap = -keeper_margin(in, aim);
  k.rank = strategy::partial_ranking(k.overlap, p);  // (3.2)
  return k;
}

double push_keeper_overlap(const Scene& s, const V2& poi, const V2& aim, const V2& v1,
                           double t_to_push) {
  const AgentParams& p = *s.params;
  const int k = keeper_index(s);
  if (k < 0) return -std::numeric_limits<double>::infinity();
  const strategy::ImpactCoefficients coeffs{p.model.e_n, p.model.e_t};
  const strategy::ImpactModel model = p.model.impact == ImpactBelief::Rigid
                                          ? strategy::ImpactModel::Rigid
                                          : strategy::ImpactModel::Thesis;
  const strategy::PushSolution st = strategy::solve_static_push(v1, aim - poi, coeffs);
  if (!st.feasible) return std::numeric_limits<double>::infinity();
  const double speed = strategy::forward_impact(v1, V2::Zero(), st.phi_s, model, coeffs).norm();
  return -keeper_margin(keeper_aim_input(s, k, poi, speed, t_to_push), aim);
}

}  // namespace mslsim::agents
