// How well the corner play's selector chose, from a batch's episode records with all
// three strategies: the per-episode best of the two forced plays (the oracle: a goal when push
// or handle scored in that episode), the selector's regret against it, auto against the better
// forced play, and whether auto played exactly the forced play it chose (its outcome equal to
// that play's, episode by episode; the free choice under each forced play equal to auto's).
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "matches/corners/ev_oracle.h"
#include "matches/statistics.h"

namespace mslsim {

// The "selection" block of a corners result (docs/design.md §5 mslsim.corners/1), or null when the
// records lack one of push, handle and auto. Paired over the episodes that have all three.
//   oracle      {goals, success_rate, ci95}: Wilson
//   regret      {goals, rate, ci95}: oracle - auto, Newcombe's paired interval
//   better_forced, auto_vs_better {both, auto_only, forced_only, neither, mcnemar_p, difference,
//     ci95}
//   by_choice   {push|pass: {episodes, auto_goals, push_goals, handle_goals}}: where the choice
//     cost
//   consistency {episodes, auto_equals_chosen, mismatches: [episode...], free_choice_compared,
//                free_choice_agrees}
// Each (episode, noise draw) is one paired unit. With two draws or more of the situations also
//   ev_oracle   {goals, episodes, rate, ci95}: the cross-fitted oracle
//     (matches/corners/ev_oracle.h)
//   ev_regret   {goals, rate, ci95}: ev_oracle - auto, Newcombe's paired interval
//   ev_auto_agrees {episodes, agrees, share}: auto chose the play the other half of the draws
//     favours
nlohmann::json corner_selection(const nlohmann::json& episodes);

// What a "selection" block is made of, counted by corner_selection (every record at once) or by
// CornerTally (matches/corners/corner_tally.h, as the records arrive): the block from them.
struct SelectionCounts {
  std::int64_t episodes = 0, oracle = 0, auto_goals = 0, push_goals = 0, handle_goals = 0;
  PairedTable regret, against_push, against_handle;
  nlohmann::json by_choice, mismatches;  // {push|pass: {...}}, [episode...]
  std::int64_t equals_chosen = 0, free_compared = 0, free_agrees = 0;
  CrossFitOracle ev;  // episodes 0: no situation with draws in both halves
};
nlohmann::json selection_block(const SelectionCounts& c);

}  // namespace mslsim
