# libFuzzer targets, one per reader (MSLSIM_FUZZ=ON with clang; tools/fuzz builds and runs them).
# The libraries are then compiled with -fsanitize=address,fuzzer-no-link (the top CMakeLists),
# so that the fuzzer sees their coverage. Seed corpus: tests/fuzz/corpus/<target>/; inputs that
# once failed: tests/fuzz/regressions/<target>/, run in the normal suite by
# tests/matches/test_fuzz_regressions.cpp.
foreach(target config team log result ledger_row)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${target} PRIVATE matches SQLite::SQLite3)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
endforeach()
