# `cmake --install` gives a relocatable package: find_package(skydome) then link skydome::skydome.
include(CMakePackageConfigHelpers)
get_property(SKYDOME_EXPORTED_TARGETS GLOBAL PROPERTY SKYDOME_EXPORTED_TARGETS)
set(SKYDOME_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/skydome")

install(TARGETS ${SKYDOME_EXPORTED_TARGETS} EXPORT skydomeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT skydomeTargets NAMESPACE skydome:: DESTINATION ${SKYDOME_CMAKE_DIR})

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/skydomeConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/skydomeConfig.cmake" INSTALL_DESTINATION ${SKYDOME_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/skydomeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/skydomeConfig.cmake"
              "${PROJECT_BINARY_DIR}/skydomeConfigVersion.cmake"
        DESTINATION ${SKYDOME_CMAKE_DIR})
