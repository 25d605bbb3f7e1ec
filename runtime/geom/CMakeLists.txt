mesher_add_stage(geom LIBS Eigen3::Eigen)
# The predicates decide every sign; never compile them with value-changing
# floating-point options (see predicates.h).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/predicates.cpp)
  set_source_files_properties(predicates.cpp PROPERTIES COMPILE_OPTIONS
    "-fno-fast-math;-ffp-contract=off;-fno-unsafe-math-optimizations;-frounding-math")
endif()
