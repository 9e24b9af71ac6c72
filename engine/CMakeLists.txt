# messages: the plain structs that cross between engine, referee and agents (header-only).
add_library(messages INTERFACE)
target_include_directories(messages INTERFACE ${PROJECT_SOURCE_DIR})

# engine: the physics truth. Sources are added by the engine work (world.cpp, ...).
