# install(EXPORT) with a package config, so a downstream project can `find_package(tptdg)`.
include(CMakePackageConfigHelpers)
install(TARGETS tptdg_solver tptdg_render EXPORT tptdgTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/include/ ${PROJECT_SOURCE_DIR}/renderer/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tptdg/templates)
install(EXPORT tptdgTargets NAMESPACE tptdg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tptdg)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tptdgConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tptdgConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tptdg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tptdgConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tptdgConfig.cmake ${PROJECT_BINARY_DIR}/tptdgConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tptdg)
