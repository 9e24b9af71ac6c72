# The command line's option parsing (options every command takes, the corner batches' values),
# a library of its own so that tests reach it without main().
add_library(cli_options STATIC common_options.cpp corner_options.cpp grid_options.cpp)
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
  cmd_merge.cpp
  cmd_tournament.cpp
  cmd_standings.cpp
  bench_engine.cpp
  bench_strategy.cpp
  bench_agents.cpp
  bench_matches.cpp
  bench_ledger.cpp
  svg_render.cpp)
target_include_directories(mslsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim PRIVATE cli_options matches CLI11::CLI11 mslsim_flags)

# Google Benchmark micro-benchmarks of each part, where they exist.
foreach(part strategy engine agents)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}_bench.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}_bench.cmake)
  endif()
endforeach()
