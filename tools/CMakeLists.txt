# The replay and report pages' files (tools/web/), embedded like the configuration schema.
file(GLOB MSLSIM_WEB_ASSETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js
  ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html)
list(SORT MSLSIM_WEB_ASSETS)
string(REPLACE ";" "|" web_arg "${MSLSIM_WEB_ASSETS}")
set(web_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_cpp} "-DFRAGMENTS=${web_arg}" -DFUNCTION=web_assets
          -P ${PROJECT_SOURCE_DIR}/matches/embed_config.cmake
  DEPENDS ${MSLSIM_WEB_ASSETS} ${PROJECT_SOURCE_DIR}/matches/embed_config.cmake
  COMMENT "Embedding the replay and report pages"
  VERBATIM)

# The pictures of logs (render's SVG, replay's data, the view they share), a library of their own
# so that tests/tools can check their geometry without the command line.
add_library(mslsim_pictures STATIC field_view.cpp svg_render.cpp svg_legend.cpp replay_data.cpp refbox_replay.cpp)
target_include_directories(mslsim_pictures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim_pictures PUBLIC matches matches_refbox PRIVATE mslsim_flags)

# The command line's option parsing (options every command takes, the corner batches' values),
# a library of its own so that tests reach it without main().
add_library(cli_options STATIC common_options.cpp corner_options.cpp grid_options.cpp command_requests.cpp
  output_file.cpp size_text.cpp bench_table.cpp)
target_include_directories(cli_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cli_options PUBLIC matches CLI11::CLI11 PRIVATE mslsim_flags)

# mslsim: the command line, the only main() of the project.
add_executable(mslsim
  main.cpp
  ledger_options.cpp
  cmd_config.cpp
  cmd_solve.cpp
  cmd_experiment.cpp
  cmd_bench.cpp
  cmd_render.cpp
  cmd_match.cpp
  cmd_corners.cpp
  cmd_sweep.cpp
  cmd_tune.cpp
  cmd_learn.cpp
  cmd_merge.cpp
  cmd_analyze.cpp
  cmd_tournament.cpp
  cmd_standings.cpp
  bench_engine.cpp
  bench_strategy.cpp
  bench_agents.cpp
  bench_matches.cpp
  bench_memory.cpp
  bench_ledger.cpp
  web_page.cpp
  cmd_replay.cpp
  cmd_kpis.cpp
  cmd_export.cpp
  cmd_report.cpp
  ${web_cpp})
target_include_directories(mslsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim PRIVATE cli_options mslsim_pictures matches matches_refbox CLI11::CLI11 mslsim_flags)

# Google Benchmark micro-benchmarks of each part, where they exist.
foreach(part strategy engine agents)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}_bench.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}_bench.cmake)
  endif()
endforeach()
