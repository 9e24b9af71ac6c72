#include <iostream>
#include <optional>
#include <sstream>

#include "matches/config/guarded_json.h"
#include "matches/config/json_schema.h"
#include "matches/corners/corner_analysis.h"
#include "matches/match/log_file.h"

#include "tools/commands.h"
#include "tools/field_view.h"
#include "tools/size_text.h"
#include "tools/web_page.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

constexpr const char* kReportSchemas[] = {"mslsim.corners/1", "mslsim.sweep/1", "mslsim.tune/1",
                                          "mslsim.tournament/1", "mslsim.standings/1"};

// "mslsim.corners/1, mslsim.sweep/1, ..." for messages and --help.
std::string schema_list() {
  std::string out;
  for (const char* s : kReportSchemas) out += (out.empty() ? "" : ", ") + std::string(s);
  return out;
}

// The result file, checked: JSON, an object, one of the schemas the report draws.
json read_result(const std::string& path) {
  const std::optional<std::string> text = read_whole_file(path);  // plain or gzip
  if (!text) throw InputError("result file '" + path + "': cannot be read");
  const std::string source = "result file '" + path + "'";
  if (!is_guarded_json(*text)) {
    std::string first_line;
    std::getline(std::istringstream(*text) >> std::ws, first_line);
    if (is_guarded_json(first_line)) {  // a JSON Lines log: the first line is its header
      const json head = read_guarded_json(first_line, source);
      if (head.is_object() && head.contains("type") && head["type"] == "header")
        throw InputError(source + ": it is a " +
                         (head.contains("schema") && head["schema"].is_string()
                              ? head["schema"].get<std::string>()
                              : std::string("JSON Lines")) +
                         " log, not a result (mslsim replay draws logs)");
    }
  }
  const json result = read_guarded_json(*text, source);
  if (!result.is_object() || !result.contains("schema") || !result["schema"].is_string())
    throw InputError(source + ": expected a JSON object with a \"schema\"");
  const std::string schema = result["schema"];
  for (const char* s : kReportSchemas)
    if (schema == s) {
      // Checked against its JSON Schema (docs/schemas/) before anything is drawn from it.
      // (mslsim.tune/1 has no JSON Schema of its own yet: it is drawn as it is.)
      if (const json* checked = schema_for_result(schema))
        if (const auto bad = schema_violation(result, *checked))
          throw InputError(source + ": not a valid " + schema + " result: " + *bad);
      return result;
    }
  throw InputError("result file '" + path + "': schema '" + schema +
                   "' is not one the report draws (" + schema_list() + ")");
}

// The per-situation section of a corners report: the main decision-time features binned, and
// the spot's map (docs/corners.md "Per-situation analysis"); null for a result without them.
json situation_analysis(const json& result) {
  json features = json::array();
  try {
    for (const char* f :
         {"receiver_line_dist", "receiver_lateral", "pass_length", "defender_pass_line_dist",
          "open_goal_width", "keeper_poi_dist", "push_rank"})
      features.push_back(corner_analysis(result, {f}, 5));
    json map = corner_analysis(result, {"receiver_lateral", "receiver_line_dist"}, 4);
    json choices = json::array();
    for (const auto& e : result["episode_results"])
      if (e["strategy"] == "auto" && e.value("draw", 0) == 0 && e.contains("decision") &&
          e["decision"].contains("features")) {
        const json& f = e["decision"]["features"];
        if (f.contains("receiver_lateral") && f["receiver_lateral"].is_number() &&
            f.contains("receiver_line_dist") && f["receiver_line_dist"].is_number())
          choices.push_back(
              {f["receiver_lateral"], f["receiver_line_dist"], e["decision"]["chosen"]});
      }
    map["auto_choices"] = choices;
    return {{"features", features}, {"map", map}};
  } catch (const InputError&) {
    return nullptr;  // no push and handle, or no features (an older result)
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report",
                                 "an HTML report with charts of a corners, sweep, tune or "
                                 "tournament result, or a tournament's standings");
  auto result_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("result", *result_path, "result JSON (" + schema_list() + ")")
      ->required()
      ->type_name("RESULT.json");
  cmd->add_option("-o,--output", *out, "HTML file to write")->required()->type_name("F.html");
  cmd->callback([result_path, out] {
    const json result = read_result(*result_path);
    // The field map draws on the result's own field when it names one, else the default field.
    const bool own_field = result.contains("field") && result["field"].is_object();
    const FieldGeometry field = field_from_json(own_field ? result["field"] : json::object());
    json data = {{"format", "mslsim.report/1"},
                 {"source", *result_path},
                 {"result", result},
                 {"field",
                  {{"own", own_field},
                   {"preset", std::string(field.preset)},
                   {"length", field.length},
                   {"width", field.width}}},
                 {"view", FieldView(field, 1.0, kViewMargin).to_json()},
                 {"shapes", field_shapes_to_json(field_shapes(field))},
                 {"line_width", field.line_width},
                 {"team_colours", {{"home", kHomeColour}, {"away", kAwayColour}}}};
    if (result["schema"] == "mslsim.corners/1") data["analysis"] = situation_analysis(result);
    const std::string page =
        html_page({"mslsim report: " + *result_path,
                   {"page.css", "report.css"},
                   "report.html",
                   {"common.js", "report_charts.js", "report_corners.js", "report_situations.js",
                    "report_sweep.js", "report_tune.js", "report_tournament.js", "report.js"}},
                  data);
    write_text_file(*out, page);
    std::cerr << "wrote " << *out << " (" << result["schema"].get<std::string>() << ", "
              << size_text(page.size()) << ")\n";
  });
}

}  // namespace mslsim::tools
