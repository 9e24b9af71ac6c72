# mslsim: the command line, the only main() of the project.
add_executable(mslsim
  main.cpp
  common_options.cpp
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
  svg_render.cpp)
target_include_directories(mslsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim PRIVATE matches CLI11::CLI11 mslsim_flags)

# Google Benchmark micro-benchmarks of each part, where they exist.
foreach(part strategy engine agents)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}_bench.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}_bench.cmake)
  endif()
endforeach()
