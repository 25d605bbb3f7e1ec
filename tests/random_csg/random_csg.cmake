# The random CSG suite's generator and reference (tests/random_csg/gen/) as
# a library shared by test_random_csg and the random_csg program (used by
# bench/random_csg_sweep.py and for reproducing a model by its seed).
add_library(random_csg_gen STATIC
  ${CMAKE_CURRENT_LIST_DIR}/gen/random_csg.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gen/csg_volume.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gen/mesh_verify.cpp)
target_include_directories(random_csg_gen PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(random_csg_gen PUBLIC meshcore)
add_executable(random_csg ${CMAKE_CURRENT_LIST_DIR}/tool/random_csg_main.cpp)
target_link_libraries(random_csg PRIVATE random_csg_gen)
