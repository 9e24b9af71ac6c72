// Per situation of a corner batch (docs/design.md §5d "situations"): what the deciding robots
// knew and how often each strategy scored over its noise draws.
#pragma once

#include <nlohmann/json.hpp>

namespace mslsim {

// [{"episode", "features", "goals": {strategy: goals over the draws}, "draws"}] in episode order,
// from a batch's episode records. "features": the decision's features of the situation's first
// record that has a decision (its lowest draw, the first strategy in record order; null when no
// decision was made); "draws": the distinct noise draws played.
nlohmann::json situation_summary(const nlohmann::json& episodes);

}  // namespace mslsim
