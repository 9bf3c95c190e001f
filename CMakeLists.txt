# silo: an in-situ visualization laboratory for granular silo flow.
# Layers (arrows point one way): app -> render -> analysis -> sim.
cmake_minimum_required(VERSION 3.25)
project(silo VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SILO_TSAN "Build with ThreadSanitizer (for the pipeline tests)" OFF)
option(SILO_NATIVE "Tune for the build machine (-march=native)" OFF)
option(SILO_BUILD_TESTS "Build the GoogleTest suites" ON)
set(SILO_LAYERS "analysis;render;app" CACHE STRING "Layers above sim/ to build (development aid)")

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()
if(SILO_NATIVE)
  add_compile_options(-march=native)
endif()
if(SILO_TSAN)
  add_compile_options(-fsanitize=thread -g -O1)
  add_link_options(-fsanitize=thread)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_subdirectory(sim)
foreach(layer ${SILO_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# Install rules and the .deb (docs/packaging.md): only with the silo executable.
if(TARGET silo)
  include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)
  include(${PROJECT_SOURCE_DIR}/cmake/package_deb.cmake)
endif()

if(SILO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
