# box2d_overrides: libbox2d 2.4.1's functions that we define ourselves (box2d_overrides/README.md).
add_subdirectory(box2d_overrides)

# engine: the physics truth (Box2D stays private: engine.h never shows it).
add_library(engine STATIC
  world.cpp
  world_setup.cpp
  ball_handler.cpp
  ball_impacts.cpp
  robot_contacts.cpp
  goals_lines.cpp
  observation.cpp
  robot_clearance.cpp
  ball_motion.cpp
  drive_limits.cpp
  housing_contact.cpp
  vision.cpp
  box2d_baseline.cpp)
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(engine PUBLIC messages box2d_overrides PRIVATE box2d::box2d mslsim_flags)
