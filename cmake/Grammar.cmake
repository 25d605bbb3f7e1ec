# mesher_add_grammar(TARGET NAME)
# Runs Bison on grammar/NAME_parser.y and Flex on grammar/NAME_lexer.l and adds
# the generated C++ to TARGET. The generated headers land in
# ${CMAKE_BINARY_DIR}/grammar/NAME, which is put on TARGET's include path.
function(mesher_add_grammar TARGET NAME)
  set(out ${CMAKE_BINARY_DIR}/grammar/${NAME})
  file(MAKE_DIRECTORY ${out})
  bison_target(${NAME}_parser ${PROJECT_SOURCE_DIR}/grammar/${NAME}_parser.y
               ${out}/${NAME}_parser.cpp
               DEFINES_FILE ${out}/${NAME}_parser.hpp
               COMPILE_FLAGS "-Wall -Wcounterexamples")
  flex_target(${NAME}_lexer ${PROJECT_SOURCE_DIR}/grammar/${NAME}_lexer.l
              ${out}/${NAME}_lexer.cpp)
  add_flex_bison_dependency(${NAME}_lexer ${NAME}_parser)
  target_sources(${TARGET} PRIVATE ${BISON_${NAME}_parser_OUTPUTS} ${FLEX_${NAME}_lexer_OUTPUTS})
  target_include_directories(${TARGET} PUBLIC ${out})
  # Flex output is not warning-clean C++.
  set_source_files_properties(${FLEX_${NAME}_lexer_OUTPUTS} PROPERTIES COMPILE_OPTIONS "-Wno-sign-compare;-Wno-unused-function;-Wno-register")
endfunction()
