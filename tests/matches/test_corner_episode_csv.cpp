// `corners --table` (matches/corners/corner_episode_csv.h): the columns in their documented
// order, a row's cells, gzip by name, and a path that cannot be written refused before anything
// is made, with nothing left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "agents/corner_features.h"
#include "matches/config/config.h"
#include "matches/corners/corner_episode_csv.h"
#include "matches/match/log_file.h"

namespace mslsim {
namespace {

using nlohmann::json;

json a_record() {
  json features = json::object();
  for (const auto& f : agents::corner_feature_fields()) features[f.name] = 0.5;
  features["keeper_x"] = nullptr;  // not seen
  json e = {
      {"episode", 7}, {"draw", 2}, {"strategy", "auto"}, {"outcome", "goal"}, {"chosen", "push"}};
  e["decision"] = {{"chosen", "push"}, {"push_failed", "none"}, {"features", features}};
  return e;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(CornerEpisodeCsv, ColumnsInTheirOrder) {
  const auto c = corner_csv_columns();
  const std::vector<std::string> head{"episode", "draw", "strategy", "outcome", "goal", "chosen"};
  ASSERT_EQ(c.size(), head.size() + agents::corner_feature_fields().size() + 1);
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(c[i], head[i]);
  EXPECT_EQ(c[6], "receiver_x");
  EXPECT_EQ(c.back(), "push_failed");
}

TEST(CornerEpisodeCsv, ARowHasACellPerColumn) {
  const auto cells = split(corner_csv_row(a_record()));
  const auto columns = corner_csv_columns();
  ASSERT_EQ(cells.size(), columns.size());
  EXPECT_EQ(cells[0], "7");
  EXPECT_EQ(cells[1], "2");
  EXPECT_EQ(cells[2], "auto");
  EXPECT_EQ(cells[3], "goal");
  EXPECT_EQ(cells[4], "1");
  EXPECT_EQ(cells[5], "push");
  for (std::size_t i = 6; i + 1 < cells.size(); ++i)
    EXPECT_EQ(cells[i], columns[i] == "keeper_x" ? "" : "0.5") << columns[i];
  EXPECT_EQ(cells.back(), "none");
  // A failed episode, no decision: empty feature cells.
  json failed = {
      {"episode", 1}, {"draw", 0}, {"strategy", "push"}, {"outcome", "failed"}, {"chosen", "none"}};
  const auto f = split(corner_csv_row(failed));
  ASSERT_EQ(f.size(), columns.size());
  EXPECT_EQ(f[4], "0");
  EXPECT_EQ(f[6], "");
}

TEST(CornerEpisodeCsv, WritesGzipByNameAndLeavesNoTemporary) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/episodes_table.csv.gz";
  write_corner_csv(path, json::array({a_record(), a_record()}), "--table");
  const auto text = read_whole_file(path);
  ASSERT_TRUE(text);
  std::stringstream s(*text);
  std::string line;
  int lines = 0;
  while (std::getline(s, line)) ++lines;
  EXPECT_EQ(lines, 3);  // the header and two rows
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(CornerEpisodeCsv, AMissingFolderIsRefusedNamingIt) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/no_such_folder/t.csv";
  try {
    check_corner_csv_path(path, "--table");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--table"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(std::string(MSLSIM_TEST_TMPDIR) + "/no_such_folder"));
  const std::string ok = std::string(MSLSIM_TEST_TMPDIR) + "/probe_table.csv";
  check_corner_csv_path(ok, "--table");
  EXPECT_FALSE(std::filesystem::exists(ok));
  EXPECT_FALSE(std::filesystem::exists(ok + ".tmp"));
}

}  // namespace
}  // namespace mslsim
