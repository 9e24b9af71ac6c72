#include "matches/corners/corner_episode_csv.h"

#include <filesystem>
#include <stdexcept>

#include "agents/corner_features.h"
#include "matches/config/config.h"
#include "matches/match/log_file.h"

namespace mslsim {

using nlohmann::json;

namespace {

// A cell: numbers as JSON writes them (shortest round trip), text quoted when it must be.
std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

std::string temporary(const std::string& path) { return path + ".tmp"; }

}  // namespace

std::vector<std::string> corner_csv_columns() {
  std::vector<std::string> c{"episode", "draw", "strategy", "outcome", "goal", "chosen"};
  for (const auto& f : agents::corner_feature_fields()) c.emplace_back(f.name);
  c.emplace_back("push_failed");
  return c;
}

std::string corner_csv_row(const json& e) {
  const json none;
  const json& d = e.contains("decision") ? e["decision"] : none;
  const json& features = d.is_object() && d.contains("features") ? d["features"] : none;
  std::string row = cell(e.at("episode")) + "," + cell(e.value("draw", 0)) + "," +
                    cell(e.at("strategy")) + "," + cell(e.at("outcome")) + "," +
                    (e.at("outcome") == "goal" ? "1" : "0") + "," +
                    cell(e.value("chosen", std::string("none")));
  for (const auto& f : agents::corner_feature_fields()) {
    row.push_back(',');
    if (features.is_object() && features.contains(f.name)) row.append(cell(features[f.name]));
  }
  row.push_back(',');
  if (d.is_object() && d.contains("push_failed")) row.append(cell(d["push_failed"]));
  return row;
}

void check_corner_csv_path(const std::string& path, const std::string& option) {
  const std::filesystem::path p(path);
  const std::filesystem::path dir =
      p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(option + " '" + path + "': the folder '" + dir.string() + "' does not exist");
  if (std::filesystem::is_directory(p, ec))
    throw InputError(option + " '" + path + "': is a folder");
  try {
    LogLineWriter probe(temporary(path), false);
    probe.close();
  } catch (const std::exception&) {
    std::filesystem::remove(temporary(path), ec);
    throw InputError(option + " '" + path + "': cannot be written");
  }
  std::filesystem::remove(temporary(path), ec);
}

void write_corner_csv(const std::string& path, const json& episode_results,
                      const std::string& option) {
  const std::string tmp = temporary(path);
  try {
    LogLineWriter out(tmp, is_gzip_path(path));
    std::string header;
    for (const auto& c : corner_csv_columns()) header += (header.empty() ? "" : ",") + c;
    out.write_line(header);
    for (const auto& e : episode_results) out.write_line(corner_csv_row(e));
    out.close();
  } catch (const std::exception&) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(option + " '" + path + "': cannot be written");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(option + " '" + path + "': " + ec.message());
}

CornerCsvStream::CornerCsvStream(std::string path, std::string option)
    : path_(std::move(path)), option_(std::move(option)) {
  try {
    out_ = std::make_unique<LogLineWriter>(temporary(path_), is_gzip_path(path_));
    std::string header;
    for (const auto& c : corner_csv_columns()) header += (header.empty() ? "" : ",") + c;
    out_->write_line(header);
  } catch (const std::exception&) {
    out_.reset();
    std::error_code ec;
    std::filesystem::remove(temporary(path_), ec);
    throw InputError(option_ + " '" + path_ + "': cannot be written");
  }
}

CornerCsvStream::~CornerCsvStream() {
  if (committed_) return;
  try {
    out_.reset();
  } catch (const std::exception&) {  // the file is removed below whatever its state
  }
  std::error_code ec;
  std::filesystem::remove(temporary(path_), ec);
}

void CornerCsvStream::add(std::int64_t piece, const json& record) {
  waiting_.emplace(piece, corner_csv_row(record));
  try {
    for (auto it = waiting_.begin(); it != waiting_.end() && it->first == next_;
         it = waiting_.erase(it), ++next_)
      out_->write_line(it->second);
  } catch (const std::exception&) {
    throw InputError(option_ + " '" + path_ + "': cannot be written");
  }
}

void CornerCsvStream::commit() {
  if (!waiting_.empty())
    throw std::logic_error("corner table: the row of piece " + std::to_string(next_) +
                           " never arrived");
  try {
    out_->close();
  } catch (const std::exception&) {
    throw InputError(option_ + " '" + path_ + "': cannot be written");
  }
  std::error_code ec;
  std::filesystem::rename(temporary(path_), path_, ec);
  if (ec) throw InputError(option_ + " '" + path_ + "': " + ec.message());
  committed_ = true;
}

}  // namespace mslsim
