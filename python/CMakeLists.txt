# The Python package nashgrid (docs/python.md): the pybind11 module nashgrid._nashgrid, built
# from the same layer libraries as the command, and the pure-Python part beside it. The build
# tree's python/ folder is an importable package root: PYTHONPATH=build/python.
file(GLOB nashgrid_module_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(_nashgrid MODULE NO_EXTRAS ${nashgrid_module_srcs}
  # the command's own parsing of --set and the learning options, so errors read the same
  ${NASHGRID_SRC}/cli/scenario_args.cc ${NASHGRID_SRC}/cli/learning_args.cc)
target_link_libraries(_nashgrid PRIVATE nashgrid_all CLI11::CLI11 nlohmann_json::nlohmann_json
                      fmt::fmt-header-only)
# Shared third-party libraries (see nashgrid_dep in the root CMakeLists.txt).
set_target_properties(_nashgrid PROPERTIES NASHGRID_SHARED_DEPS ON
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/nashgrid)

# The pure-Python files, copied beside the module.
file(GLOB nashgrid_py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nashgrid/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/nashgrid/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/nashgrid/py.typed)
set(nashgrid_py_copies "")
foreach(f ${nashgrid_py_files})
  get_filename_component(fname ${f} NAME)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/nashgrid/${fname})
  add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${out} DEPENDS ${f} VERBATIM)
  list(APPEND nashgrid_py_copies ${out})
endforeach()
add_custom_target(nashgrid_python_files ALL DEPENDS ${nashgrid_py_copies})
add_dependencies(_nashgrid nashgrid_python_files)

if(NASHGRID_TESTS)
  # Gymnasium and PettingZoo for the environment's test: pip's copy if installed, else the
  # vendored source of the CI machine (shared/vendor/python beside the checkout).
  set(vendor "")
  foreach(d ${CMAKE_SOURCE_DIR}/../shared/vendor/python ${CMAKE_SOURCE_DIR}/../../shared/vendor/python)
    if(NOT vendor AND EXISTS ${d}/pettingzoo)
      get_filename_component(vendor ${d} ABSOLUTE)
    endif()
  endforeach()
  set(NASHGRID_PYTHON_VENDOR "${vendor}" CACHE PATH "Folder with gymnasium and pettingzoo for the Python tests")
  set(pythonpath ${CMAKE_CURRENT_BINARY_DIR})
  if(NASHGRID_PYTHON_VENDOR)
    list(APPEND pythonpath ${NASHGRID_PYTHON_VENDOR})
  endif()
  list(JOIN pythonpath ":" pythonpath)
  file(GLOB nashgrid_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${nashgrid_py_tests})
    get_filename_component(tname ${t} NAME_WE)
    add_test(NAME python_${tname}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${tname} PROPERTIES TIMEOUT 600
      ENVIRONMENT "NASHGRID_BINARY=$<TARGET_FILE:nashgrid>;NASHGRID_BUILD_TREE=${CMAKE_BINARY_DIR};NASHGRID_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
      ENVIRONMENT_MODIFICATION "PYTHONPATH=path_list_prepend:${pythonpath}")
  endforeach()
  # Compares its numbers with the command's quick reproduction, which that test makes.
  set_tests_properties(python_test_reproduce PROPERTIES DEPENDS reproduce_quick_in_browser)
endif()
