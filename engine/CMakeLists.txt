# messages: the plain structs that cross between engine, referee and agents (header-only).
add_library(messages INTERFACE)
target_include_directories(messages INTERFACE ${PROJECT_SOURCE_DIR})

# engine: the physics truth (Box2D stays private: engine.h never shows it).
add_library(engine STATIC
  world.cpp
  ball_motion.cpp
  drive_limits.cpp
  housing_contact.cpp
  vision.cpp
  box2d_timer.cpp
  box2d_aabb.cpp
  box2d_toi.cpp
  box2d_collide.cpp
  box2d_baseline.cpp)
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(engine PUBLIC messages ${CMAKE_DL_LIBS} PRIVATE box2d::box2d mslsim_flags)
