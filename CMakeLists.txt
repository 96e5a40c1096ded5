cmake_minimum_required(VERSION 3.22)
project(gbc VERSION 0.1.0 DESCRIPTION "Grasping By Components" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GBC_WERROR "Treat compiler warnings in gbc's own code as errors" OFF)
option(GBC_BUILD_TESTS "Build the tests and benchmarks" ON)

# Warnings for gbc's own targets; generated and third-party code is exempt.
add_library(gbc_warnings INTERFACE)
target_compile_options(gbc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local)
if(GBC_WERROR)
  target_compile_options(gbc_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(services)

if(GBC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
