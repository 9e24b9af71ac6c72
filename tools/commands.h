// The mslsim subcommands. main.cpp builds the CLI11 app and calls each add_*_command once;
// every command lives in its own cmd_<name>.cpp. A command's callback throws
// mslsim::InputError for bad usage or input (exit 2); anything else escaping is exit 1.
#pragma once

#include <CLI/CLI.hpp>

#include "tools/common_options.h"

namespace mslsim::tools {

// Ends a command with this exit code, its message already printed (a stopped batch: 130, 143).
struct CommandExit {
  int code = 1;
};

void add_config_command(CLI::App& app);      // cmd_config.cpp: config dump
void add_solve_command(CLI::App& app);       // cmd_solve.cpp: solve push | solve trajectory
void add_experiment_command(CLI::App& app);  // cmd_experiment.cpp: experiment cor | push-accuracy
void add_bench_command(
    CLI::App& app);  // cmd_bench.cpp: bench [--only engine|strategy|agents|matches]
void add_render_command(CLI::App& app);      // cmd_render.cpp: render LOG --t S -o F.svg
void add_match_command(CLI::App& app);       // cmd_match.cpp
void add_corners_command(CLI::App& app);     // cmd_corners.cpp
void add_sweep_command(CLI::App& app);       // cmd_sweep.cpp
void add_tune_command(CLI::App& app);        // cmd_tune.cpp
void add_learn_command(CLI::App& app);       // cmd_learn.cpp: learn corner-selector RESULT.. -o M
void add_merge_command(CLI::App& app);       // cmd_merge.cpp
void add_analyze_command(CLI::App& app);     // cmd_analyze.cpp: analyze RESULT.json --by F[,F2]
void add_replay_command(CLI::App& app);      // cmd_replay.cpp: replay LOG -o F.html
void add_report_command(CLI::App& app);      // cmd_report.cpp: report RESULT.json -o F.html
void add_tournament_command(CLI::App& app);  // cmd_tournament.cpp
void add_standings_command(CLI::App& app);   // cmd_standings.cpp
void add_kpis_command(CLI::App& app);        // cmd_kpis.cpp: kpis LOG|F.zip
void add_export_command(CLI::App& app);      // cmd_export.cpp: export refbox LOG -o F.zip

}  // namespace mslsim::tools
