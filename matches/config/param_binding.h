// One configuration key and the field of a library's Params it sets: the one convention of
// every part's parameters (docs/design.md §5). Each Params struct has in-class defaults equal to
// the schema's (tested), and one table of these bindings, in matches/config/<part>_params.cpp,
// is the only list of which key sets which field. Adding a key touches the schema and the table.
#pragma once

#include <span>
#include <string_view>

#include "matches/config/config.h"

namespace mslsim {

// Exactly one accessor is given, by the key's type (a string key is a choice between named
// values, or a name such as a field preset: set_text throws InputError for one it does not know).
// A number's field holds to_field(the key's value) when to_field is given (a unit conversion,
// degrees to radians), else the value itself.
template <class P>
struct ParamBinding {
  std::string_view key;
  double& (*number)(P&) = nullptr;
  int& (*integer)(P&) = nullptr;
  bool& (*flag)(P&) = nullptr;
  void (*set_text)(P&, std::string_view) = nullptr;
  std::string_view (*text)(const P&) = nullptr;
  double (*to_field)(double) = nullptr;
};

// Every binding's key read from `config` into its field of `p`.
template <class P>
void apply_bindings(std::span<const ParamBinding<P>> bindings, const Config& config, P& p) {
  for (const ParamBinding<P>& b : bindings) {
    if (b.number)
      b.number(p) = b.to_field ? b.to_field(config.number(b.key)) : config.number(b.key);
    else if (b.integer)
      b.integer(p) = config.integer(b.key);
    else if (b.flag)
      b.flag(p) = config.flag(b.key);
    else
      b.set_text(p, config.text(b.key));
  }
}

}  // namespace mslsim
