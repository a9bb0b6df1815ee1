skydome_add_module(lidar)
# PCL and CGAL stay PRIVATE: no public header of lidar/ includes them, so consumers need neither.
target_link_libraries(skydome_lidar
  PUBLIC skydome_core
  PRIVATE embree ${PCL_LIBRARIES} CGAL::CGAL PkgConfig::CITYGML TBB::tbb spdlog::spdlog)
target_include_directories(skydome_lidar SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(skydome_lidar PRIVATE ${PCL_DEFINITIONS})
