# The Python module's tests (pytest, label python): one ctest test per file, run by Debian's
# python3 with the built module importable. Skipped where the module is not built (python/).
if(NOT TARGET mslsim_python)
  return()
endif()
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS python_tests)
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python.${stem}
    COMMAND ${MSLSIM_PYTHON} -m pytest -q -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${stem} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${MSLSIM_PYTHON_DIR};MSLSIM_BINARY=$<TARGET_FILE:mslsim>;MSLSIM_TEST_TMPDIR=${CMAKE_CURRENT_BINARY_DIR};MSLSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MSLSIM_EXAMPLES_DIR=${CMAKE_BINARY_DIR}/examples")
endforeach()
