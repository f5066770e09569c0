# Installs PolycubeFiltersConfig.cmake (+ version file) next to the targets and VTK module
# properties that vtk_module_build writes, so that `find_package(PolycubeFilters)` on an
# installed prefix gives Polycube::PolycubeFilters and Polycube::PolycubeCore with their
# Eigen, Threads and ParaView/VTK dependencies found.
include(CMakePackageConfigHelpers)

set(POLYCUBE_PACKAGE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PolycubeFilters")
# Paths relative to the prefix, made absolute by PACKAGE_INIT at find_package time.
set(POLYCUBE_PLUGIN_FILE
  "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/PolycubePlugin/PolycubePlugin${CMAKE_SHARED_MODULE_SUFFIX}")
set(POLYCUBE_CLI_FILE "${CMAKE_INSTALL_BINDIR}/polycube${CMAKE_EXECUTABLE_SUFFIX}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/PolycubeFiltersConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/PolycubeFiltersConfig.cmake.install"
  INSTALL_DESTINATION "${POLYCUBE_PACKAGE_DESTINATION}"
  PATH_VARS POLYCUBE_PLUGIN_FILE POLYCUBE_PYTHON_DESTINATION POLYCUBE_CLI_FILE)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${POLYCUBE_PACKAGE_DESTINATION}/PolycubeFiltersConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/CMakeFiles/PolycubeFiltersConfig.cmake.install"
  DESTINATION "${POLYCUBE_PACKAGE_DESTINATION}"
  RENAME      PolycubeFiltersConfig.cmake)
install(FILES
  "${CMAKE_BINARY_DIR}/${POLYCUBE_PACKAGE_DESTINATION}/PolycubeFiltersConfigVersion.cmake"
  DESTINATION "${POLYCUBE_PACKAGE_DESTINATION}")
