# Evaluation: batch meshing over MPI (scripts/batch_mesh.py run by 2 pvbatch ranks). Skipped
# when mpiexec or pvbatch is missing (Debian: openmpi-bin, from libopenmpi-dev; paraview).
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PVBATCH_EXECUTABLE pvbatch)
find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)

if(PVBATCH_EXECUTABLE AND MPIEXEC_EXECUTABLE)
  add_test(NAME Evaluation.BatchMesh
    COMMAND ${PVPYTHON_EXECUTABLE} --no-mpi "${CMAKE_CURRENT_SOURCE_DIR}/TestBatchMesh.py"
      --mpiexec "${MPIEXEC_EXECUTABLE}"
      --pvbatch "${PVBATCH_EXECUTABLE}"
      --script "${PROJECT_SOURCE_DIR}/scripts/batch_mesh.py"
      --plugin "$<TARGET_FILE:PolycubePlugin>"
      --data "${POLYCUBE_DATA_DIR}"
      --output "${CMAKE_CURRENT_BINARY_DIR}")
  # Two ranks on two cores: ctest runs nothing else beside it.
  set_tests_properties(Evaluation.BatchMesh PROPERTIES
    LABELS evaluation TIMEOUT 300 PROCESSORS 2 FAIL_REGULAR_EXPRESSION "Traceback;FAILED")
else()
  message(STATUS "Evaluation.BatchMesh skipped: needs pvbatch and mpiexec")
endif()
