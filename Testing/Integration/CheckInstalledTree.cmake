# Checks an installed Polycube prefix (cmake -P): the files are there and the installed CLI,
# Python package and plugin work from the prefix alone (run paths, package layout).
#   -DPREFIX= -DLIBDIR= -DBINDIR= -DINCLUDEDIR= -DPYTHON_DESTINATION= -DPVPYTHON= -DDATA= -DOUT=
foreach(path IN ITEMS
    "${LIBDIR}/libPolycubeFilters.so"
    "${LIBDIR}/libPolycubeCore.so"
    "${LIBDIR}/paraview-plugins/PolycubePlugin/PolycubePlugin.so"
    "${BINDIR}/polycube"
    "${INCLUDEDIR}/polycube/vtkPolycubeInitialLabeling.h"
    "${INCLUDEDIR}/polycube/TriangleMesh.h"
    "${INCLUDEDIR}/polycube/PolycubeFiltersModule.h"
    "${LIBDIR}/cmake/PolycubeFilters/PolycubeFiltersConfig.cmake"
    "${LIBDIR}/cmake/PolycubeFilters/PolycubeFiltersConfigVersion.cmake"
    "${LIBDIR}/cmake/PolycubeFilters/PolycubeFilters-targets.cmake"
    "${LIBDIR}/cmake/PolycubeFilters/PolycubeFilters-vtk-module-properties.cmake"
    "${PYTHON_DESTINATION}/polycube/__init__.py")
  if(NOT EXISTS "${PREFIX}/${path}")
    message(FATAL_ERROR "FAILED: not installed: ${PREFIX}/${path}")
  endif()
endforeach()
file(GLOB wrapped "${PREFIX}/${PYTHON_DESTINATION}/polycube/PolycubeFilters*.so")
if(NOT wrapped)
  message(FATAL_ERROR "FAILED: no wrapped module in ${PREFIX}/${PYTHON_DESTINATION}/polycube")
endif()

# The installed CLI labels a model.
execute_process(
  COMMAND "${PREFIX}/${BINDIR}/polycube" label "${DATA}/fandisk.obj" -o "${OUT}/installed_cli.vtp"
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output TIMEOUT 60)
if(NOT status EQUAL 0 OR NOT EXISTS "${OUT}/installed_cli.vtp")
  message(FATAL_ERROR "FAILED: installed polycube label: ${status}\n${output}")
endif()

# pvpython finds the installed Python package and loads the installed plugin.
file(WRITE "${OUT}/check_installed.py" "
import sys
import polycube
from paraview.simple import LoadPlugin
assert polycube.__file__.startswith('${PREFIX}/'), polycube.__file__
assert polycube.vtkPolycubeInitialLabeling().GetClassName() == 'vtkPolycubeInitialLabeling'
LoadPlugin('${PREFIX}/${LIBDIR}/paraview-plugins/PolycubePlugin/PolycubePlugin.so', remote=False, ns=globals())
assert 'PolycubeCornerClassifier' in globals()
print('installed python package and plugin ok')
")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${PREFIX}/${PYTHON_DESTINATION}"
    "${PVPYTHON}" --force-offscreen-rendering "${OUT}/check_installed.py"
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output TIMEOUT 60)
if(NOT status EQUAL 0 OR NOT output MATCHES "installed python package and plugin ok")
  message(FATAL_ERROR "FAILED: installed Python package or plugin: ${status}\n${output}")
endif()
message(STATUS "installed tree under ${PREFIX} ok")
