# The mesher program: every .cpp of this folder (options, report, the
# pipelines, progress display, main).
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mesher ${app_srcs})
target_include_directories(mesher PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(mesher PRIVATE meshcore)
target_compile_definitions(mesher PRIVATE MESHER_VERSION="${PROJECT_VERSION}")
