# Python wrapping of the PolycubeFilters VTK module with the wrappers of ParaView's VTK SDK.
#
# Result, in the build tree and under the install prefix alike:
#   ${POLYCUBE_PYTHON_DESTINATION}/polycube/__init__.py          (re-exports the classes)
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

# The package's __init__.py, copied next to the wrapped module in the build tree.
set(_polycube_python_init "${CMAKE_CURRENT_LIST_DIR}/python/polycube/__init__.py")
configure_file("${_polycube_python_init}"
  "${CMAKE_BINARY_DIR}/${POLYCUBE_PYTHON_DESTINATION}/polycube/__init__.py" COPYONLY)
install(FILES "${_polycube_python_init}"
  DESTINATION "${POLYCUBE_PYTHON_DESTINATION}/polycube"
  COMPONENT python)
