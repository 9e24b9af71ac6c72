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
set(MATCHES_SOURCES
  match_log.cpp statistics.cpp
  engine_params.cpp referee_params.cpp agent_params.cpp
  experiment_cor.cpp experiment_push_accuracy.cpp
  batch.cpp match_loop.cpp match_runner.cpp team_file.cpp corner_benchmark.cpp sweep.cpp
  kpi.cpp rating.cpp tournament.cpp tournament_standings.cpp tournament_ledger.cpp
  ${teams_cpp})
add_library(matches STATIC ${MATCHES_SOURCES})
target_include_directories(matches PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(matches PUBLIC mslsim_config messages engine referee agents strategy TBB::tbb
  PRIVATE SQLite::SQLite3 mslsim_flags)
# The tournament's ledger seam uses the batch ledger (matches/ledger.h) once it is there.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ledger.h)
  set_property(SOURCE tournament_ledger.cpp APPEND PROPERTY COMPILE_DEFINITIONS MSLSIM_HAS_LEDGER=1)
endif()
