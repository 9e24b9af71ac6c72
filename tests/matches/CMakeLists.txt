mslsim_add_test_suite(NAME config_tests
  SOURCES test_config.cpp test_config_hash.cpp test_team_scope.cpp test_team_precedence.cpp test_team_extends.cpp
          test_team_presets.cpp test_param_grid.cpp test_match_log.cpp test_log_file.cpp test_log_tables.cpp test_statistics.cpp test_agent_params.cpp
          test_goal_line_crossing.cpp test_sweep_best.cpp test_batch_progress.cpp test_tune_space.cpp test_ev_oracle.cpp
          test_guarded_json.cpp test_fuzz_regressions.cpp test_json_schema.cpp test_config_rules.cpp test_p_value_text.cpp test_world_presets.cpp
          test_corner_model_fit.cpp
  LIBS matches SQLite::SQLite3)
target_compile_definitions(config_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}"
  MSLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The scenario suites: the whole stack (engine, referee, agents).
mslsim_add_test_suite(NAME matches_tests
  SOURCES test_corner_situation.cpp test_corner_setup.cpp test_corner_fast_positioning.cpp test_corner_outcome.cpp
          test_corner_episode.cpp test_corner_batch.cpp test_corner_results.cpp test_corner_selection.cpp test_corner_trace.cpp test_match_loop_observer.cpp
          test_sweep.cpp test_team_file.cpp test_experiment_push_accuracy.cpp test_match_roles.cpp test_log_events.cpp
          test_corner_logs.cpp test_experiment_cor.cpp test_tune.cpp test_corner_draws.cpp test_corner_analysis.cpp
          test_corner_episode_csv.cpp test_corner_tally.cpp test_deliberation_agreement.cpp
  LIBS matches)
target_compile_definitions(matches_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
# Golden log hashes hold for the Release binary they were recorded with (docs/design.md §3: the same
# binary, config and seed); the sanitizer build (.ci/run) skips this label.
mslsim_add_test_suite(NAME regression_tests
  SOURCES test_regression_matches.cpp
  LIBS matches)
target_compile_definitions(regression_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}"
  MSLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Heavy statistics (label heavy_tests): the default step against a 1 ms step.
mslsim_add_test_suite(NAME heavy_tests
  SOURCES test_step_agreement.cpp
  LIBS matches)

# The batch runner: threads inside a process, ranks of a job (as threads joined in-process).
mslsim_add_test_suite(NAME batch_tests SOURCES test_batch.cpp test_batch_ranks.cpp LIBS matches)

# MPI (label mpi): the batch among real ranks, this binary started by mpirun; and the probe, a toy
# batch that the fault tests (tests/tools/test_mpi_cli.cpp) kill and resume.
if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(mpi_batch_tests test_mpi_batch.cpp)
  target_link_libraries(mpi_batch_tests PRIVATE matches GTest::gtest mslsim_flags)
  target_include_directories(mpi_batch_tests PRIVATE ${PROJECT_SOURCE_DIR})
  foreach(ranks 2 3)
    add_test(NAME mpi_batch_np${ranks}
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:mpi_batch_tests>)
    set_tests_properties(mpi_batch_np${ranks} PROPERTIES LABELS mpi TIMEOUT 120
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
  add_executable(mpi_batch_probe mpi_batch_probe.cpp)
  target_link_libraries(mpi_batch_probe PRIVATE matches mslsim_flags)
  target_include_directories(mpi_batch_probe PRIVATE ${PROJECT_SOURCE_DIR})
else()
  # Say why the label is empty; CI (MSLSIM_MPI_REQUIRED) counts it a failure.
  add_test(NAME mpi_unavailable COMMAND sh -c
    "echo 'MPI tests skipped: no MPI or mpirun at configure time (install openmpi-bin libopenmpi-dev, reconfigure)'; test -z \"$MSLSIM_MPI_REQUIRED\" && exit 77; exit 1")
  set_tests_properties(mpi_unavailable PROPERTIES LABELS mpi SKIP_RETURN_CODE 77)
endif()

# The batch ledger: the library (SQLite opened directly, as a user's sqlite3 sees the file) and
# the command line killed and resumed; the longer kill runs carry the label heavy.
mslsim_add_test_suite(NAME ledger_tests SOURCES test_ledger.cpp test_ledger_digest.cpp test_plugin_digests.cpp LIBS matches SQLite::SQLite3)
target_compile_definitions(ledger_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
foreach(suite ledger_cli_tests heavy_ledger_cli_tests)
  mslsim_add_test_suite(NAME ${suite} SOURCES test_ledger_cli.cpp LIBS matches SQLite::SQLite3)
  add_dependencies(${suite} mslsim)
  target_compile_definitions(${suite} PRIVATE MSLSIM_BINARY="$<TARGET_FILE:mslsim>"
    MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")
endforeach()
target_compile_definitions(heavy_ledger_cli_tests PRIVATE MSLSIM_LEDGER_HEAVY=1)

# The tournament: ratings, KPIs, standings, the ledger's games table, and short round robins.
mslsim_add_test_suite(NAME tournament_tests
  SOURCES test_rating.cpp test_kpi.cpp test_tournament_standings.cpp test_tournament.cpp test_tournament_tally.cpp
  LIBS matches cli_options SQLite::SQLite3)
target_compile_definitions(tournament_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}")

# Plugin teams (docs/plugins.md): loading and refusing them, clamping their commands, with two
# test plugins built here and the examples' libraries.
foreach(plugin wrong_abi wild_commands)
  add_library(test_plugin_${plugin} MODULE plugins/${plugin}.c)
  target_include_directories(test_plugin_${plugin} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_plugin_${plugin} PRIVATE m)
  set_target_properties(test_plugin_${plugin} PROPERTIES C_VISIBILITY_PRESET hidden)
endforeach()
mslsim_add_test_suite(NAME plugin_tests SOURCES test_plugin_team.cpp test_plugin_guard.cpp LIBS matches)
add_dependencies(plugin_tests test_plugin_wrong_abi test_plugin_wild_commands striker_team corner_selector)
target_compile_definitions(plugin_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}"
  WRONG_ABI_PLUGIN="$<TARGET_FILE:test_plugin_wrong_abi>" WILD_PLUGIN="$<TARGET_FILE:test_plugin_wild_commands>"
  EXAMPLES_DIR="${CMAKE_BINARY_DIR}/examples")
# The MSL community's formats (matches/refbox): RefBox match-log zips and KPIs.
mslsim_add_test_suite(NAME refbox_tests SOURCES test_refbox_log.cpp test_refbox_kpis.cpp LIBS matches_refbox)
target_compile_definitions(refbox_tests PRIVATE MSLSIM_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}"
  MSLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
