# The Python module `mslsim` (docs/design.md §5d, docs/python.md): the extension _mslsim (pybind11,
# linking the same libraries as the binary) and the package around it (mslsim/: the tables, the
# environments), put together in ${CMAKE_BINARY_DIR}/python/mslsim so that PYTHONPATH=build/python
# imports it. Built for Debian's python3 (MSLSIM_PYTHON); without pybind11 or Python's headers the
# rest of the build goes on without it.
set(MSLSIM_PYTHON /usr/bin/python3 CACHE FILEPATH "the python3 the module is built for (Debian's)")
set(Python_EXECUTABLE ${MSLSIM_PYTHON})
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "mslsim: no Python module (install pybind11-dev and python3-dev for it)")
  return()
endif()
message(STATUS "mslsim: Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

set(MSLSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the built module")
pybind11_add_module(mslsim_python MODULE module.cpp json_py.cpp log_frames.cpp selector.cpp motion_world.cpp)
set_target_properties(mslsim_python PROPERTIES OUTPUT_NAME _mslsim
  LIBRARY_OUTPUT_DIRECTORY ${MSLSIM_PYTHON_DIR}/mslsim)
target_include_directories(mslsim_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mslsim_python PRIVATE cli_options matches mslsim_flags)

# The pure-Python part of the package, copied beside the extension.
file(GLOB MSLSIM_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mslsim/*.py)
set(py_copies "")
foreach(file IN LISTS MSLSIM_PY_FILES)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${MSLSIM_PYTHON_DIR}/mslsim/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${MSLSIM_PYTHON_DIR}/mslsim/${name}
    DEPENDS ${file} VERBATIM)
  list(APPEND py_copies ${MSLSIM_PYTHON_DIR}/mslsim/${name})
endforeach()
add_custom_target(mslsim_python_files DEPENDS ${py_copies})
add_dependencies(mslsim_python mslsim_python_files)
