find_package(GTest REQUIRED)

# The exact-polycube generator: voxel unions with ground truth from their quad mesh.
add_subdirectory(Generator)
# Unit tests of the VTK-free core.
add_subdirectory(Core)
# Bad-input corpus and determinism, fuzz targets.
add_subdirectory(Reliability)
add_subdirectory(Fuzz)
# Benchmarks (built, not run by ctest; see scripts/bench). Not in the sanitizer build, which
# runs only tests (saves build time in that CI stage).
if(NOT POLYCUBE_SANITIZE)
  add_subdirectory(Benchmarks)
endif()

if(NOT POLYCUBE_CORE_ONLY)
  add_subdirectory(Cxx)
  add_subdirectory(Python)
  # After Python: its include file sets PYTHONPATH on Python.TestWrappedModule.
  add_subdirectory(Integration)
  # Batch meshing over MPI (scripts/batch_mesh.py).
  add_subdirectory(Evaluation)
endif()
