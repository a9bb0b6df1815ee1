cmake_minimum_required(VERSION 3.25)
# C is needed besides C++: PCL's config pulls VTK, whose MPI lookup needs a C compiler.
project(skydome VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SKYDOME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKYDOME_BUILD_BENCH "Build the benchmarks" ON)
option(SKYDOME_BUILD_APPS "Build the skydome command" ON)
set(SKYDOME_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the real test data (../shared/data)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(SkydomeDependencies)
include(SkydomeModule)

# Build-tree layout that lets the apps and tests find the libraries without installing.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Lower layers first: an arrow only ever points down (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(lidar)
add_subdirectory(segmentation)
add_subdirectory(skydome)
add_subdirectory(fusion)
add_subdirectory(simulation)

# The umbrella: everything a library user needs, one name.
add_library(skydome_umbrella INTERFACE)
add_library(skydome::skydome ALIAS skydome_umbrella)
set_target_properties(skydome_umbrella PROPERTIES EXPORT_NAME skydome)
get_property(skydome_module_targets GLOBAL PROPERTY SKYDOME_MODULE_TARGETS)
target_link_libraries(skydome_umbrella INTERFACE ${skydome_module_targets})
set_property(GLOBAL APPEND PROPERTY SKYDOME_EXPORTED_TARGETS skydome_umbrella)

if(SKYDOME_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SKYDOME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKYDOME_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(SkydomeInstall)
