# referee: the MSL rules (docs/design.md §3b). Reads the engine's truth; links engine PUBLIC.
# The rule logic (everything but referee_world.cpp) uses only the engine's header types, so
# the rule tests link without the engine's implementation.
add_library(referee STATIC
  field_regions.cpp
  restart_placement.cpp
  out_of_play.cpp
  goal_validity.cpp
  set_piece_distances.cpp
  ball_handling_fouls.cpp
  charging.cpp
  game_state.cpp
  referee_world.cpp)
target_include_directories(referee PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(referee PUBLIC messages PRIVATE mslsim_flags)
if(TARGET engine)
  target_link_libraries(referee PUBLIC engine)
endif()
