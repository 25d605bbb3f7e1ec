add_executable(mesher mesher_main.cpp options.cpp report.cpp plane_pipeline.cpp csg_pipeline.cpp)
target_include_directories(mesher PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(mesher PRIVATE meshcore)
target_compile_definitions(mesher PRIVATE MESHER_VERSION="${PROJECT_VERSION}")
