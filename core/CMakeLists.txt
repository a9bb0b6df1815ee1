skydome_add_module(core)
target_link_libraries(skydome_core
  PUBLIC Eigen3::Eigen
  PRIVATE ${OpenCV_LIBS} OpenEXR::OpenEXR GeographicLib::GeographicLib
          nlohmann_json::nlohmann_json spdlog::spdlog TBB::tbb)
