# LabelSurface: a stand-alone application built against an installed Polycube.
#
#   cmake -S Examples/LabelSurface -B build-example -DCMAKE_PREFIX_PATH=<polycube prefix>
#   cmake --build build-example
#   build-example/LabelSurface Data/fandisk.obj fandisk_labeled.vtp
cmake_minimum_required(VERSION 3.16)
# C is enabled because ParaView's HDF5 configuration compiles a C check.
project(LabelSurface LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# ParaView provides the VTK the filters were built against; PolycubeFilters finds it too, but an
# application using other VTK modules names them here.
find_package(ParaView 5.11 REQUIRED)
find_package(PolycubeFilters REQUIRED)

add_executable(LabelSurface LabelSurface.cxx)
target_link_libraries(LabelSurface PRIVATE
  Polycube::PolycubeFilters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOGeometry
  VTK::IOXML)
# Registers the object factories of the modules used (VTK's usual step for applications).
vtk_module_autoinit(TARGETS LabelSurface MODULES Polycube::PolycubeFilters VTK::IOGeometry VTK::IOXML)
