# `cmake --install build --prefix DIR` installs what running oobleck and
# building a plugin out of tree need:
#   bin/oobleck                              the command line (modules built in)
#   lib/liboobleck_*.so                      the framework's layers
#   lib/oobleck/plugins/*.so                 the shipped friction plugins
#   include/oobleck/framework/...            the framework's headers
#   lib/cmake/oobleck/oobleckConfig.cmake    find_package(oobleck) -> oobleck::framework
#   share/oobleck/tools, scenarios           the Python tools and the shipped scenarios
# `cpack -G DEB` (in the build folder) packs the same tree as a Debian package;
# configure with -DOOBLECK_NATIVE=OFF for a package that runs on other CPUs.
include(CMakePackageConfigHelpers)

set_target_properties(oobleck_options PROPERTIES EXPORT_NAME options)
install(TARGETS oobleck_options oobleck_core oobleck_io oobleck_bodies oobleck_fluid oobleck_contacts oobleck_sim
                oobleck_framework
        EXPORT oobleckTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS oobleck RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS cundall_strack rolling_friction LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/oobleck/plugins)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/oobleck/framework
        FILES_MATCHING PATTERN "*.hpp" PATTERN "app" EXCLUDE)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/sweep ${PROJECT_SOURCE_DIR}/tools/rheology
                 ${PROJECT_SOURCE_DIR}/tools/compare ${PROJECT_SOURCE_DIR}/tools/plot_run
                 ${PROJECT_SOURCE_DIR}/tools/speed_accuracy
        DESTINATION ${CMAKE_INSTALL_DATADIR}/oobleck/tools)
install(FILES ${PROJECT_SOURCE_DIR}/tools/oobleck_runs.py ${PROJECT_SOURCE_DIR}/tools/oobleck_campaign.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/oobleck/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/oobleck/scenarios)

install(EXPORT oobleckTargets NAMESPACE oobleck:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oobleck)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/oobleckConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/oobleckConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oobleck)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/oobleckConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/oobleckConfig.cmake ${PROJECT_BINARY_DIR}/oobleckConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oobleck)

set(CPACK_PACKAGE_NAME oobleck)
set(CPACK_PACKAGE_CONTACT "oobleck maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Resolved simulations of dense shear-thickening suspensions")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the Debian libraries it links, found by dpkg-shlibdeps
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
