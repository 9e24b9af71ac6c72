#include <iostream>

#include "tools/commands.h"
#include "matches/match/match_log.h"
#include "tools/svg_render.h"
#include "tools/web_page.h"

namespace mslsim::tools {

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "draw one moment of a match or corner log as SVG (plain or .gz log)");
  auto log_path = std::make_shared<std::string>();
  auto t = std::make_shared<double>(0.0);
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<SvgOptions>();
  cmd->add_option("log", *log_path,
                  "match or corner-episode log (" + std::string(kLogSchema) + " or " +
                      std::string(kOldLogSchema) + ", plain or gzip)")
      ->required()
      ->type_name("LOG");
  cmd->add_option("--t", *t, "simulated time in s: the last frame at or before it")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->add_option("-o,--output", *out, "SVG file to write ('-' = stdout)")
      ->required()
      ->type_name("F.svg");
  cmd->add_option("--scale", options->pixels_per_metre, "pixels per metre")
      ->check(within(5.0, 400.0))
      ->capture_default_str();
  auto no_labels = std::make_shared<bool>(false);
  cmd->add_flag("--no-labels", *no_labels, "leave out the role and action labels");
  cmd->callback([log_path, t, out, options, no_labels] {
    options->labels = !*no_labels;
    MatchLogReader log(*log_path);
    const SvgScene scene = scene_at(log, *t);
    const std::string svg = render_frame_svg(scene, *options);
    if (*out == "-") {
      std::cout << svg;
      return;
    }
    write_text_file(*out, svg);
    std::cerr << "wrote " << *out << " (frame at t = " << scene.frame["t"].get<double>() << " s)\n";
  });
}

}  // namespace mslsim::tools
