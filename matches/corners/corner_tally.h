// A corner batch's statistics gathered as its episode records finish (`corners --no-episodes`,
// docs/corners.md "Memory"): the "strategies", "paired" and "selection" blocks of
// corner_statistics (corner_results.h) without keeping the records. A record is reduced at once
// to a few facts (its outcome, time to goal, choices); a situation's facts are kept only until
// every noise draw of it under every strategy has arrived, then folded into counts and dropped.
// What stays grows with the goals (their times, for the median) and the auto mismatches (their
// episode numbers), not with the records. Records may arrive in any order (threads, MPI ranks,
// a resumed ledger first): the blocks are those of the records in piece order.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "matches/statistics.h"

namespace mslsim {

class CornerTally {
 public:
  // `strategies`: the batch's strategy order; `draws`: the noise draws of every situation.
  CornerTally(std::vector<std::string> strategies, int draws);
  // One episode record (corner_episode_record) of piece `piece`; each piece once.
  void add(std::int64_t piece, const nlohmann::json& record);
  // {"strategies", "paired", "selection"}: equal to corner_statistics' blocks of the same records.
  nlohmann::json statistics() const;
  double simulated_s() const { return simulated_s_; }  // the records' simulated seconds (timing)
  std::int64_t records() const { return records_; }
  std::size_t pending_situations() const { return pending_.size(); }  // not yet folded

  // What a record is reduced to.
  struct Fact {
    std::int64_t piece = 0;
    bool goal = false;
    std::string outcome;
    double time_to_goal_s = 0.0;
    std::string chosen;                      // the record's "chosen" ("none" when absent)
    std::optional<std::string> decided;      // decision.chosen, when a decision was made
    std::optional<std::string> free_choice;  // decision.free_choice
  };
  // One strategy's counts.
  struct Strategy {
    std::int64_t n = 0, goals = 0;
    std::map<std::string, std::int64_t> outcomes;
    std::vector<std::pair<std::int64_t, double>> times;  // (piece, time to goal) of each goal
    std::map<std::string, std::int64_t> chosen;          // auto's
  };
  // The cross-fitted oracle's contribution of units whose choice is already known, or of those
  // whose choosing half tied (chosen at the end by the batch's halves, ev_oracle.h).
  struct EvPart {
    std::int64_t episodes = 0, goals = 0, auto_goals = 0, auto_agrees = 0;
    PairedTable against_auto;
  };

 private:
  using Unit = std::vector<std::optional<Fact>>;  // one (episode, draw): a fact per strategy
  struct Situation {
    std::map<int, Unit> draws;
    std::int64_t arrived = 0;
  };
  void fold(int episode, const Situation& s);
  nlohmann::json selection_json() const;

  std::vector<std::string> names_;
  int draws_ = 1;
  int push_ = -1, handle_ = -1, auto_ = -1;  // the strategies' indices (-1: not played)
  std::map<int, Situation> pending_;
  std::int64_t records_ = 0;
  double simulated_s_ = 0.0;
  // strategies and pairs
  std::vector<Strategy> strategies_;
  std::vector<PairedTable> pairs_;  // i < j, in corner_statistics' order
  // selection (corner_selection.h)
  std::int64_t units_ = 0, oracle_ = 0, push_goals_ = 0, handle_goals_ = 0, auto_goals_ = 0;
  PairedTable regret_, against_push_, against_handle_;
  std::int64_t equals_chosen_ = 0, free_compared_ = 0, free_agrees_ = 0;
  std::vector<std::pair<int, int>> mismatches_;                   // (episode, draw)
  std::map<std::string, std::array<std::int64_t, 4>> by_choice_;  // episodes, auto, push, handle
  std::array<std::array<std::int64_t, 2>, 2> ev_halves_{};        // [half][push, handle] goals
  EvPart ev_decided_;
  std::array<std::array<EvPart, 2>, 2> ev_tied_{};  // [choosing half][push chosen, handle chosen]
};

}  // namespace mslsim
