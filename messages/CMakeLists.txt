# messages: the plain structs that cross between engine, referee and agents (header-only):
# messages.h (Observation, DriveCommand, RefboxCommand), field_geometry.h, seed_mix.h.
add_library(messages INTERFACE)
target_include_directories(messages INTERFACE ${PROJECT_SOURCE_DIR})
