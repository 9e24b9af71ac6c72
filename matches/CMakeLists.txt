# mslsim_config: the configuration mechanism (matches/config.h) with the schema fragments of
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
add_library(mslsim_config STATIC config.cpp ${fragments_cpp})
target_include_directories(mslsim_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim_config PUBLIC nlohmann_json::nlohmann_json PRIVATE mslsim_flags)

# matches: scenarios and runners wiring engine, referee and agents together; logs and results;
# the one place that turns the configuration into each library's Params.
# Team presets: matches/teams/*.json, embedded like the schema.
file(GLOB MSLSIM_TEAM_PRESETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/teams/*.json)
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
  match_log.cpp log_file.cpp statistics.cpp
  engine_params.cpp referee_params.cpp agent_params.cpp
  experiment_cor.cpp experiment_push_accuracy.cpp
  batch.cpp batch_ranks.cpp rank_messages.cpp mpi_ranks.cpp batch_progress.cpp
  match_loop.cpp log_events.cpp goal_line_crossing.cpp push_tally.cpp match_runner.cpp team_file.cpp
  corner_situation.cpp corner_setup.cpp corner_fast_positioning.cpp corner_outcome.cpp corner_trace.cpp corner_episode.cpp
  corner_batch.cpp corner_results.cpp corner_selection.cpp corner_logs.cpp corner_table.cpp param_grid.cpp sweep.cpp sweep_best.cpp
  ledger.cpp batch_ledger.cpp corner_ledger.cpp
  kpi.cpp rating.cpp tournament.cpp tournament_standings.cpp tournament_ledger.cpp
  ${teams_cpp} ${version_cpp})
add_library(matches STATIC ${MATCHES_SOURCES})
add_dependencies(matches mslsim_version_file)
target_include_directories(matches PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(matches PUBLIC mslsim_config messages engine referee agents strategy TBB::tbb
  PRIVATE ZLIB::ZLIB mslsim_flags SQLite::SQLite3)
# MPI only in mpi_ranks.cpp (the process's ranks and their link); nothing else includes mpi.h.
if(MPI_C_FOUND)
  target_link_libraries(matches PRIVATE MPI::MPI_C)
  # The C API only: mpi.h read by C++ would pull in the deprecated C++ bindings (libmpi_cxx).
  set_source_files_properties(mpi_ranks.cpp PROPERTIES COMPILE_DEFINITIONS
    "MSLSIM_HAVE_MPI=1;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
endif()
# The ledger's identity names the binary's version (matches/ledger.cpp).
set_source_files_properties(ledger.cpp PROPERTIES COMPILE_DEFINITIONS MSLSIM_VERSION="${PROJECT_VERSION}")
