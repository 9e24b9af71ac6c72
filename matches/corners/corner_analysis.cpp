#include "matches/corners/corner_analysis.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "agents/corner_features.h"
#include "matches/config/config.h"
#include "matches/statistics.h"

namespace mslsim {

using nlohmann::json;

namespace {

// One episode and noise draw: its features (from the first record with a decision) and goals.
struct Unit {
  const json* features = nullptr;
  const json* decision = nullptr;
  std::optional<bool> push, handle, automatic;
  std::string auto_chosen;
};

// A feature's value of a unit: a number, a text, or null.
json value_of(const Unit& u, const std::string& feature) {
  if (feature == "push_failed")
    return u.decision ? u.decision->value("push_failed", json(nullptr)) : json(nullptr);
  if (!u.features || !u.features->contains(feature)) return nullptr;
  return (*u.features)[feature];
}

std::vector<std::string> known_features() {
  std::vector<std::string> out;
  for (const auto& f : agents::corner_feature_fields()) out.emplace_back(f.name);
  out.emplace_back("push_failed");
  return out;
}

// The bin edges of a numeric feature's values (the quantile rule of corner_analysis.h).
std::vector<double> quantile_edges(std::vector<double> v, int bins) {
  std::sort(v.begin(), v.end());
  std::vector<double> edges;
  const auto n = v.size();
  for (int i = 1; i < bins && n > 0; ++i) {
    const double e = v[static_cast<std::size_t>(i) * n / static_cast<std::size_t>(bins)];
    if (e > v.front() && (edges.empty() || e > edges.back())) edges.push_back(e);
  }
  return edges;
}

struct Axis {
  std::string feature;
  bool text = false;
  std::vector<double> edges;        // numeric: inner edges
  double lo = 0.0, hi = 0.0;        // numeric: the values' range
  std::vector<std::string> values;  // text: the categories, sorted
  std::size_t bins() const { return text ? values.size() : edges.size() + 1; }
  std::size_t bin_of(const json& v) const {
    if (text)
      return static_cast<std::size_t>(
          std::lower_bound(values.begin(), values.end(), v.get<std::string>()) - values.begin());
    return static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), v.get<double>()) -
                                    edges.begin());
  }
  json key(std::size_t b) const {
    if (text) return {{"feature", feature}, {"value", values[b]}};
    return {{"feature", feature},
            {"lo", b == 0 ? lo : edges[b - 1]},
            {"hi", b == edges.size() ? hi : edges[b]}};
  }
};

}  // namespace

json rate_json(std::int64_t goals, std::int64_t n) {
  const Interval ci = wilson_interval(goals, n);
  return {{"goals", goals},
          {"episodes", n},
          {"rate", n ? static_cast<double>(goals) / static_cast<double>(n) : 0.0},
          {"ci95", {ci.lo, ci.hi}}};
}

