# Google Benchmark micro-benchmarks of the strategy library (included from tools/CMakeLists.txt).
add_executable(mslsim_microbench_strategy ${CMAKE_CURRENT_LIST_DIR}/microbench_strategy.cpp)
target_include_directories(mslsim_microbench_strategy PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim_microbench_strategy PRIVATE strategy benchmark::benchmark mslsim_flags)
