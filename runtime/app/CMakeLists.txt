add_executable(mesher mesher_main.cpp)
target_link_libraries(mesher PRIVATE meshcore)
target_compile_definitions(mesher PRIVATE MESHER_VERSION="${PROJECT_VERSION}")
