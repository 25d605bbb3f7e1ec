# One GoogleTest executable per folder: tests/FOLDER/*.cpp -> test_FOLDER.
# It links mg_FOLDER when runtime/FOLDER is a stage (so it builds only that
# stage and its dependencies), else all of meshcore.
# Tests whose name contains "Slow" get the ctest label "slow" (skip them with
# `ctest -LE slow`); all others get "fast".
find_package(GTest REQUIRED)
include(GoogleTest)

# Extra libraries of a test folder beyond its stage.
set(TEST_LIBS_rules mesher_rules_generated rulec_front)
set(TEST_LIBS_front2d mg_geom2d)  # the .in2d sweep meshes real geometries
set(TEST_LIBS_curve mg_front3d)  # the curving tests mesh real geometries
set(TEST_DEPS_rules rulec)
set(TEST_DEPS_app mesher)
set(TEST_DEPS_hostile rulec mesher)
include(${CMAKE_CURRENT_SOURCE_DIR}/random_csg/random_csg.cmake)
set(TEST_LIBS_random_csg random_csg_gen)
set(TEST_DEPS_random_csg mesher)

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_executable(test_${name} ${srcs})
  if(TARGET mg_${name})
    set(lib mg_${name})
  else()
    set(lib meshcore)
  endif()
  target_link_libraries(test_${name} PRIVATE ${lib} ${TEST_LIBS_${name}} GTest::gtest GTest::gtest_main)
  if(DEFINED TEST_DEPS_${name})
    add_dependencies(test_${name} ${TEST_DEPS_${name}})
  endif()
  target_compile_definitions(test_${name} PRIVATE
    MESHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MESHER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(test_${name} TEST_FILTER "-*Slow*"
    PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(test_${name} TEST_FILTER "*Slow*"
    PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
endforeach()

# Extra test registrations (script-driven tests) live beside this file.
include(${CMAKE_CURRENT_SOURCE_DIR}/scripted.cmake OPTIONAL)
