# The installed package: every library whose headers are installed (tptdg::base, tptdg::solver,
# tptdg::team,
# tptdg::render, tptdg::report, tptdg::figures), the tool, its data, a CMake package config for
# `find_package(tptdg)` and tptdg.pc for pkg-config (Make, Meson). Test helpers stay in the tree.
include(CMakePackageConfigHelpers)
install(TARGETS tptdg_base tptdg_solver tptdg_team tptdg_render tptdg_report tptdg_figures EXPORT tptdgTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/base/include/ ${PROJECT_SOURCE_DIR}/src/include/
                  ${PROJECT_SOURCE_DIR}/src/team/include/
                  ${PROJECT_SOURCE_DIR}/renderer/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The figure builders' headers, but not content_hash.hpp (used inside the library only).
file(GLOB tptdg_figure_headers ${PROJECT_SOURCE_DIR}/src/figures/*.hpp)
list(REMOVE_ITEM tptdg_figure_headers ${PROJECT_SOURCE_DIR}/src/figures/content_hash.hpp)
install(FILES ${tptdg_figure_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tptdg/figures)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tptdg/templates)

install(EXPORT tptdgTargets NAMESPACE tptdg:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tptdg)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tptdgConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tptdgConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tptdg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tptdgConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tptdgConfig.cmake ${PROJECT_BINARY_DIR}/tptdgConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tptdg)

# tptdg.pc finds its prefix from its own place (${pcfiledir}), so `cmake --install --prefix` works.
file(RELATIVE_PATH tptdg_pc_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(${PROJECT_SOURCE_DIR}/cmake/tptdg.pc.in ${PROJECT_BINARY_DIR}/tptdg.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/tptdg.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
