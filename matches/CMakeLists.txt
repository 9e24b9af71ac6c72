# mslsim_config: the configuration mechanism (matches/config/config.h) with the schema fragments of
# matches/config/*.json embedded at build time.
file(GLOB MSLSIM_CONFIG_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/*.json)
list(SORT MSLSIM_CONFIG_FRAGMENTS)
string(REPLACE ";" "|" fragments_arg "${MSLSIM_CONFIG_FRAGMENTS}")
set(fragments_cpp ${CMAKE_CURRENT_BINARY_DIR}/config_fragments.cpp)
add_custom_command(OUTPUT ${fragments_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${fragments_cpp} "-DFRAGMENTS=${fragments_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  DEPENDS ${MSLSIM_CONFIG_FRAGMENTS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  COMMENT "Embedding configuration schema fragments"
  VERBATIM)
# The JSON Schemas of results and logs (docs/schemas/*.json), embedded for report and merge.
file(GLOB MSLSIM_RESULT_SCHEMAS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/schemas/*.json)
list(SORT MSLSIM_RESULT_SCHEMAS)
string(REPLACE ";" "|" schemas_arg "${MSLSIM_RESULT_SCHEMAS}")
set(schemas_cpp ${CMAKE_CURRENT_BINARY_DIR}/result_schemas.cpp)
add_custom_command(OUTPUT ${schemas_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${schemas_cpp} "-DFRAGMENTS=${schemas_arg}" -DFUNCTION=result_schema_files
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  DEPENDS ${MSLSIM_RESULT_SCHEMAS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  COMMENT "Embedding the result and log schemas"
  VERBATIM)
add_library(mslsim_config STATIC config/config.cpp config/config_rules.cpp config/guarded_json.cpp config/json_schema.cpp ${fragments_cpp}
  ${schemas_cpp})
target_include_directories(mslsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim_config PUBLIC nlohmann_json::nlohmann_json PRIVATE mslsim_flags)

# matches: scenarios and runners wiring engine, referee and agents together; logs and results;
# the one place that turns the configuration into each library's Params.
# Team presets: matches/config/teams/*.json, embedded like the schema.
file(GLOB MSLSIM_TEAM_PRESETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config/teams/*.json)
list(SORT MSLSIM_TEAM_PRESETS)
string(REPLACE ";" "|" teams_arg "${MSLSIM_TEAM_PRESETS}")
set(teams_cpp ${CMAKE_CURRENT_BINARY_DIR}/team_presets.cpp)
add_custom_command(OUTPUT ${teams_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${teams_cpp} "-DFRAGMENTS=${teams_arg}" -DFUNCTION=team_preset_files
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  DEPENDS ${MSLSIM_TEAM_PRESETS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
  COMMENT "Embedding team presets"
  VERBATIM)
# The binary's version (matches/version.h), worked out from git at every build.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/mslsim_version.cpp)
add_custom_target(mslsim_version_file
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${version_cpp} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "mslsim version from git"
  VERBATIM)
set(MATCHES_SOURCES
  statistics.cpp p_value_text.cpp
  config/engine_params.cpp config/referee_params.cpp config/agent_params.cpp config/team_file.cpp
  config/corner_model_file.cpp
  config/param_grid.cpp
  match/match_log.cpp match/log_file.cpp match/match_loop.cpp match/log_events.cpp
  match/goal_line_crossing.cpp match/push_tally.cpp match/match_runner.cpp match/kpi.cpp
  match/log_tables.cpp match/log_folder_health.cpp plugin/plugin_library.cpp plugin/plugin_team.cpp plugin/plugin_guard.cpp
  experiments/experiment_cor.cpp experiments/experiment_push_accuracy.cpp
  batch/batch.cpp batch/batch_ranks.cpp batch/rank_messages.cpp batch/mpi_ranks.cpp
  batch/batch_progress.cpp batch/ledger.cpp batch/ledger_digest.cpp batch/batch_ledger.cpp
  corners/corner_situation.cpp corners/corner_setup.cpp corners/corner_fast_positioning.cpp
  corners/corner_outcome.cpp corners/corner_trace.cpp corners/corner_episode.cpp
  corners/corner_batch.cpp corners/corner_tally.cpp corners/corner_results.cpp corners/corner_selection.cpp
  corners/corner_logs.cpp corners/corner_table.cpp corners/corner_ledger.cpp
  corners/sweep.cpp corners/sweep_best.cpp corners/tune_space.cpp corners/tune.cpp
  corners/ev_oracle.cpp corners/situation_summary.cpp corners/corner_episode_csv.cpp corners/corner_analysis.cpp
  corners/corner_training_set.cpp corners/corner_model_fit.cpp
  tournament/rating.cpp tournament/tournament.cpp tournament/tournament_standings.cpp tournament/tournament_tally.cpp
  tournament/tournament_ledger.cpp
  ${teams_cpp} ${version_cpp})
add_library(matches STATIC ${MATCHES_SOURCES})
add_dependencies(matches mslsim_version_file)
target_include_directories(matches PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(matches PUBLIC mslsim_config messages engine referee agents strategy TBB::tbb
  PRIVATE ZLIB::ZLIB mslsim_flags SQLite::SQLite3 NLopt::nlopt ${CMAKE_DL_LIBS})
# MPI only in batch/mpi_ranks.cpp (the process's ranks and their link); nothing else includes mpi.h.
if(MPI_C_FOUND)
  target_link_libraries(matches PRIVATE MPI::MPI_C)
  # The C API only: mpi.h read by C++ would pull in the deprecated C++ bindings (libmpi_cxx).
  set_source_files_properties(batch/mpi_ranks.cpp PROPERTIES COMPILE_DEFINITIONS
    "MSLSIM_HAVE_MPI=1;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
endif()
# The ledger's identity names the binary's version (matches/batch/ledger.cpp).
set_source_files_properties(batch/ledger.cpp PROPERTIES COMPILE_DEFINITIONS MSLSIM_VERSION="${PROJECT_VERSION}")

# The MSL community's formats (docs/refbox.md): RefBox match-log zips read and written, their
# KPIs. minizip is zlib's zip container (Debian libminizip-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
add_library(matches_refbox STATIC
  refbox/zip_archive.cpp refbox/refbox_events.cpp refbox/refbox_log.cpp refbox/match_kpis.cpp refbox/log_kpis.cpp
  refbox/refbox_writer.cpp refbox/refbox_export.cpp)
target_include_directories(matches_refbox PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(matches_refbox PUBLIC matches nlohmann_json::nlohmann_json PRIVATE PkgConfig::MINIZIP mslsim_flags)
