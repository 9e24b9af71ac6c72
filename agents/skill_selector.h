// The attacker main's skill selector (thesis §2.2.2.1): every candidate skill has a ranking in
// [0, 1] (0 when a hard condition fails), multiplied by its configurable weight; the highest
// weighted ranking wins, but the current skill is kept unless another beats it by more than
// the hysteresis (TIGERs' anti-toggle, the thesis' hysteresis). Every change is a decision
// that carries all rankings.
#pragma once

#include <optional>

#include "agents/params.h"

namespace mslsim::agents {

struct SkillChoice {
  Skill skill = Skill::Shoot;
  bool changed = false;
  std::optional<Skill> previous;
  SkillValues rankings{};  // unweighted, in [0, 1]
  SkillValues weighted{};  // rankings x weights
};

class SkillSelector {
 public:
  SkillSelector() = default;
  explicit SkillSelector(const SkillSelectorParams& params) : params_(params) {}

  // Candidates that are not available this tick (not applicable to the situation) carry a
  // ranking of 0. Returns nullopt when every weighted ranking is 0 (nothing is possible).
  std::optional<SkillChoice> select(const SkillValues& rankings) {
    std::optional<SkillChoice> c = choose(rankings);
    commit(c);
    return c;
  }
  // The same choice without changing the selector (from `current`, or its own current skill);
  // commit() then makes it the current one.
  std::optional<SkillChoice> choose(const SkillValues& rankings) const {
    return choose(rankings, current_);
  }
  std::optional<SkillChoice> choose(const SkillValues& rankings,
                                    std::optional<Skill> current) const;
  void commit(const std::optional<SkillChoice>& c) {
    current_ = c ? std::optional<Skill>(c->skill) : std::nullopt;
  }
  // Forget the current skill (a new situation: possession changed, a set play began).
  void reset() { current_.reset(); }
  // Impose a skill (a forced corner strategy); later selections start from it.
  void force(Skill s) { current_ = s; }
  std::optional<Skill> current() const { return current_; }

 private:
  SkillSelectorParams params_{};
  std::optional<Skill> current_;
};

}  // namespace mslsim::agents
