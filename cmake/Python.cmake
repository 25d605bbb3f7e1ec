# Finds the system python3 and pybind11 for the Python module; sets
# MESHER_PYTHON_FOUND and, if found, position-independent code for all
# targets. The system interpreter (/usr/bin/python3, whose numpy and meshio
# come from Debian) unless -DPython3_EXECUTABLE says otherwise.
set(MESHER_PYTHON_FOUND OFF)
if(MESHER_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(MESHER_PYTHON_FOUND ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "Python module: pybind11 ${pybind11_VERSION}, ${Python3_EXECUTABLE} ${Python3_VERSION}")
  else()
    message(STATUS "Python module: not built (pybind11 or the Python ${Python3_VERSION} headers not found; "
                   "scripts/deps.sh installs them); its tests skip")
  endif()
endif()
