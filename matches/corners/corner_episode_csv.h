// `corners --table F.csv[.gz]` (docs/corners.md "The episode table"): one row per played
// episode, for pandas or a spreadsheet: episode, draw, strategy, outcome, goal (1 or 0), chosen,
// then every decision-time feature in agents::corner_feature_fields() order, then push_failed.
// A feature not measured, or an episode without a decision, is an empty cell.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

class LogLineWriter;  // matches/match/log_file.h

std::vector<std::string> corner_csv_columns();
std::string corner_csv_row(const nlohmann::json& episode_record);

// InputError naming `option` and the path when a file cannot be made there (a missing folder,
// no permission): checked before a batch starts; nothing is left behind.
void check_corner_csv_path(const std::string& path, const std::string& option);
// The table of `episode_results`, gzip when the path ends in .gz, written to a temporary beside
// the path and renamed: never half-written under its name. InputError naming `option`.
void write_corner_csv(const std::string& path, const nlohmann::json& episode_results,
                      const std::string& option);

// The same table written as the episodes finish (`corners --no-episodes --table`): rows arrive
// in any order and are written in piece order (a row waits only for the pieces before it), to
// the temporary beside the path; commit() renames it into place once every piece has its row.
// Destroyed uncommitted (a stopped or failed batch) it removes the temporary: nothing under the
// name. The same bytes as write_corner_csv of the same records.
class CornerCsvStream {
 public:
  CornerCsvStream(std::string path, std::string option);  // InputError when it cannot be made
  ~CornerCsvStream();
  CornerCsvStream(const CornerCsvStream&) = delete;
  CornerCsvStream& operator=(const CornerCsvStream&) = delete;
  void add(std::int64_t piece,
           const nlohmann::json& episode_record);  // InputError on a failed write
  void commit();  // InputError when a row is missing or the file cannot be finished
  std::size_t waiting() const { return waiting_.size(); }  // rows held for an earlier piece

 private:
  std::string path_, option_;
  std::unique_ptr<LogLineWriter> out_;
  std::map<std::int64_t, std::string> waiting_;
  std::int64_t next_ = 0;
  bool committed_ = false;
};

}  // namespace mslsim
