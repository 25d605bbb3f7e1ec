# The mesher library: one folder per pipeline stage (see docs/ARCHITECTURE.md),
# each its own library mg_<folder> declared in the folder's CMakeLists.txt.
# meshcore is all of them; app/ holds the programs.
include(${PROJECT_SOURCE_DIR}/cmake/Stage.cmake)

file(GLOB stage_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${stage_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir MATCHES "/app$")
    add_subdirectory(${dir})
  endif()
endforeach()

get_property(stages GLOBAL PROPERTY MESHER_STAGES)
add_library(meshcore INTERFACE)
target_link_libraries(meshcore INTERFACE ${stages})

add_subdirectory(app)
