# Runs rulec on each rule set at build time. The generated sources go to
# ${CMAKE_BINARY_DIR}/generated, never into git. rulec writes a file only when
# its content changed (like TableGen's write-if-changed), so editing a comment
# in a rule file does not rebuild the runtime; a rule error fails the build
# with rulec's file:line:col diagnostic.
set(MESHER_RULE_SETS triangles tetrahedra)
set(gen_dir ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${gen_dir}/rules)

set(gen_sources)
foreach(set ${MESHER_RULE_SETS})
  set(src ${PROJECT_SOURCE_DIR}/rules/${set}.rules)
  set(outs ${gen_dir}/rules/${set}_rules.h ${gen_dir}/rules/${set}_rules.cpp)
  add_custom_command(
    OUTPUT ${gen_dir}/${set}.stamp
    BYPRODUCTS ${outs}
    COMMAND $<TARGET_FILE:rulec> --quiet --emit-cpp ${gen_dir}/rules --name ${set} ${src}
    COMMAND ${CMAKE_COMMAND} -E touch ${gen_dir}/${set}.stamp
    DEPENDS rulec ${src}
    COMMENT "rulec: generating matchers for rules/${set}.rules"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${set}.stamp ${outs})
endforeach()

add_library(mesher_rules_generated STATIC ${gen_sources})
target_include_directories(mesher_rules_generated PUBLIC ${gen_dir} ${PROJECT_SOURCE_DIR}/runtime)
