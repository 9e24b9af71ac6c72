# box2d_overrides: our definitions of some of libbox2d 2.4.1's own functions (README.md here).
# The surface (box2d_overrides.cpp: the switch, the call counts) is always built; the overrides
# themselves only when MSLSIM_BOX2D_OVERRIDES is on (the top-level check of libbox2d).
add_library(box2d_overrides STATIC box2d_overrides.cpp)
if(MSLSIM_BOX2D_OVERRIDES)
  target_sources(box2d_overrides PRIVATE timer.cpp fixture_boxes.cpp time_of_impact.cpp collide.cpp)
  target_compile_definitions(box2d_overrides PRIVATE MSLSIM_BOX2D_OVERRIDES_BUILT=1)
  # The library's own definitions are found under ours through dlsym(RTLD_NEXT).
  target_link_libraries(box2d_overrides PUBLIC ${CMAKE_DL_LIBS})
else()
  target_compile_definitions(box2d_overrides PRIVATE MSLSIM_BOX2D_OVERRIDES_BUILT=0)
endif()
target_include_directories(box2d_overrides PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(box2d_overrides PRIVATE box2d::box2d mslsim_flags)
