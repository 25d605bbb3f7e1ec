# rulec: the rule compiler. A front end (Flex/Bison -> records), the checker,
# and one emitter per output (see docs/ARCHITECTURE.md).
add_library(rulec_front STATIC
  diagnostics.cpp
  ast.cpp
  driver.cpp
  builder.cpp
  checker.cpp
  geometry.cpp
  region.cpp
  region_checker.cpp
  match_plan.cpp
  emit_common.cpp
  emit_tables.cpp
  emit_matchers.cpp)
target_include_directories(rulec_front PUBLIC ${PROJECT_SOURCE_DIR})
mesher_add_grammar(rulec_front rule)
target_link_libraries(rulec_front PUBLIC mg_rules Eigen3::Eigen)

add_executable(rulec main.cpp)
target_link_libraries(rulec PRIVATE rulec_front)
target_compile_definitions(rulec PRIVATE MESHER_VERSION="${PROJECT_VERSION}")
