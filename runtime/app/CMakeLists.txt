# The mesher program: every .cpp of this folder (options, report, the
# pipelines, progress display) as the library mg_app, which the Python
# module (python/) links too, and main.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_srcs ${CMAKE_CURRENT_SOURCE_DIR}/mesher_main.cpp)
add_library(mg_app STATIC ${app_srcs})
target_include_directories(mg_app PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(mg_app PUBLIC meshcore)
target_compile_definitions(mg_app PUBLIC MESHER_VERSION="${PROJECT_VERSION}")
add_executable(mesher mesher_main.cpp)
target_link_libraries(mesher PRIVATE mg_app)
