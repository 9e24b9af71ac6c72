#include "matches/corners/corner_logs.h"

#include <algorithm>
#include <filesystem>

#include "matches/config/config.h"
#include "matches/match/log_file.h"

namespace mslsim {

using nlohmann::json;

namespace {

constexpr std::string_view kFlag = "--log-only";

std::vector<std::string> strategy_names() { return {"push", "handle", "auto"}; }
std::vector<std::string> outcome_names() {
  std::vector<std::string> out;
  for (int o = 0; o < kCornerOutcomeCount; ++o)
    out.emplace_back(to_string(static_cast<CornerOutcome>(o)));
  return out;
}
std::vector<std::string> chosen_names() {  // what the corner taker may choose, or "none"
  std::vector<std::string> out;
  for (int s = 0; s < agents::kSkillCount; ++s)
    out.emplace_back(agents::to_string(static_cast<agents::Skill>(s)));
  out.emplace_back("none");
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

bool in(const std::vector<std::string>& allowed, std::string_view value) {
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

}  // namespace

std::string corner_log_name(int episode, std::string_view strategy, bool gzip, int draw) {
  const std::string d = draw >= 0 ? "_d" + std::to_string(draw) : "";
  return "corner_" + std::to_string(episode) + d + "_" + std::string(strategy) +
         (gzip ? ".log.gz" : ".log");
}

CornerLogFilter parse_corner_log_filter(std::string_view text) {
  CornerLogFilter f;
  if (text.empty())
    throw InputError(std::string(kFlag) +
                     ": expected KEY=VALUE[,KEY=VALUE...] (keys strategy, outcome, chosen)");
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string term(text.substr(start, comma - start));
    const std::size_t eq = term.find('=');
    const std::string where = std::string(kFlag) + " '" + std::string(text) + "': ";
    if (eq == std::string::npos || eq == 0 || eq + 1 == term.size())
      throw InputError(where + "'" + term + "' is not KEY=VALUE (keys strategy, outcome, chosen)");
    const std::string key = term.substr(0, eq), value = term.substr(eq + 1);
    std::vector<std::string>* list = nullptr;
    std::vector<std::string> allowed;
    if (key == "strategy") {
      list = &f.strategies;
      allowed = strategy_names();
    } else if (key == "outcome") {
      list = &f.outcomes;
      allowed = outcome_names();
    } else if (key == "chosen") {
      list = &f.chosen;
      allowed = chosen_names();
    } else {
      throw InputError(where + "unknown key '" + key + "' (expected strategy, outcome or chosen)");
    }
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
      throw InputError(where + "unknown " + key + " '" + value + "' (expected " + joined(allowed) +
                       ")");
    if (std::find(list->begin(), list->end(), value) == list->end()) list->push_back(value);
    start = comma + 1;
  }
  return f;
}

std::string to_string(const CornerLogFilter& f) {
  std::string out;
  const auto add = [&](const char* key, const std::vector<std::string>& values) {
    for (const auto& v : values) {
      if (!out.empty()) out += ',';
      out.append(key).append("=").append(v);
    }
  };
  add("strategy", f.strategies);
  add("outcome", f.outcomes);
  add("chosen", f.chosen);
  return out;
}

bool logs_strategy(const CornerLogFilter& f, std::string_view strategy) {
  return in(f.strategies, strategy);
}

bool keeps_log(const CornerLogFilter& f, std::string_view strategy, std::string_view outcome,
               std::string_view chosen) {
  return in(f.strategies, strategy) && in(f.outcomes, outcome) && in(f.chosen, chosen);
}

json corner_log_header(const CornerSituation& situation, agents::CornerStrategy strategy) {
  return {{"episode", situation.episode},
          {"strategy", std::string(agents::to_string(strategy))},
          {"situation", corner_situation_json(situation)}};
}

json corner_outcome_event(const CornerEpisode& e, double t) {
  json j = {
      {"t", t},
      {"kind", "outcome"},
      {"episode", e.episode},
      {"strategy", std::string(agents::to_string(e.strategy))},
      {"outcome", std::string(to_string(e.outcome))},
      {"time_to_goal_s", e.outcome == CornerOutcome::Goal ? json(e.time_to_goal) : json(nullptr)},
      {"chosen", e.chosen}};
  if (e.outcome == CornerOutcome::Failed) j["failure"] = e.failure;
  return j;
}

std::string corner_log_index_name(const Shard& shard) {
  if (shard.count == 1) return "index.jsonl";
  return "index." + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl";
}

void write_corner_log_index(const CornerRequest& req, const json& episode_results) {
  if (!req.log_dir) return;
  const std::filesystem::path dir(*req.log_dir);
  LogLineWriter index((dir / corner_log_index_name(req.shard)).string());
  for (const auto& r : episode_results) {
    const std::string strategy = r["strategy"], outcome = r["outcome"],
                      chosen = r.value("chosen", "none");
    if (!keeps_log(req.log_only, strategy, outcome, chosen)) continue;
    const int episode = r["episode"];
    const int draw = req.draws > 1 ? r.value("draw", 0) : -1;
    const std::string file = corner_log_name(episode, strategy, req.log_gzip, draw);
    json line{{"episode", episode},
              {"strategy", strategy},
              {"outcome", outcome},
              {"chosen", chosen},
              {"time_to_goal_s", r.value("time_to_goal_s", json(nullptr))},
              {"file", std::filesystem::exists(dir / file) ? json(file) : json(nullptr)}};
    if (draw >= 0) line["draw"] = draw;
    index.write_line(line.dump());
  }
  index.close();
}

}  // namespace mslsim
