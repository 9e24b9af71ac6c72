#include <iostream>

#include "matches/refbox/refbox_export.h"
#include "tools/commands.h"

namespace mslsim::tools {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "an mslsim log in another format");
  cmd->require_subcommand(1);
  auto* rb =
      cmd->add_subcommand("refbox", "a match log as a RefBox match-log zip (docs/refbox.md)");
  auto log_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto o = std::make_shared<refbox::ExportOptions>();
  rb->add_option("log", *log_path, "mslsim match log (plain or gzip)")
      ->required()
      ->type_name("LOG");
  rb->add_option("-o,--output", *out, "zip file to write")->required()->type_name("F.zip");
  rb->add_option("--rate", o->rate_hz,
                 "worldstates a second per team (at most the log's frame rate)")
      ->check(within(10.0, 100.0))
      ->capture_default_str();
  rb->add_option("--epoch-ms", o->epoch0_ms, "the timestamp (epoch ms) of simulated t = 0")
      ->check(at_least(0.0))
      ->capture_default_str();
  rb->callback([log_path, out, o] {
    MatchLogReader log(*log_path);
    const refbox::RefboxExport e = refbox::export_log(log, *o);
    e.write(*out, refbox::timed_name(o->epoch0_ms));
    std::cerr << "wrote " << *out << " (" << e.samples(refbox::kTeamA) << " + "
              << e.samples(refbox::kTeamB) << " worldstates, " << e.event_lines()
              << " event lines). The log holds the truth only, not what each "
              << "team believed: the worldstates are the truth, flagged \"mslsim\": "
                 "{\"worldstate\": \"truth\"} in every entry.\n";
  });
}

}  // namespace mslsim::tools
