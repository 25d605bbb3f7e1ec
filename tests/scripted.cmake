# Script-driven tests (included from tests/CMakeLists.txt).

# The 3D benchmark harness's own checks (bench/compare_peers_3d.py
# --self-test: its quality code, .geo reader, .smesh writer, the join's
# markdown reader and combining rules, and that bench/'s Python modules
# import each other without a cycle); seconds, no meshing. Skipped (77)
# without numpy.
find_program(MESHER_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MESHER_PYTHON3)
  add_test(NAME bench.compare_peers_3d.self_test
           COMMAND ${MESHER_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/compare_peers_3d.py --self-test)
  set_tests_properties(bench.compare_peers_3d.self_test PROPERTIES LABELS fast SKIP_RETURN_CODE 77
                       TIMEOUT 120)
endif()

# The random CSG sweep's table and goal lines on made-up rows
# (bench/random_csg_sweep.py --self-test); no meshing.
if(MESHER_PYTHON3)
  add_test(NAME bench.random_csg_sweep.self_test
           COMMAND ${MESHER_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/random_csg_sweep.py --self-test)
  set_tests_properties(bench.random_csg_sweep.self_test PROPERTIES LABELS fast TIMEOUT 60)
endif()
