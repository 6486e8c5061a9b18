cmake_minimum_required(VERSION 3.20)
project(sloshkit VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SloshkitWarnings)
include(SloshkitDependencies)

enable_testing()

# Data flows mesher -> vof_solver <-> coupling -> identify; the slosh command sits on top. The
# table reader (numeric CSV with units) sits below them all.
add_subdirectory(table)
add_subdirectory(mesher)
add_subdirectory(vof_solver)
add_subdirectory(coupling)
add_subdirectory(identify)
add_subdirectory(sizing)
add_subdirectory(cli)
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(fuzz)
