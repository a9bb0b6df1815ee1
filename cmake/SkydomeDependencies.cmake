# Every third-party library, found once. Public headers expose only Eigen, so the installed package
# config re-finds only Eigen (see skydomeConfig.cmake.in); the rest is linked PRIVATE.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(OpenEXR 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Ceres REQUIRED)

# GeographicLib ships only a find module, under its own share folder.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
if(NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${GeographicLib_LIBRARIES}")
endif()

# PCL's config pulls VTK, whose config wants MPI's C bindings found first.
find_package(MPI COMPONENTS C)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search features)
find_package(CGAL REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CITYGML REQUIRED IMPORTED_TARGET citygml)

if(SKYDOME_BUILD_APPS)
  find_package(CLI11 REQUIRED)
endif()
if(SKYDOME_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SKYDOME_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
