# Python wrapping of the PolycubeFilters VTK module with the wrappers of ParaView's VTK SDK.
#
# Result, in the build tree and under the install prefix alike:
#   ${POLYCUBE_PYTHON_DESTINATION}/polycube/__init__.py          (re-exports the classes)
#   ${POLYCUBE_PYTHON_DESTINATION}/polycube/colors.py            (label colours for ParaView)
#   ${POLYCUBE_PYTHON_DESTINATION}/polycube/PolycubeFilters*.so   (the wrapped VTK module)
# so that with that folder on PYTHONPATH, pvpython (or Debian's python3 with python3-paraview)
# can `from polycube import vtkPolycubeInitialLabeling` and use it as any VTK class.
# POLYCUBE_PYTHON_DESTINATION (relative to the build dir / prefix) is set for the tests and the
# package configuration.

# pvpython is Debian's Python 3; the wrapped module must be built for that interpreter.
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
vtk_module_python_default_destination(POLYCUBE_PYTHON_DESTINATION)

vtk_module_wrap_python(
  MODULES             ${polycube_modules}
  TARGET              Polycube::PolycubePython
  WRAPPED_MODULES     polycube_python_modules
  PYTHON_PACKAGE      "polycube"
  MODULE_DESTINATION  "${POLYCUBE_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PolycubeFilters"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)
if(NOT polycube_python_modules)
  message(FATAL_ERROR "vtk_module_wrap_python wrapped none of: ${polycube_modules}")
endif()

# The package's pure-Python files (__init__.py, colors.py), copied next to the wrapped module in
# the build tree and installed with it.
file(GLOB _polycube_python_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/python/polycube/*.py")
foreach(_file IN LISTS _polycube_python_files)
  get_filename_component(_name "${_file}" NAME)
  configure_file("${_file}" "${CMAKE_BINARY_DIR}/${POLYCUBE_PYTHON_DESTINATION}/polycube/${_name}" COPYONLY)
endforeach()
install(FILES ${_polycube_python_files}
  DESTINATION "${POLYCUBE_PYTHON_DESTINATION}/polycube"
  COMPONENT python)
