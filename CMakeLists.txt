cmake_minimum_required(VERSION 3.22)
project(mesher VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# No -ffast-math anywhere; contraction off so that generated matchers and the
# interpreter round identically (the property test compares them bit for bit)
# and the predicates' error bounds hold.
add_compile_options(-Wall -Wextra -ffp-contract=off)
# GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

option(MESHER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MESHER_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MESHER_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(MESHER_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)
if(MESHER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (python/, issue 21): built when pybind11 (Debian's
# pybind11-dev) and the Python headers are there, else skipped with its tests,
# so the C++ build never depends on them. Its static libraries must then be
# position-independent to go into the shared module.
option(MESHER_PYTHON "Build the Python module (needs pybind11)" ON)
include(cmake/Python.cmake)

find_package(BISON 3.6 REQUIRED)
find_package(FLEX 2.6 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(cmake/Grammar.cmake)
include(cmake/Stage.cmake)

add_subdirectory(runtime)
if(EXISTS ${PROJECT_SOURCE_DIR}/rulec/main.cpp)
  add_subdirectory(rulec)
  add_subdirectory(generated)
  target_link_libraries(meshcore INTERFACE mesher_rules_generated)
endif()

if(MESHER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(python)
if(MESHER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MESHER_FUZZ)
  add_subdirectory(fuzz)
endif()
