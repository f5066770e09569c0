# The `polycube` command-line tool: a VTK application linking the PolycubeFilters module.
add_executable(polycube
  polycube.cxx
  PolycubeCommandLine.cxx
  PolycubeCommandLine.h
  PolycubeRun.cxx
  PolycubeRun.h
  PolycubeStageOptions.cxx
  PolycubeStageOptions.h)
target_link_libraries(polycube PRIVATE
  Polycube::PolycubeFilters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::IOGeometry
  VTK::IOPLY
  VTK::IOLegacy
  VTK::IOXML
  VTK::IOCore)
vtk_module_autoinit(TARGETS polycube MODULES Polycube::PolycubeFilters VTK::IOGeometry VTK::IOPLY VTK::IOLegacy VTK::IOXML)
install(TARGETS polycube RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
