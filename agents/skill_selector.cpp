#include "agents/skill_selector.h"

#include <algorithm>

namespace mslsim::agents {

std::optional<SkillChoice> SkillSelector::choose(const SkillValues& rankings,
                                                 std::optional<Skill> current) const {
  SkillChoice c;
  int best = -1;
  for (int i = 0; i < kSkillCount; ++i) {
    c.rankings[i] = std::clamp(rankings[i], 0.0, 1.0);
    c.weighted[i] = c.rankings[i] * params_.weights[i];
    // Ties go to the lower index, so the choice is deterministic.
    if (c.weighted[i] > 0.0 && (best < 0 || c.weighted[i] > c.weighted[best])) best = i;
  }
  if (best < 0) return std::nullopt;
  int chosen = best;
  if (current) {
    const int cur = static_cast<int>(*current);
    // The current skill stays while it is possible and not beaten by more than the hysteresis.
    if (c.weighted[cur] > 0.0 && c.weighted[best] <= c.weighted[cur] + params_.hysteresis)
      chosen = cur;
  }
  c.skill = static_cast<Skill>(chosen);
  c.previous = current;
  c.changed = !current || *current != c.skill;
  return c;
}

}  // namespace mslsim::agents
