# The Python module `mesher` (issue 21; python/README.md): the native half
# _mesher (pybind11, linked to mg_app, the program's pipelines) and the
# Python half mesher/*.py, laid out in build/python/mesher so that
# PYTHONPATH=build/python imports it, and installed by cmake --install
# (component python) into MESHER_PYTHON_INSTALL_DIR under the prefix.
set(MESHER_PY_DIR ${PROJECT_BINARY_DIR}/python)
set(py_files __init__.py csg.py dolfinx_io.py)

if(MESHER_PYTHON_FOUND)
  pybind11_add_module(_mesher MODULE src/module.cpp src/mesh_object.cpp)
  target_link_libraries(_mesher PRIVATE mg_app)
  set_target_properties(_mesher PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MESHER_PY_DIR}/mesher)
  set(copied)
  foreach(f ${py_files})
    add_custom_command(OUTPUT ${MESHER_PY_DIR}/mesher/${f}
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/mesher/${f}
                               ${MESHER_PY_DIR}/mesher/${f}
                       DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesher/${f})
    list(APPEND copied ${MESHER_PY_DIR}/mesher/${f})
  endforeach()
  add_custom_target(mesher_python ALL DEPENDS ${copied})
  add_dependencies(_mesher mesher_python)

  # Debian's python3 reads /usr/lib/python3/dist-packages and
  # /usr/local/lib/python3.X/dist-packages; others their site-packages.
  if(Python3_EXECUTABLE STREQUAL "/usr/bin/python3" AND EXISTS /usr/lib/python3/dist-packages)
    if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
      set(py_dest lib/python3/dist-packages)
    else()
      set(py_dest lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
    endif()
  else()
    set(py_dest lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
  set(MESHER_PYTHON_INSTALL_DIR ${py_dest} CACHE STRING "Where cmake --install puts the mesher package (under the prefix)")
  install(TARGETS _mesher LIBRARY DESTINATION ${MESHER_PYTHON_INSTALL_DIR}/mesher COMPONENT python)
  foreach(f ${py_files})
    install(FILES mesher/${f} DESTINATION ${MESHER_PYTHON_INSTALL_DIR}/mesher COMPONENT python)
  endforeach()
endif()

if(MESHER_BUILD_TESTS)
  # One ctest test per pytest file; skipped (77) when the module was not
  # built or pytest/numpy are missing (tests/run_pytest.py says which).
  file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${py_tests})
    get_filename_component(n ${t} NAME_WE)
    if(MESHER_PYTHON_FOUND)
      add_test(NAME python.${n}
               COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py ${t})
      set_tests_properties(python.${n} PROPERTIES
        LABELS fast SKIP_RETURN_CODE 77 TIMEOUT 600
        ENVIRONMENT "PYTHONPATH=${MESHER_PY_DIR};MESHER_BIN=$<TARGET_FILE:mesher>;MESHER_SOURCE_DIR=${PROJECT_SOURCE_DIR};MESHER_BINARY_DIR=${PROJECT_BINARY_DIR};MESHER_PYTHON_INSTALL_DIR=${MESHER_PYTHON_INSTALL_DIR}")
    else()
      add_test(NAME python.${n}
               COMMAND sh -c "echo 'pybind11 or the Python headers not found at configure time: the mesher module is not built (scripts/deps.sh installs them)'; exit 77")
      set_tests_properties(python.${n} PROPERTIES LABELS fast SKIP_RETURN_CODE 77)
    endif()
  endforeach()
endif()
