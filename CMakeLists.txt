cmake_minimum_required(VERSION 3.16)
# C is enabled because ParaView's HDF5 configuration compiles a C check.
project(Polycube VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A loadable ParaView plugin needs shared libraries.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(POLYCUBE_CORE_ONLY "Build only the VTK-free core and its unit tests (no ParaView)" OFF)
option(POLYCUBE_SANITIZE "Build the core and its tests with AddressSanitizer and UBSan" OFF)
include(CTest)

include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# Installed libraries and the CLI find the project's libraries relative to themselves, so an
# installed prefix works wherever it is (the plugin and Python module add their own paths).
file(RELATIVE_PATH _polycube_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN" "$ORIGIN/${_polycube_bin_to_lib}")

set(POLYCUBE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

add_subdirectory(Filters/Core)

if(NOT POLYCUBE_CORE_ONLY)
  find_package(ParaView 5.11 REQUIRED)

  # The VTK module (PolycubeFilters) wrapping the core.
  vtk_module_scan(
    MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES   Polycube::PolycubeFilters
    PROVIDES_MODULES  polycube_modules
    ENABLE_TESTS      OFF)
  vtk_module_build(
    MODULES           ${polycube_modules}
    PACKAGE           PolycubeFilters
    INSTALL_EXPORT    PolycubeFilters
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PolycubeFilters"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/polycube"
    VERSION           "${PROJECT_VERSION}")

  # Python wrapping: the module's classes become a Python package `polycube` (pvpython:
  # `from polycube import vtkPolycubeInitialLabeling`), alongside ParaView's `vtkmodules`.
  include(PolycubePython)

  # The ParaView plugin (one XML proxy per filter).
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  polycube_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS           ${polycube_plugins}
    AUTOLOAD          ""
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-plugins")

  add_subdirectory(Apps)

  # `find_package(PolycubeFilters)` for installed and build trees (Polycube::PolycubeFilters).
  include(PolycubePackage)
endif()

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
