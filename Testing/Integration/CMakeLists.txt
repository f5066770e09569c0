# Integration tests: the suite as users meet it -- wrapped Python module, installed CMake
# package with an external application, client-server, the ParaView GUI, the state file and the
# GUI display defaults. Each test is bounded in time and fails when the thing does not work.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PARAVIEW_GUI_EXECUTABLE paraview)
find_program(PVSERVER_EXECUTABLE pvserver)
find_program(XVFB_RUN_EXECUTABLE xvfb-run)

set(polycube_plugin "$<TARGET_FILE:PolycubePlugin>")
set(polycube_python_path "${CMAKE_BINARY_DIR}/${POLYCUBE_PYTHON_DESTINATION}")
set(polycube_integration_out "${CMAKE_CURRENT_BINARY_DIR}")
set(polycube_fail_regex "Traceback;FAILED;Segmentation fault")

# 1. The wrapped Python module. Its script lives with the other pvpython tests, whose folder
# registers every Test*.py as Python.<name> with the plugin arguments but no PYTHONPATH; ctest
# reads this folder after Testing/Python, so this include file can add the variable to that
# test. (CMake 3.25 cannot set properties of another folder's tests at configure time.)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/PythonPathForWrappedTests.cmake"
  CONTENT "foreach(_test IN ITEMS Python.TestWrappedModule Python.TestPluginDefaults)
  set_tests_properties(\${_test} PROPERTIES ENVIRONMENT \"PYTHONPATH=${polycube_python_path}\")
endforeach()
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_BINARY_DIR}/PythonPathForWrappedTests.cmake")

# 2. The installed tree: install into the build dir, then check it and build an application
# against it.
set(polycube_install_prefix "${CMAKE_BINARY_DIR}/install")
add_test(NAME Integration.Install
  COMMAND ${CMAKE_COMMAND} -E env DESTDIR=
    ${CMAKE_COMMAND} --install "${CMAKE_BINARY_DIR}" --prefix "${polycube_install_prefix}")
set_tests_properties(Integration.Install PROPERTIES
  FIXTURES_SETUP polycube_installed LABELS integration TIMEOUT 120)

