cmake_minimum_required(VERSION 3.25)
project(mslsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the benchmark and the corner batches are the main job.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MSLSIM_WERROR "Treat warnings as errors (CI)" OFF)
option(MSLSIM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.0 REQUIRED)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Flags every target of ours gets. Portable code generation and no fused multiply-add,
# so that logs and hashes are identical across machines (DESIGN §6). -fno-math-errno: nothing
# reads errno, and without it every sqrt is a call; the results are the same IEEE values.
add_library(mslsim_flags INTERFACE)
target_compile_options(mslsim_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -ffp-contract=off -fno-math-errno)
if(MSLSIM_WERROR)
  target_compile_options(mslsim_flags INTERFACE -Werror)
endif()
if(MSLSIM_SANITIZE)
  target_compile_options(mslsim_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(mslsim_flags INTERFACE -fsanitize=address,undefined)
endif()

# Dependency rules (DESIGN §1), held by these target links:
#   messages  <- header-only plain structs shared by engine, referee, agents
#   strategy  <- Eigen only
#   engine    <- messages, Box2D
#   referee   <- engine (reads the truth)
#   agents    <- strategy, messages (never engine or referee)
#   matches   <- all of the above, nlohmann-json, TBB
#   tools     <- matches, CLI11 (the only main())
add_subdirectory(engine)
add_subdirectory(strategy)
add_subdirectory(referee)
add_subdirectory(agents)
add_subdirectory(matches)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
