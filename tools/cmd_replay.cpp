#include <iostream>

#include "matches/refbox/refbox_log.h"
#include "tools/commands.h"
#include "tools/refbox_replay.h"
#include "matches/match/match_log.h"
#include "tools/replay_data.h"
#include "tools/size_text.h"
#include "tools/web_page.h"

namespace mslsim::tools {

void add_replay_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("replay",
                                 "an HTML replay of a match or corner log (plain or .gz) or a "
                                 "RefBox match-log zip, self-contained");
  auto log_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<ReplayOptions>();
  cmd->add_option("log", *log_path,
                  "match or corner-episode log (" + std::string(kLogSchema) + " or " +
                      std::string(kOldLogSchema) +
                      ", plain or gzip), or a RefBox match-log zip (docs/refbox.md)")
      ->required()
      ->type_name("LOG");
  cmd->add_option("-o,--output", *out, "HTML file to write")->required()->type_name("F.html");
  cmd->add_option("--rate", options->max_rate_hz,
                  "keep at most this many frames a second (0: every logged frame; a RefBox zip: "
                  "its frame rate, 0 = 20)")
      ->check(at_least(0.0))
      ->capture_default_str();
  cmd->callback([log_path, out, options] {
    nlohmann::json data;
    if (refbox::is_zip_file(*log_path)) {
      const refbox::RefboxLog zip = refbox::read_refbox_zip(*log_path);
      data = refbox_replay_data(zip, *options);
    } else {
      MatchLogReader log(*log_path);
      data = replay_data(log, *options);
    }
    const std::string page =
        html_page({"mslsim replay: " + *log_path,
                   {"page.css", "replay.css"},
                   "replay.html",
                   {"common.js", "replay_model.js", "replay_draw.js", "replay_ui.js"}},
                  data);
    write_text_file(*out, page);
    std::cerr << "wrote " << *out << " (" << data["frames"]["count"].get<std::size_t>()
              << " frames, " << data["events"].size() << " events, " << data["decisions"].size()
              << " decisions; " << size_text(page.size()) << ")\n";
  });
}

}  // namespace mslsim::tools
