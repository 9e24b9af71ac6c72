// `mslsim experiment`: the thesis' experiments in simulation (docs/design.md §5).
//   cor             the COR experiment [§3.3.2.3] (matches/experiments/experiment_cor.h)
//   push-accuracy   the push accuracy experiment [§5.1]
//   (matches/experiments/experiment_push_accuracy.h)
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "matches/config/default_team.h"
#include "matches/experiments/experiment_cor.h"
#include "matches/experiments/experiment_push_accuracy.h"
#include "tools/commands.h"

namespace mslsim::tools {

namespace {

void add_cor(CLI::App& experiment) {
  auto* cmd = experiment.add_subcommand(
      "cor",
      "the thesis' COR experiment: a static robot, the ball shot at a push surface from 2 m; "
      "e_n (and e_t when oblique) measured from the trajectory before and after the impact");
  auto common = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *common, false);  // one robot, one ball: no --threads
  auto speeds = std::make_shared<std::string>("1,2,3,4,5");
  auto angle = std::make_shared<double>(0.0);
  auto face = std::make_shared<int>(2);
  cmd->add_option("--speeds", *speeds, "ball speeds just before the impact, m/s (comma list)")
      ->capture_default_str();
  cmd->add_option("--angle", *angle,
                  "incoming angle from the surface normal, deg (0 = perpendicular)")
      ->capture_default_str();
  cmd->add_option("--face", *face, "housing face shot at (0 = front/mouth, 5 = back)")
      ->capture_default_str();
  cmd->callback([common, speeds, angle, face] {
    const Config config = resolve_config(*common);
    CorExperimentOptions options;
    options.speeds = parse_number_list(*speeds, "--speeds");
    options.angle_deg = *angle;
    options.face = *face;
    options.seed = common->seed;
    const nlohmann::json result = experiment_cor(config, options);
    std::ostream& out = common->json_out == "-" ? std::cerr : std::cout;
    out << "experiment cor: face " << options.face << ", " << options.angle_deg
        << " deg, configured e_n " << result["configured"]["e_n"] << " e_t "
        << result["configured"]["e_t"] << "\n";
    for (const auto& row : result["rows"]) {
      out << "  speed_in " << row["speed_in"].get<double>() << " m/s  speed_out "
          << row["speed_out"].get<double>() << " m/s  e_n " << row["e_n"].get<double>();
      if (!row["e_t"].is_null()) out << "  e_t " << row["e_t"].get<double>();
      out << "\n";
    }
    write_json_result(*common, result);
  });
}

void add_push_accuracy(CLI::App& experiment) {
  auto* cmd = experiment.add_subcommand("push-accuracy",
                                        "the thesis' push accuracy experiment (§5.1): a shooter in "
                                        "the corner passes to D_s on the line from a "
                                        "pre-oriented pusher to the goal centre; the offset where "
                                        "the pushed ball crosses the goal line");
  auto common = std::make_shared<CommonOptions>();
  add_common_options(*cmd, *common);
  auto trials = std::make_shared<int>(20);
  auto shot = std::make_shared<double>(1.2);
  auto discard = std::make_shared<double>(0.5);
  auto team = std::make_shared<std::string>(kDefaultTeam);
  cmd->add_option("--trials", *trials, "pushes per situation")
      ->check(greater_than(0.0))
      ->capture_default_str();
  cmd->add_option("--shot-distance", *shot,
                  "D_s: the shot's target distance from the pusher on its line, m")
      ->check(within(0.3, 5.0))
      ->capture_default_str();
  cmd->add_option("--discard", *discard,
                  "discard a shot crossing the line farther than this from D_s, m")
      ->check(within(0.0, 5.0))
      ->capture_default_str();
  cmd->add_option("--team", *team, "the team whose shooter and pusher play (preset or team file)")
      ->capture_default_str();
  cmd->callback([=] {
    PushAccuracyRequest req;
    req.config = resolve_config(*common);
    req.seed = common->seed;
    req.trials = *trials;
    req.shot_distance = *shot;
    req.discard = *discard;
    req.team = *team;
    req.threads = thread_count(*common);
    const nlohmann::json result = run_push_accuracy(req);
    // The human summary, as every command prints it; the JSON only with --json (docs/design.md §5).
    std::ostringstream summary;
    summary << "experiment push-accuracy: D_s " << req.shot_distance << " m, " << req.trials
            << " trials per situation\n";
    for (const auto& s : result["situations"])
      summary << "  " << s["name"].get<std::string>() << ": kept " << s["kept"] << ", discarded "
              << s["discarded"] << ", missed " << s["missed"] << ", mean |offset| "
              << s["mean_abs_offset_m"].get<double>() << " m\n";
    summary << "  overall mean |offset| " << result["mean_abs_offset_m"].get<double>()
            << " m (thesis: 0.14 m)\n";
    print_summary(*common, summary.str());
    write_json_result(*common, result);
  });
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto* experiment =
      app.add_subcommand("experiment", "the thesis' experiments in simulation: cor, push-accuracy");
  experiment->require_subcommand(1);
  add_cor(*experiment);
  add_push_accuracy(*experiment);
}

}  // namespace mslsim::tools
