#include <iostream>
#include <optional>
#include <sstream>

#include "matches/match/log_file.h"

#include "tools/commands.h"
#include "tools/field_view.h"
#include "tools/web_page.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

constexpr const char* kReportSchemas[] = {"mslsim.corners/1", "mslsim.sweep/1", "mslsim.tune/1", "mslsim.tournament/1"};

// The result file, checked: JSON, an object, one of the schemas the report draws.
json read_result(const std::string& path) {
  const std::optional<std::string> text = read_whole_file(path);  // plain or gzip
  if (!text) throw InputError("result file '" + path + "': cannot be read");
  json result;
  try {
    result = json::parse(*text);
  } catch (const json::parse_error& e) {
    std::string first_line;
    std::getline(std::istringstream(*text) >> std::ws, first_line);
    try {  // a JSON Lines log: the first line is its header
      const json head = json::parse(first_line);
      if (head.is_object() && head.value("type", "") == "header")
        throw InputError("result file '" + path + "': it is a " + head.value("schema", std::string("JSON Lines")) +
                         " log, not a result (mslsim replay draws logs)");
    } catch (const json::parse_error&) {
    }
    throw InputError("result file '" + path + "': not JSON (" + std::string(e.what()) + ")");
  }
  if (!result.is_object() || !result.contains("schema") || !result["schema"].is_string())
    throw InputError("result file '" + path + "': expected a JSON object with a \"schema\"");
  const std::string schema = result["schema"];
  for (const char* s : kReportSchemas)
    if (schema == s) return result;
  throw InputError("result file '" + path + "': schema '" + schema +
                   "' is not one the report draws (mslsim.corners/1, mslsim.sweep/1, mslsim.tune/1, mslsim.tournament/1)");
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "an HTML report with charts of a corners, sweep, tune or tournament result");
  auto result_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("result", *result_path, "result JSON (mslsim.corners/1, mslsim.sweep/1, mslsim.tune/1, mslsim.tournament/1)")
      ->required()
      ->type_name("RESULT.json");
  cmd->add_option("-o,--output", *out, "HTML file to write")->required()->type_name("F.html");
  cmd->callback([result_path, out] {
    const json result = read_result(*result_path);
    // The field map draws on the result's own field when it names one, else the default field.
    const bool own_field = result.contains("field") && result["field"].is_object();
    const FieldGeometry field = field_from_json(own_field ? result["field"] : json::object());
    const json data = {{"format", "mslsim.report/1"},
                       {"source", *result_path},
                       {"result", result},
                       {"field", {{"own", own_field}, {"preset", std::string(field.preset)},
                                  {"length", field.length}, {"width", field.width}}},
                       {"view", FieldView(field, 1.0, kViewMargin).to_json()},
                       {"shapes", field_shapes_to_json(field_shapes(field))},
                       {"line_width", field.line_width},
                       {"team_colours", {{"home", kHomeColour}, {"away", kAwayColour}}}};
    const std::string page = html_page({"mslsim report: " + *result_path,
                                        {"page.css", "report.css"},
                                        "report.html",
                                        {"common.js", "report_charts.js", "report_corners.js", "report_sweep.js", "report_tune.js",
                                         "report_tournament.js", "report.js"}},
                                       data);
    write_text_file(*out, page);
    std::cerr << "wrote " << *out << " (" << result["schema"].get<std::string>() << ", "
              << (page.size() + 1023) / 1024 << " KB)\n";
  });
}

}  // namespace mslsim::tools
