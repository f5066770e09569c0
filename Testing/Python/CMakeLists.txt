# pvpython tests: load the plugin as a user would and drive the filters via paraview.simple.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
file(GLOB POLYCUBE_PYTHON_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
foreach(test_script IN LISTS POLYCUBE_PYTHON_TESTS)
  get_filename_component(test_name "${test_script}" NAME_WE)
  add_test(NAME Python.${test_name}
    COMMAND ${PVPYTHON_EXECUTABLE} --force-offscreen-rendering "${test_script}"
      --plugin "$<TARGET_FILE:PolycubePlugin>"
      --data "${POLYCUBE_DATA_DIR}"
      --output "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Python.${test_name} PROPERTIES LABELS python TIMEOUT 600 RESOURCE_LOCK x_display
    FAIL_REGULAR_EXPRESSION "Traceback;FAILED")
endforeach()
