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
set(MATCHES_SOURCES match_log.cpp statistics.cpp)
# While the libraries land in parallel, files and targets join as they appear.
foreach(f engine_params.cpp experiment_cor.cpp referee_params.cpp agent_params.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND MATCHES_SOURCES ${f})
  endif()
endforeach()
# Team presets: matches/teams/*.json, embedded like the schema.
file(GLOB MSLSIM_TEAM_PRESETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/teams/*.json)
list(SORT MSLSIM_TEAM_PRESETS)
if(TARGET engine AND TARGET referee AND TARGET agents AND MSLSIM_TEAM_PRESETS
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/agent_params.cpp)
  string(REPLACE ";" "|" teams_arg "${MSLSIM_TEAM_PRESETS}")
  set(teams_cpp ${CMAKE_CURRENT_BINARY_DIR}/team_presets.cpp)
  add_custom_command(OUTPUT ${teams_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${teams_cpp} "-DFRAGMENTS=${teams_arg}" -DFUNCTION=team_preset_files
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
    DEPENDS ${MSLSIM_TEAM_PRESETS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_config.cmake
    COMMENT "Embedding team presets"
    VERBATIM)
  list(APPEND MATCHES_SOURCES match_loop.cpp team_file.cpp match_runner.cpp corner_benchmark.cpp sweep.cpp experiment_push_accuracy.cpp ${teams_cpp})
  set(MSLSIM_HAVE_MATCHES ON PARENT_SCOPE)
endif()
add_library(matches STATIC ${MATCHES_SOURCES})
target_include_directories(matches PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(matches PUBLIC mslsim_config messages TBB::tbb PRIVATE mslsim_flags)
foreach(t engine referee agents strategy)
  if(TARGET ${t})
    target_link_libraries(matches PUBLIC ${t})
  endif()
endforeach()
