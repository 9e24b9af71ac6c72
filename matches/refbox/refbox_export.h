// Where an exported RefBox match log comes from (refbox_writer.h): a match being played, whose
// teams' beliefs are sampled (BeliefRecorder), or an mslsim log, which holds only the truth
// (export_log: the worldstates are the truth, flagged so in every entry and the summary).
#pragma once

#include <string>

#include "matches/match/match_log.h"
#include "matches/match/match_loop.h"
#include "matches/refbox/refbox_writer.h"

namespace mslsim::refbox {

// The RefBox's timed name of a moment (Log.pde createTimedName): "YYYYMMDD_HHMMSS", UTC.
std::string timed_name(std::int64_t epoch_ms);

class BeliefRecorder {
 public:
  BeliefRecorder(const std::string& home_name, const std::string& away_name, ExportOptions options);
  // After begin_match and after every tick: the RefBox commands of the tick, and both teams'
  // beliefs when a sample is due.
  void see(const MatchLoop& loop);
  RefboxExport& result() { return out_; }

 private:
  std::array<std::string, 2> short_;
  RefboxExport out_;
};

RefboxExport export_log(MatchLogReader& log, ExportOptions options);

}  // namespace mslsim::refbox
