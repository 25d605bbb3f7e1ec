mesher_add_stage(geom LIBS Eigen3::Eigen)
# The predicates decide every sign; never compile them with value-changing
# floating-point options (see predicates.h). exact_arith.cpp holds their
# error-free transforms and needs the same guarantees.
foreach(src predicates.cpp exact_arith.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS
      "-fno-fast-math;-ffp-contract=off;-fno-unsafe-math-optimizations;-frounding-math")
  endif()
endforeach()
