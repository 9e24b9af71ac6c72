cmake_minimum_required(VERSION 3.25)
# C too: the examples' plugins (examples/) and FindMPI's C component; enabled here, in the top
# directory, since a language enabled only in a subdirectory leaves CMake without its rules
# (the fuzz build, MSLSIM_MPI=OFF, failed to generate).
project(mslsim VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the benchmark and the corner batches are the main job.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MSLSIM_WERROR "Treat warnings as errors (CI)" OFF)
option(MSLSIM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
# libFuzzer targets over the readers (tests/fuzz, tools/fuzz): clang only; every library is then
# instrumented for the fuzzer's coverage and address sanitizer.
option(MSLSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
# A unity build compiles the product's sources (not the tests) eight to a unit: a fresh build of
# the binary takes a quarter of the CPU (the headers, json and CLI11 above all, are parsed once a
# batch), an edit rebuilds its batch. tools/run turns it on; a developer's own build may not.
option(MSLSIM_UNITY_BUILD "Compile the product's sources eight to a unit (tools/run: on)" OFF)
if(MSLSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MSLSIM_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++; tools/fuzz sets it)")
  endif()
  add_compile_options(-fsanitize=address,fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.0 REQUIRED)
find_package(TBB REQUIRED)
find_package(ZLIB REQUIRED)
find_package(SQLite3 3.31 REQUIRED)  # the batch ledger (docs/design.md §5b)
find_package(NLopt 2.7 REQUIRED)  # `mslsim tune`'s derivative-free search (docs/tune.md)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# OpenMPI is optional (docs/design.md §5c): with it the same binary shares corners, sweeps and tournaments
# among the ranks mpirun starts; without it everything else is the same.
option(MSLSIM_MPI "Share batches among MPI ranks when MPI is found" ON)
if(MSLSIM_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(MPI_C_FOUND)
  message(STATUS "mslsim: MPI ${MPI_C_VERSION} found (${MPIEXEC_EXECUTABLE}): batches share their pieces among the ranks")
else()
  message(STATUS "mslsim: building without MPI (install openmpi-bin and libopenmpi-dev for mpirun); "
                 "everything else works the same")
endif()

# The Box2D overrides (engine/box2d_overrides/README.md) define functions of the shared libbox2d
# 2.4.1, read its private members and call its own definitions through the dynamic linker: they
# fit only that library. Built by default where the found Box2D is it (the version of its CMake
# config, a shared library file); elsewhere the build goes without them, with the same results.
get_target_property(_box2d_type box2d::box2d TYPE)
get_target_property(_box2d_configs box2d::box2d IMPORTED_CONFIGURATIONS)
set(_box2d_files "")
foreach(_property IN ITEMS IMPORTED_LOCATION IMPORTED_LOCATION_${CMAKE_BUILD_TYPE})
  get_target_property(_file box2d::box2d ${_property})
  if(_file)
    list(APPEND _box2d_files "${_file}")
  endif()
endforeach()
if(_box2d_configs)
  foreach(_config IN LISTS _box2d_configs)
    string(TOUPPER "${_config}" _config)
    get_target_property(_file box2d::box2d IMPORTED_LOCATION_${_config})
    if(_file)
      list(APPEND _box2d_files "${_file}")
    endif()
  endforeach()
endif()
list(REMOVE_DUPLICATES _box2d_files)
set(_box2d_fits TRUE)
set(_box2d_why "")
if(NOT box2d_VERSION VERSION_EQUAL 2.4.1)
  set(_box2d_fits FALSE)
  string(APPEND _box2d_why " version ${box2d_VERSION}, not 2.4.1;")
endif()
if(NOT _box2d_type STREQUAL "SHARED_LIBRARY")
  set(_box2d_fits FALSE)
  string(APPEND _box2d_why " a ${_box2d_type}, not a SHARED_LIBRARY;")
endif()
if(NOT _box2d_files)
  set(_box2d_fits FALSE)
  string(APPEND _box2d_why " no library file named;")
endif()
foreach(_file IN LISTS _box2d_files)
  if(NOT _file MATCHES "\\.so(\\.[0-9]+)*$")
    set(_box2d_fits FALSE)
    string(APPEND _box2d_why " ${_file} is not a .so;")
  endif()
endforeach()
include(CMakeDependentOption)
cmake_dependent_option(MSLSIM_BOX2D_OVERRIDES
  "Build the Box2D overrides (engine/box2d_overrides; only for the shared libbox2d 2.4.1)" ON
  "_box2d_fits" OFF)
if(MSLSIM_BOX2D_OVERRIDES)
  message(STATUS "Box2D overrides: ON (libbox2d ${box2d_VERSION}, shared: ${_box2d_files})")
elseif(_box2d_fits)
  message(STATUS "Box2D overrides: OFF (MSLSIM_BOX2D_OVERRIDES=OFF): the library's own functions, "
    "the same results, a slower step")
else()
  message(WARNING "Box2D overrides: OFF. They were written for the shared libbox2d 2.4.1, and the "
    "Box2D found (${box2d_DIR}) is not it:${_box2d_why} building without them (the same results, "
    "a slower step; see engine/box2d_overrides/README.md).")
endif()

# Position-independent code everywhere: the Python module (python/, a shared object) links the same
# static libraries as the binary. -fno-semantic-interposition keeps the inlining of a non-PIC build.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Flags every target of ours gets. Portable code generation and no fused multiply-add,
# so that logs and hashes are identical across machines (docs/design.md §6). -fno-math-errno: nothing
# reads errno, and without it every sqrt is a call; the results are the same IEEE values.
add_library(mslsim_flags INTERFACE)
target_compile_options(mslsim_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -ffp-contract=off -fno-math-errno -fno-semantic-interposition)
if(MSLSIM_WERROR)
  target_compile_options(mslsim_flags INTERFACE -Werror)
endif()
if(MSLSIM_SANITIZE)
  target_compile_options(mslsim_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(mslsim_flags INTERFACE -fsanitize=address,undefined)
  # GCC's manual (Instrumentation Options): sanitizers raise the rate of false -Wmaybe-uninitialized
  # warnings (here inside libstdc++'s <regex>); the plain build keeps that warning as an error.
  target_compile_options(mslsim_flags INTERFACE -Wno-maybe-uninitialized)
endif()

# Dependency rules (docs/design.md §1), held by these target links:
#   messages  <- header-only plain structs shared by engine, referee, agents
#   strategy  <- Eigen only
#   engine    <- messages, Box2D
#   referee   <- engine (reads the truth)
#   agents    <- strategy, messages (never engine or referee)
#   matches   <- all of the above, nlohmann-json, TBB, SQLite
#   tools     <- matches, CLI11 (the only main())
add_subdirectory(messages)
add_subdirectory(engine)
add_subdirectory(strategy)
add_subdirectory(referee)
add_subdirectory(agents)
add_subdirectory(matches)
add_subdirectory(tools)
if(MSLSIM_UNITY_BUILD)
  set_target_properties(engine referee strategy agents mslsim_config matches matches_refbox
    cli_options mslsim_pictures mslsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
add_subdirectory(python)
add_subdirectory(examples)

enable_testing()
add_subdirectory(tests)
