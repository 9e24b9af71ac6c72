# strategy: the thesis' decision mathematics (docs/design.md §1, §4). Eigen only.
add_library(strategy STATIC
  angles.cpp
  impact_model.cpp
  dynamic_push.cpp
  static_push.cpp
  push_angle.cpp
  push_pose.cpp
  profile_1d.cpp
  time_velocity_planner.cpp
  trapezoid_planner.cpp
  cubic_planner.cpp
  velocity_limiting.cpp
  ball_prediction.cpp
  lob_flight.cpp
  mu_field.cpp
  push_ranking.cpp
)
target_include_directories(strategy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strategy PUBLIC Eigen3::Eigen PRIVATE mslsim_flags)
