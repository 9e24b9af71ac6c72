#include "matches/corners/corner_table.h"

#include "matches/p_value_text.h"

#include <iomanip>
#include <sstream>

namespace mslsim {

using nlohmann::json;

namespace {
// A time, or "-" when there is none (no goal).
std::string seconds(const json& t) {
  if (t.is_null()) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << t.get<double>();
  return o.str();
}
}  // namespace

std::string corner_sides_line(const json& result) {
  if (!result.contains("teams") || !result["teams"].is_object()) return {};
  const auto name = [&](const char* side) {
    return result["teams"][side].value("name", std::string("?"));
  };
  return "home (attacking): " + name("home") + ", away (defending): " + name("away") + "\n";
}

std::string corner_table(const json& result) {
  std::ostringstream o;
  o << std::fixed << corner_sides_line(result);
  o << "strategy  episodes  goals  success  95% CI          goal saved blocked intercepted  out "
       "timeout failed"
       "  t_goal mean/median\n";
  for (const auto& name : result["strategy_order"]) {
    const json& s = result["strategies"][name.get<std::string>()];
    const json& oc = s["outcomes"];
    o << std::left << std::setw(8) << name.get<std::string>() << std::right << std::setw(10)
      << s["episodes"].get<int>() << std::setw(7) << s["goals"].get<int>() << std::setw(8)
      << std::setprecision(1) << 100.0 * s["success_rate"].get<double>() << "%  ["
      << std::setprecision(3) << s["ci95"][0].get<double>() << ", " << s["ci95"][1].get<double>()
      << "]" << std::setw(6) << oc["goal"].get<int>() << std::setw(6) << oc["saved"].get<int>()
      << std::setw(8) << oc["blocked"].get<int>() << std::setw(12) << oc["intercepted"].get<int>()
      << std::setw(5) << oc["out"].get<int>() << std::setw(8) << oc["timeout"].get<int>()
      << std::setw(7) << oc["failed"].get<int>() << "   " << std::setprecision(2)
      << seconds(s["time_to_goal_s"]["mean"]) << " / " << seconds(s["time_to_goal_s"]["median"])
      << " s\n";
    if (s.contains("chosen")) {
      o << "          auto chose:";
      for (const auto& [k, v] : s["chosen"].items()) o << " " << k << " " << v.get<int>();
      o << "\n";
    }
  }
  for (const auto& p : result["paired"])
    o << "paired " << p["a"].get<std::string>() << " vs " << p["b"].get<std::string>() << ": both "
      << p["both"].get<int>() << ", " << p["a"].get<std::string>() << " only "
      << p["a_only"].get<int>() << ", " << p["b"].get<std::string>() << " only "
      << p["b_only"].get<int>() << ", neither " << p["neither"].get<int>() << ", exact McNemar p "
      << p_value_phrase(p["mcnemar_p"].get<double>()) << ", difference " << std::setprecision(1)
      << 100.0 * p.value("difference", 0.0) << "% ["
      << 100.0 * p["difference_ci95"][0].get<double>() << ", "
      << 100.0 * p["difference_ci95"][1].get<double>() << "]\n";
  if (result.contains("selection") && result["selection"].is_object()) {
    const json& sel = result["selection"];
    const json& vs = sel["auto_vs_better"];
    const std::string better = sel["better_forced"];
    o << "decided at the " << result.value("decide", "taker")
      << ": per-episode best of push and handle " << sel["oracle"]["goals"].get<int>() << " goals ["
      << std::setprecision(3) << sel["oracle"]["ci95"][0].get<double>() << ", "
      << sel["oracle"]["ci95"][1].get<double>() << "], auto's regret "
      << sel["regret"]["goals"].get<int>() << " goals (" << std::setprecision(1)
      << 100.0 * sel["regret"]["rate"].get<double>() << "% ["
      << 100.0 * sel["regret"]["ci95"][0].get<double>() << ", "
      << 100.0 * sel["regret"]["ci95"][1].get<double>() << "])\n";
    o << "auto vs the better forced play (" << better << "): auto only "
      << vs["auto_only"].get<int>() << ", " << better << " only " << vs["forced_only"].get<int>()
      << ", difference " << 100.0 * vs["difference"].get<double>() << "% ["
      << 100.0 * vs["ci95"][0].get<double>() << ", " << 100.0 * vs["ci95"][1].get<double>()
      << "], exact McNemar p " << p_value_phrase(vs["mcnemar_p"].get<double>()) << "\n";
    if (sel.contains("ev_oracle")) {
      const json& ev = sel["ev_oracle"];
      const json& er = sel["ev_regret"];
      const json& ag = sel["ev_auto_agrees"];
      o << "cross-fitted over " << result.value("draws", 1) << " draws (even/odd halves): oracle "
        << ev["goals"].get<int>() << " goals of " << ev["episodes"].get<int>() << " ["
        << std::setprecision(3) << ev["ci95"][0].get<double>() << ", "
        << ev["ci95"][1].get<double>() << "], auto's regret " << er["goals"].get<int>()
        << " goals (" << std::setprecision(1) << 100.0 * er["rate"].get<double>() << "% ["
        << 100.0 * er["ci95"][0].get<double>() << ", " << 100.0 * er["ci95"][1].get<double>()
        << "]); auto chose the play the other half favours in " << ag["agrees"].get<int>() << " of "
        << ag["episodes"].get<int>() << " (" << 100.0 * ag["share"].get<double>() << "%)\n";
    }
    const json& c = sel["consistency"];
    o << "auto played the forced play it chose in " << c["auto_equals_chosen"].get<int>() << " of "
      << c["episodes"].get<int>() << " episodes\n";
  }
  return o.str();
}

}  // namespace mslsim