json corner_analysis(const json& result, const std::vector<std::string>& by, int bins) {
  // The fields' types are the reader's to check (read_corners_result, corner_results.h).
  if (!result.is_object() || !result.contains("schema") || result["schema"] != "mslsim.corners/1")
    throw InputError("analyze: the result is not mslsim.corners/1");
  if (!result.contains("episode_results"))
    throw InputError("analyze: the result has no episode_results (corners --no-episodes)");
  if (by.empty() || by.size() > 2) throw InputError("--by: one feature or two (F or F,F2)");
  if (bins < 1) throw InputError("--bins must be >= 1");
  const std::vector<std::string> known = known_features();
  for (const auto& f : by)
    if (std::find(known.begin(), known.end(), f) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--by: '" + f + "' is not a decision-time feature (" + list + ")");
    }
  std::map<std::pair<int, int>, Unit> units;
  for (const auto& e : result.at("episode_results")) {
    Unit& u = units[{e.at("episode").get<int>(), e.value("draw", 0)}];
    const std::string s = e.at("strategy");
    const bool goal = e.at("outcome") == "goal";
    (s == "push" ? u.push : s == "handle" ? u.handle : u.automatic) = goal;
    if (s == "auto")
      u.auto_chosen = e.contains("decision") ? e["decision"].value("chosen", "none") : "none";
    if (!u.features && e.contains("decision") && e["decision"].contains("features")) {
      u.features = &e["decision"]["features"];
      u.decision = &e["decision"];
    }
  }
  std::vector<const Unit*> paired;
  for (const auto& [k, u] : units)
    if (u.push && u.handle) paired.push_back(&u);
  if (paired.empty())
    throw InputError("analyze: the result has no episode played with both push and handle");
  // The axes, from the units that have a value of every feature asked.
  std::vector<const Unit*> valued;
  for (const Unit* u : paired) {
    bool ok = true;
    for (const auto& f : by) ok = ok && !value_of(*u, f).is_null();
    if (ok) valued.push_back(u);
  }
  std::vector<Axis> axes;
  json edges = json::object();
  for (const auto& f : by) {
    Axis a;
    a.feature = f;
    a.text = f == "push_failed";
    if (a.text) {
      for (const Unit* u : valued) a.values.push_back(value_of(*u, f).get<std::string>());
      std::sort(a.values.begin(), a.values.end());
      a.values.erase(std::unique(a.values.begin(), a.values.end()), a.values.end());
      edges[f] = a.values;
    } else {
      std::vector<double> v;
      for (const Unit* u : valued) v.push_back(value_of(*u, f).get<double>());
      a.edges = quantile_edges(v, bins);
      if (!v.empty()) {
        a.lo = *std::min_element(v.begin(), v.end());
        a.hi = *std::max_element(v.begin(), v.end());
      }
      edges[f] = a.edges;
    }
    axes.push_back(std::move(a));
  }
  struct Cell {
    PairedTable push_handle;
    std::int64_t auto_n = 0, auto_goals = 0, auto_push = 0;
  };
  const std::size_t columns = axes.size() == 2 ? axes[1].bins() : 1;
  std::vector<Cell> cells(axes.empty() ? 0 : axes[0].bins() * columns);
  for (const Unit* u : valued) {
    std::size_t c = axes[0].bin_of(value_of(*u, axes[0].feature)) * columns;
    if (axes.size() == 2) c += axes[1].bin_of(value_of(*u, axes[1].feature));
    Cell& cell = cells[c];
    cell.push_handle.add(*u->push, *u->handle);
    if (u->automatic) {
      ++cell.auto_n;
      cell.auto_goals += *u->automatic;
      cell.auto_push += u->auto_chosen == "push";
    }
  }
  json out_bins = json::array();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    const PairedTable& t = cell.push_handle;
    if (t.n() == 0) continue;
    json key = json::array({axes[0].key(c / columns)});
    if (axes.size() == 2) key.push_back(axes[1].key(c % columns));
    const Interval d = t.difference_ci95();
    json b = {{"key", key},
              {"episodes", t.n()},
              {"push", rate_json(t.both + t.a_only, t.n())},
              {"handle", rate_json(t.both + t.b_only, t.n())},
              {"difference", t.difference()},
              {"difference_ci95", {d.lo, d.hi}},
              {"mcnemar_p", t.mcnemar_p()},
              {"significant", d.lo > 0.0 || d.hi < 0.0}};
    if (cell.auto_n > 0) {
      b["auto"] = rate_json(cell.auto_goals, cell.auto_n);
      b["auto"]["push_chosen"] = cell.auto_push;
    }
    out_bins.push_back(std::move(b));
  }
  return {{"schema", "mslsim.analysis/1"},
          {"by", by},
          {"bins_asked", bins},
          {"seed", result.value("seed", json(nullptr))},
          {"draws", result.value("draws", 1)},
          {"episodes", static_cast<std::int64_t>(paired.size())},
          {"missing", static_cast<std::int64_t>(paired.size() - valued.size())},
          {"edges", edges},
          {"bins", out_bins}};
}

std::string corner_analysis_table(const json& a) {
  std::ostringstream o;
  o << std::fixed;
  for (const auto& f : a["by"]) o << std::left << std::setw(20) << f.get<std::string>();
  o << std::right
    << " episodes   push  95% CI           handle  95% CI           push-handle  95% CI            "
       "p       auto   chose push\n";
  const auto pct = [](double x) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << 100.0 * x;
    return s.str();
  };
  for (const auto& b : a["bins"]) {
    for (const auto& k : b["key"]) {
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(2);
      if (k.contains("value"))
        cell << k["value"].get<std::string>();
      else
        cell << "[" << k["lo"].get<double>() << ", " << k["hi"].get<double>() << ")";
      o << std::left << std::setw(20) << cell.str();
    }
    const json& p = b["push"];
    const json& h = b["handle"];
    o << std::right << std::setw(9) << b["episodes"].get<std::int64_t>() << std::setw(7)
      << pct(p["rate"]) << "%  [" << std::setw(4) << pct(p["ci95"][0]) << ", " << std::setw(4)
      << pct(p["ci95"][1]) << "]" << std::setw(8) << pct(h["rate"]) << "%  [" << std::setw(4)
      << pct(h["ci95"][0]) << ", " << std::setw(4) << pct(h["ci95"][1]) << "]" << std::setw(11)
      << pct(b["difference"]) << "%  [" << std::setw(5) << pct(b["difference_ci95"][0]) << ", "
      << std::setw(5) << pct(b["difference_ci95"][1]) << "]"
      << (b["significant"].get<bool>() ? "*" : " ") << std::setw(7) << std::setprecision(4)
      << b["mcnemar_p"].get<double>();
    if (b.contains("auto"))
      o << std::setw(8) << pct(b["auto"]["rate"]) << "%" << std::setw(8)
        << b["auto"]["push_chosen"].get<std::int64_t>() << " of "
        << b["auto"]["episodes"].get<std::int64_t>();
    o << "\n";
  }
  o << a["episodes"].get<std::int64_t>() << " paired episodes (situations x draws)";
  if (a["missing"].get<std::int64_t>() > 0)
    o << ", " << a["missing"].get<std::int64_t>() << " without a value";
  o << "; '*': the difference's 95% interval excludes 0\n";
  return o.str();
}

}  // namespace mslsim
