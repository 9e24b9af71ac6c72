// Checks every library's binding table (matches/config/param_binding.h) must pass, shared by
// the engine's, the referee's and the agents' parameter tests: the Params struct's in-class
// defaults are the schema's embedded defaults; every key of the part is bound once; and each key
// reaches its own field and no other.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"
#include "matches/config/param_binding.h"

namespace mslsim::param_checks {

inline const ConfigKey& schema_key(std::string_view key) {
  const ConfigKey* k = Config::find_key(key);
  EXPECT_NE(k, nullptr) << key;
  return *k;
}

// The field a binding reads, as JSON, in the field's own unit.
template <class P>
nlohmann::json field_value(const ParamBinding<P>& b, P& p) {
  if (b.number) return b.number(p);
  if (b.integer) return b.integer(p);
  if (b.flag) return b.flag(p);
  return std::string(b.text(p));
}

// A configuration value as the field holds it (degrees become rad where the binding says so).
template <class P>
nlohmann::json as_field(const ParamBinding<P>& b, const nlohmann::json& value) {
  if (b.number && b.to_field) return b.to_field(value.get<double>());
  return value;
}

// A valid value of `k` other than its default, one step off it (down first); `up` for the other
// direction, when a rule between keys forbids the first.
inline nlohmann::json other_value(const ConfigKey& k, bool up) {
  const nlohmann::json& d = k.default_value;
  switch (k.type) {
    case ConfigType::Bool: return !d.get<bool>();
    case ConfigType::String:
      for (const std::string& c : k.choices)
        if (c != d.get<std::string>()) return c;
      return d;
    case ConfigType::Integer: {
      const int v = d.get<int>() + (up ? 1 : -1);
      return (k.min && v < *k.min) || (k.max && v > *k.max) ? d.get<int>() + (up ? -1 : 1) : v;
    }
    case ConfigType::Number: break;
  }
  const double x = d.get<double>();
  const double step = x != 0.0 ? 1e-3 * std::abs(x) : 1e-3;
  double v = x + (up ? step : -step);
  if ((k.min && v <= *k.min) || (k.max && v >= *k.max)) v = x + (up ? -step : step);
  return v;
}

// P{} is the part's default: every bound field holds the schema's default.
template <class P>
void expect_in_class_defaults_are_the_schemas(std::span<const ParamBinding<P>> bindings) {
  P d;
  for (const ParamBinding<P>& b : bindings)
    EXPECT_EQ(field_value(b, d), as_field(b, schema_key(b.key).default_value)) << b.key;
}

// Every schema key for which `part` is true is bound, once, with exactly one accessor.
template <class P>
void expect_every_key_bound_once(std::span<const ParamBinding<P>> bindings,
                                 const std::function<bool(const ConfigKey&)>& part) {
  std::set<std::string> bound;
  for (const ParamBinding<P>& b : bindings) {
    EXPECT_TRUE(bound.insert(std::string(b.key)).second) << "bound twice: " << b.key;
    const int accessors =
        (b.number != nullptr) + (b.integer != nullptr) + (b.flag != nullptr) + (b.text != nullptr);
    EXPECT_EQ(accessors, 1) << b.key;
    EXPECT_EQ(b.text != nullptr, b.set_text != nullptr) << b.key;
  }
  std::set<std::string> schema;
  for (const ConfigKey& k : Config::schema())
    if (part(k)) schema.insert(k.key);
  EXPECT_EQ(bound, schema);
}

// One key at a time set one step off its default: only that key's field changes, to that value.
template <class P>
void expect_each_key_reaches_its_own_field(std::span<const ParamBinding<P>> bindings,
                                           P (*from_config)(const Config&)) {
  P base = from_config(Config::defaults());
  for (const ParamBinding<P>& b : bindings) {
    const ConfigKey& k = schema_key(b.key);
    std::optional<P> p;
    nlohmann::json v;
    for (bool up : {false, true}) {
      v = other_value(k, up);
      Config c = Config::defaults();
      c.set_value(b.key, v, "test");
      try {
        p = from_config(c);
        break;
      } catch (const InputError&) {
        // a rule between keys (lob angles, capture speeds, positioning times) forbids this side
      }
    }
    ASSERT_TRUE(p.has_value()) << b.key;
    EXPECT_EQ(field_value(b, *p), as_field(b, v)) << b.key;
    for (const ParamBinding<P>& other : bindings) {
      if (other.key == b.key) continue;
      EXPECT_EQ(field_value(other, *p), field_value(other, base))
          << b.key << " moved " << other.key;
    }
  }
}

}  // namespace mslsim::param_checks
