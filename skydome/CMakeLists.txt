# The folder is skydome/, the target skydome::sky (skydome::skydome is the umbrella); headers
# live in skydome/include/skydome/sky/.
skydome_add_module(sky)
if(TARGET skydome_sky)
  target_link_libraries(skydome_sky PUBLIC skydome_core PRIVATE OpenEXR::OpenEXR Ceres::ceres TBB::tbb)
endif()
