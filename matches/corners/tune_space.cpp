#include "matches/corners/tune_space.h"

#include <charconv>
#include <cmath>
#include <set>

namespace mslsim {

using nlohmann::json;

namespace {

// A bound as typed: the whole text one finite number.
double parse_bound(std::string_view bound, std::string_view whole, std::string_view flag) {
  double v = 0.0;
  const char* end = bound.data() + bound.size();
  const auto r = std::from_chars(bound.data(), end, v);
  if (bound.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
    throw InputError(std::string(flag) + " '" + std::string(whole) + "': '" + std::string(bound) +
                     "' is not a finite number (expected KEY=LO:HI)");
  return v;
}

}  // namespace

TuneParam parse_tune_param(std::string_view text, std::string_view flag) {
  const std::string whole(text);
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(std::string(flag) + " '" + whole + "': expected KEY=LO:HI");
  const std::string_view range = text.substr(eq + 1);
  const auto colon = range.find(':');
  if (colon == std::string_view::npos)
    throw InputError(std::string(flag) + " '" + whole + "': expected KEY=LO:HI");
  TuneParam p;
  p.key = std::string(text.substr(0, eq));
  const ScopedKey scoped = parse_scoped_key(p.key, flag);  // unknown key, bad scope: InputError
  const ConfigKey* schema = Config::find_key(scoped.key);
  if (schema->type != ConfigType::Number && schema->type != ConfigType::Integer)
    throw InputError(std::string(flag) + " '" + whole + "': " + p.key +
                     " is not a number key (tune searches numbers)");
  p.integer = schema->type == ConfigType::Integer;
  p.lo = parse_bound(range.substr(0, colon), whole, flag);
  p.hi = parse_bound(range.substr(colon + 1), whole, flag);
  if (!(p.lo < p.hi))
    throw InputError(std::string(flag) + " '" + whole + "': expected LO < HI, got " +
                     std::string(range.substr(0, colon)) + " and " +
                     std::string(range.substr(colon + 1)) + " (fix a key with --set instead)");
  if (p.integer && std::lround(p.lo) == std::lround(p.hi))
    throw InputError(std::string(flag) + " '" + whole + "': the integer key " + p.key +
                     " takes one value in that range");
  // Both bounds are values the schema accepts (its range, exclusive ends included).
  for (double bound : {p.lo, p.hi}) {
    try {
      Config::validate(p.key, tune_value(p, bound), flag);
    } catch (const InputError& e) {
      throw InputError(std::string(flag) + " '" + whole +
                       "': the range must lie within the schema's: " + e.what());
    }
  }
  return p;
}

void check_tune_space(const std::vector<TuneParam>& params) {
  if (params.empty()) throw InputError("tune: give at least one --param KEY=LO:HI");
  std::set<std::string> seen;
  for (const auto& p : params)
    if (!seen.insert(p.key).second) throw InputError("tune: --param " + p.key + " given twice");
}

json tune_value(const TuneParam& p, double x) {
  if (p.integer) return static_cast<std::int64_t>(std::lround(x));
  return x;
}

json tune_point(const std::vector<TuneParam>& params, const std::vector<double>& x) {
  json point = json::object();
  for (std::size_t i = 0; i < params.size(); ++i)
    point[params[i].key] = tune_value(params[i], x[i]);
  return point;
}

void apply_tune_point(Config& config, const json& point) {
  for (const auto& [key, value] : point.items()) config.set_value(key, value, "--param");
}

}  // namespace mslsim
