#include <fstream>
#include <iostream>

#include "tools/commands.h"
#include "tools/svg_render.h"

namespace mslsim::tools {

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "draw one frame of a match log as SVG");
  auto log_path = std::make_shared<std::string>();
  auto t = std::make_shared<double>(0.0);
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<SvgOptions>();
  cmd->add_option("log", *log_path, "match log (mslsim.log/1)")->required()->type_name("LOG");
  cmd->add_option("--t", *t, "simulated time in s: the last frame at or before it")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->add_option("-o,--output", *out, "SVG file to write ('-' = stdout)")->required()->type_name("F.svg");
  cmd->add_option("--scale", options->pixels_per_metre, "pixels per metre")
      ->check(within(5.0, 400.0))
      ->capture_default_str();
  cmd->callback([log_path, t, out, options] {
    const MatchLog log = read_match_log(*log_path);
    const std::string svg = render_frame_svg(log, frame_at(log, *t), *options);
    if (*out == "-") {
      std::cout << svg;
      return;
    }
    std::ofstream file(*out, std::ios::binary | std::ios::trunc);
    if (!file || !(file << svg)) throw InputError("-o '" + *out + "': cannot be written");
    std::cerr << "wrote " << *out << " (frame at t = " << frame_at(log, *t)["t"].get<double>() << " s)\n";
  });
}

}  // namespace mslsim::tools
