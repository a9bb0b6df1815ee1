# The `skydome` command: one file per subcommand, each a thin layer over the library.
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(skydome_cli ${app_sources})
set_target_properties(skydome_cli PROPERTIES OUTPUT_NAME skydome)
target_link_libraries(skydome_cli PRIVATE skydome::skydome CLI11::CLI11 nlohmann_json::nlohmann_json glog::glog)
install(TARGETS skydome_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
