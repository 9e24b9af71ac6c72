#include <cstdio>
#include <iostream>
#include <sstream>

#include "matches/refbox/log_kpis.h"
#include "matches/refbox/match_kpis.h"
#include "tools/commands.h"

namespace mslsim::tools {

namespace {

using nlohmann::json;

std::string num(const json& v, int digits = 2) {
  if (!v.is_number()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.get<double>());
  return buf;
}

std::string summary_text(const json& k) {
  std::ostringstream o;
  o << "KPIs of " << k["source"].get<std::string>() << " (" << k["kind"].get<std::string>()
    << " log): halves " << num(k["halves_s"], 0) << " s, in play " << num(k["in_play_share"], 3)
    << ", " << k["starts"] << " STARTs, " << k["stoppages"]["count"] << " stoppages ("
    << num(k["stoppages"]["per_10_min"], 1) << " per 10 min)\n";
  o << "set pieces (per 10 min):";
  for (auto it = k["set_pieces"].begin(); it != k["set_pieces"].end(); ++it)
    o << " " << it.key() << " " << it.value()["count"] << " (" << num(it.value()["per_10_min"], 1)
      << ")";
  o << "\n";
  for (const char* side : {"home", "away"}) {
    const json& t = k["teams"][side];
    const json& v = t["speed_while_moving_m_s"];
    o << t["name"].get<std::string>() << " (" << side << "): goals " << t["goals"] << ", passes "
      << t["passes_completed"] << "/" << t["passes"] << " completed, possession "
      << num(t["possession_share"], 3) << ", shots "
      << (t["shots"].is_null() ? std::string("-") : t["shots"].dump()) << ", distance "
      << num(t["distance_m"], 1) << " m, speed while moving p50/p90/p99 " << num(v["p50"]) << " / "
      << num(v["p90"]) << " / " << num(v["p99"]) << " m/s\n   robots:";
    for (const auto& r : t["robots"])
      o << " " << r["id"] << ": " << num(r["distance_m"], 1) << " m";
    o << "\n";
  }
  if (k["world_model_error"].is_object())
    for (const char* side : {"home", "away"}) {
      const json& e = k["world_model_error"][side];
      o << k["teams"][side]["name"].get<std::string>() << " (" << side
        << ") world-model error: robots mean " << num(e["robots_m"]["mean"], 3) << " m (p95 "
        << num(e["robots_m"]["p95"], 3) << "), ball mean " << num(e["ball_m"]["mean"], 3)
        << " m (p95 " << num(e["ball_m"]["p95"], 3) << ")\n";
    }
  for (const auto& m : k["missing"]) o << "not in this log: " << m.get<std::string>() << "\n";
  return o.str();
}

}  // namespace

void add_kpis_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "kpis",
      "the KPIs of one match: an mslsim match log or a RefBox match-log zip (docs/refbox.md)");
  auto path = std::make_shared<std::string>();
  auto json_out = std::make_shared<std::string>();
  auto o = std::make_shared<refbox::KpiOptions>();
  auto beliefs = std::make_shared<std::string>();
  cmd->add_option("log", *path, "mslsim match log (plain or gzip) or RefBox match-log zip")
      ->required()
      ->type_name("LOG|F.zip");
  cmd->add_option("--json", *json_out, "write the result (mslsim.kpis/1) here ('-' = stdout)")
      ->type_name("F");
  cmd->add_option("--moving-speed", o->moving_speed,
                  "m/s: a robot at least this fast between two samples is moving")
      ->check(greater_than(0.0))
      ->capture_default_str();
  cmd->add_option("--jump-speed", o->jump_speed,
                  "m/s: a step faster than this is a relocalisation, left out of the path")
      ->check(greater_than(0.0))
      ->capture_default_str();
  cmd->add_option("--max-gap", o->max_gap, "s: samples farther apart are not joined into a path")
      ->check(greater_than(0.0))
      ->capture_default_str();
  cmd->add_option("--pass-min-distance", o->pass_min_distance,
                  "m: a RefBox log's change of ball holder nearer than this is no pass")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->add_option("--beliefs", *beliefs,
                  "an mslsim log's world-model error: the RefBox zip `match --refbox-log` wrote "
                  "for the same match")
      ->type_name("F.zip");
  cmd->callback([path, json_out, o, beliefs] {
    json k;
    if (refbox::is_zip_file(*path)) {
      k = refbox::match_kpis(refbox::kpi_source(refbox::read_refbox_zip(*path)), *o);
    } else {
      MatchLogReader log(*path);
      refbox::KpiSource source = refbox::kpi_source(log);
      if (!beliefs->empty()) {
        source.world_model_error =
            refbox::world_model_error(refbox::read_refbox_zip(*beliefs), source);
        source.missing = nlohmann::json::array();
      }
      k = refbox::match_kpis(source, *o);
    }
    CommonOptions common;
    common.json_out = *json_out;
    print_summary(common, summary_text(k));
    write_json_result(common, k);
  });
}

}  // namespace mslsim::tools
