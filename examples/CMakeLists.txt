# The examples (docs/plugins.md, docs/python.md): two plugin teams built as shared libraries into
# ${CMAKE_BINARY_DIR}/examples, each with its team file copied beside it (the team file names the
# library relative to itself). They use only the C ABI header, not the project's libraries.
set(MSLSIM_EXAMPLES_DIR ${CMAKE_BINARY_DIR}/examples)
foreach(example striker_team corner_selector)
  add_library(${example} MODULE ${example}.c)
  set_target_properties(${example} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${MSLSIM_EXAMPLES_DIR}
    C_STANDARD 11 C_VISIBILITY_PRESET hidden)
  target_include_directories(${example} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${example} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off $<$<BOOL:${MSLSIM_WERROR}>:-Werror>)
  target_link_libraries(${example} PRIVATE m)
  add_custom_command(TARGET ${example} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${example}.json
            ${MSLSIM_EXAMPLES_DIR}/${example}.json VERBATIM)
endforeach()
add_custom_target(examples DEPENDS striker_team corner_selector)
