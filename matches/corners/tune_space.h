// The space `mslsim tune` searches (docs/tune.md, mslsim.tune/1): each --param KEY=LO:HI a
// number key of the schema (scoped as --set takes it, config.h ScopedKey) with its bounds, and
// the rule that turns the optimiser's point into the values applied exactly as `--set KEY=V`:
// an integer key rounded to the nearest integer, a number key as it is.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"

namespace mslsim {

struct TuneParam {
  std::string key;  // as given, e.g. "agents.skill_selector.weights.push"
  double lo = 0.0, hi = 0.0;
  bool integer = false;  // the schema's "type": "integer": points are rounded
};

// "KEY=LO:HI" of --param. InputError naming `flag`, the text and what is wrong: no '=' or ':',
// a bound that is not a finite number, LO >= HI, an unknown key (with a did-you-mean), a key
// that is not a number (bool, string), a bound outside the schema's range.
TuneParam parse_tune_param(std::string_view text, std::string_view flag);

// The parameters checked together: at least one, no key twice. InputError naming the key.
void check_tune_space(const std::vector<TuneParam>& params);

// The value applied for coordinate x of `p` (x within [lo, hi]): round(x) for an integer key
// (halves away from zero, std::lround), x itself otherwise; as the schema stores it.
nlohmann::json tune_value(const TuneParam& p, double x);

// The point's values by key, in the order of the parameters ({"key": value, ...}).
nlohmann::json tune_point(const std::vector<TuneParam>& params, const std::vector<double>& x);

// Applies a point to `config` as --set KEY=V does (Config::set_value), origin "--param".
void apply_tune_point(Config& config, const nlohmann::json& point);

}  // namespace mslsim