add_test(NAME Integration.InstalledTree
  COMMAND ${CMAKE_COMMAND}
    -DPREFIX=${polycube_install_prefix}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
    -DPYTHON_DESTINATION=${POLYCUBE_PYTHON_DESTINATION}
    -DPVPYTHON=${PVPYTHON_EXECUTABLE}
    -DDATA=${POLYCUBE_DATA_DIR}
    -DOUT=${polycube_integration_out}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckInstalledTree.cmake")
set_tests_properties(Integration.InstalledTree PROPERTIES
  FIXTURES_REQUIRED polycube_installed LABELS integration TIMEOUT 120)

# The example application, configured and built by ctest against the installed prefix only
# (the build tree is not on CMAKE_PREFIX_PATH), then run on fandisk.
add_test(NAME Integration.ExampleLabelSurface
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test "${PROJECT_SOURCE_DIR}/Examples/LabelSurface"
                     "${CMAKE_CURRENT_BINARY_DIR}/LabelSurface"
    --build-generator "${CMAKE_GENERATOR}"
    --build-noclean
    --build-options
      "-DCMAKE_PREFIX_PATH=${polycube_install_prefix}"
      "-DCMAKE_BUILD_TYPE=Release"
    --test-command LabelSurface "${POLYCUBE_DATA_DIR}/fandisk.obj"
      "${polycube_integration_out}/LabelSurface_fandisk.vtp")
set_tests_properties(Integration.ExampleLabelSurface PROPERTIES
  FIXTURES_REQUIRED polycube_installed LABELS integration TIMEOUT 300
  PASS_REGULAR_EXPRESSION "triangles 12946")

# 3. Client-server: pvserver on a free localhost port, the plugin loaded on the server.
if(PVSERVER_EXECUTABLE)
  add_test(NAME Integration.ClientServer
    COMMAND ${PVPYTHON_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.py"
      --pvserver "${PVSERVER_EXECUTABLE}"
      --plugin "${polycube_plugin}"
      --data "${POLYCUBE_DATA_DIR}"
      --output "${polycube_integration_out}")
  set_tests_properties(Integration.ClientServer PROPERTIES
    LABELS integration TIMEOUT 120 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}")
endif()

# 4. The ParaView GUI under a virtual X server: loads the plugin, applies the pipeline, saves a
# screenshot and exits; the driver checks the picture.
if(PARAVIEW_GUI_EXECUTABLE AND XVFB_RUN_EXECUTABLE)
  add_test(NAME Integration.GUIScreenshot
    COMMAND ${PVPYTHON_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIScreenshot.py"
      --paraview "${PARAVIEW_GUI_EXECUTABLE}"
      --xvfb-run "${XVFB_RUN_EXECUTABLE}"
      --gui-script "${CMAKE_CURRENT_SOURCE_DIR}/GUIPipeline.py"
      --plugin "${polycube_plugin}"
      --data "${POLYCUBE_DATA_DIR}"
      --pythonpath "${polycube_python_path}"
      --output "${polycube_integration_out}")
  set_tests_properties(Integration.GUIScreenshot PROPERTIES
    LABELS integration TIMEOUT 150 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}")
  # The README's new-user path in the GUI: fandisk.obj through the whole pipeline, defaults only.
  add_test(NAME Integration.GUIMeshFandisk
    COMMAND ${PVPYTHON_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIScreenshot.py"
      --paraview "${PARAVIEW_GUI_EXECUTABLE}"
      --xvfb-run "${XVFB_RUN_EXECUTABLE}"
      --gui-script "${CMAKE_CURRENT_SOURCE_DIR}/GUIMeshFandisk.py"
      --plugin "${polycube_plugin}"
      --data "${POLYCUBE_DATA_DIR}"
      --pythonpath "${polycube_python_path}"
      --output "${polycube_integration_out}"
      --checks hexes)
  set_tests_properties(Integration.GUIMeshFandisk PROPERTIES
    LABELS integration TIMEOUT 270 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}")
  # Menu clicks and Apply through the whole pipeline: what the view shows after each stage.
  add_test(NAME Integration.GUIApply
    COMMAND ${PVPYTHON_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIApply.py"
      --paraview "${PARAVIEW_GUI_EXECUTABLE}"
      --xvfb-run "${XVFB_RUN_EXECUTABLE}"
      --plugin "${polycube_plugin}"
      --data "${POLYCUBE_DATA_DIR}"
      --output "${polycube_integration_out}")
  set_tests_properties(Integration.GUIApply PROPERTIES
    LABELS integration TIMEOUT 270 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}")
  # File > Load State with the documented state: its view shows (a layout holds it), not blank.
  add_test(NAME Integration.GUILoadState
    COMMAND ${PVPYTHON_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIScreenshot.py"
      --paraview "${PARAVIEW_GUI_EXECUTABLE}"
      --xvfb-run "${XVFB_RUN_EXECUTABLE}"
      --gui-script "${CMAKE_CURRENT_SOURCE_DIR}/GUILoadState.py"
      --state "${PROJECT_SOURCE_DIR}/Documentation/polycube_pipeline.pvsm"
      --plugin "${polycube_plugin}"
      --data "${POLYCUBE_DATA_DIR}"
      --pythonpath "${polycube_python_path}"
      --output "${polycube_integration_out}"
      --checks state)
  set_tests_properties(Integration.GUILoadState PROPERTIES
    LABELS integration TIMEOUT 270 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}")
endif()

# 5. The documented state file loads in pvpython with the bundled data, wherever the checkout is.
add_test(NAME Integration.LoadState
  COMMAND ${PVPYTHON_EXECUTABLE} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestLoadState.py"
    --state "${PROJECT_SOURCE_DIR}/Documentation/polycube_pipeline.pvsm"
    --plugin "${polycube_plugin}"
    --data "${POLYCUBE_DATA_DIR}"
    --output "${polycube_integration_out}")
set_tests_properties(Integration.LoadState PROPERTIES
  LABELS integration TIMEOUT 120 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}"
  ENVIRONMENT "PYTHONPATH=${polycube_python_path}")

# 6. Display defaults that the plugin XML hints give each output port.
add_test(NAME Integration.DisplayDefaults
  COMMAND ${PVPYTHON_EXECUTABLE} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestDisplayDefaults.py"
    --plugin "${polycube_plugin}"
    --data "${POLYCUBE_DATA_DIR}"
    --output "${polycube_integration_out}"
    --source "${PROJECT_SOURCE_DIR}")
set_tests_properties(Integration.DisplayDefaults PROPERTIES
  LABELS integration TIMEOUT 120 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}"
  ENVIRONMENT "PYTHONPATH=${polycube_python_path}")

# 7. Every file `polycube run` writes opens in a stock pvpython (no plugin), and the README's two
# pictures show the mesh.
add_test(NAME Integration.RunOutputsOpen
  COMMAND ${PVPYTHON_EXECUTABLE} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestRunOutputs.py"
    --cli "$<TARGET_FILE:polycube>"
    --render "${PROJECT_SOURCE_DIR}/scripts/render.py"
    --pvpython "${PVPYTHON_EXECUTABLE}"
    --data "${POLYCUBE_DATA_DIR}"
    --output "${polycube_integration_out}")
set_tests_properties(Integration.RunOutputsOpen PROPERTIES
  LABELS integration TIMEOUT 300 FAIL_REGULAR_EXPRESSION "${polycube_fail_regex}")

# 8. The small models of the field corpus (../shared/data/corpus beside the checkout, when it is
# there): each run ends in a mesh that passes the gates (exit 0) or exits non-zero with its
# reason -- never exit 0 with a failing mesh, never a crash or a hang. encrusted_cube is the one
# that does not pass today (its mesh stays 3.6 % from the surface: the shape-keeping retry finds
# no valid labeling from the region its far hexes give); it must end within its budget, exit
# non-zero.
set(polycube_corpus "${PROJECT_SOURCE_DIR}/../shared/data/corpus")
if(EXISTS "${polycube_corpus}/M1.obj")
  add_test(NAME Corpus.SmallModels
    COMMAND /usr/bin/python3 "${PROJECT_SOURCE_DIR}/scripts/corpus-study.py"
      --polycube "$<TARGET_FILE:polycube>" --corpus "${polycube_corpus}"
      --models M1.obj,7-connected.stl,conjoined_twins.stl,in-volume_knot.stl,cuboid_screw_thread.stl,encrusted_cube.stl
      --time-budget 90 --timeout 240 --out "${CMAKE_CURRENT_BINARY_DIR}/corpus"
      --expect-pass M1.obj,7-connected.stl,conjoined_twins.stl,cuboid_screw_thread.stl,in-volume_knot.stl
      --json "${CMAKE_CURRENT_BINARY_DIR}/corpus.json")
  set_tests_properties(Corpus.SmallModels PROPERTIES LABELS corpus TIMEOUT 900 PROCESSORS 2
    FAIL_REGULAR_EXPRESSION "FAILED")
else()
  message(STATUS "Corpus.SmallModels skipped: no field corpus at ${polycube_corpus}")
endif()

# Tests that render share one X display (xvfb-run); two ParaView processes rendering at once
# on it were seen to abort now and then, so they take turns.
foreach(rendering_test IN ITEMS Integration.ClientServer Integration.GUIScreenshot Integration.GUIMeshFandisk
    Integration.GUIApply Integration.GUILoadState Integration.LoadState
    Integration.DisplayDefaults Integration.RunOutputsOpen)
  if(TEST ${rendering_test})
    set_tests_properties(${rendering_test} PROPERTIES RESOURCE_LOCK x_display)
  endif()
endforeach()
