# libFuzzer targets for every parser (issue 9, "Parsers under fuzzing").
# Configure with clang: -DCMAKE_CXX_COMPILER=clang++ -DMESHER_FUZZ=ON; the
# whole build then carries ASan+UBSan coverage instrumentation, and each
# target links only the library of the parser it exercises. Seed corpora are
# the shipped files (see scripts/robustness.sh, which runs the targets).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MESHER_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# Instrument the libraries too, not only the harnesses, so that coverage
# guides the fuzzer inside the parsers. -fsanitize=fuzzer-no-link for the
# libraries; the harness executables get the libFuzzer main.
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
foreach(lib mg_csg mg_geom mg_geom2d mg_io mg_mesh mg_rules rulec_front)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE ${fuzz_flags} -fsanitize=fuzzer-no-link)
    # Whatever else links them (rulec at build time, mesher) needs the
    # sanitizer runtimes; the coverage hooks have defaults there.
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

function(mesher_add_fuzzer NAME)
  add_executable(${NAME} ${NAME}.cpp)
  target_compile_options(${NAME} PRIVATE ${fuzz_flags} -fsanitize=fuzzer)
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${NAME} PRIVATE ${ARGN})
endfunction()

mesher_add_fuzzer(fuzz_rules rulec_front)
mesher_add_fuzzer(fuzz_csg mg_csg)
mesher_add_fuzzer(fuzz_in2d mg_geom2d)
mesher_add_fuzzer(fuzz_mesh_readers mg_io)

# The mesh readers' seeds are generated, not committed.
add_executable(make_mesh_seeds make_mesh_seeds.cpp)
target_link_libraries(make_mesh_seeds PRIVATE mg_io)
