# Fuzz targets of the VTK-free core (see Documentation/Reliability.md):
#   FuzzMeshValidation         raw bytes -> points + triangles -> validator, labeling, classifier, remesher
#   FuzzCornerClassification   random labelings of random exact polycubes -> corner classification
# With POLYCUBE_FUZZ=ON (clang) they are libFuzzer binaries (scripts/fuzz.sh); otherwise they
# link a seeded random-mutation driver, and ctest runs each for a short smoke run.
option(POLYCUBE_FUZZ "Build the fuzz targets with libFuzzer (needs clang)" OFF)
set(POLYCUBE_FUZZ_SMOKE_SECONDS 10 CACHE STRING "Seconds of each ctest fuzz smoke run")

if(POLYCUBE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLYCUBE_FUZZ=ON needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage instrumentation of the code under test (the targets link the fuzzer's main).
  foreach(stage IN LISTS POLYCUBE_CORE_STAGES)
    target_compile_options(${stage} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  target_compile_options(PolycubeTestGenerator PRIVATE -fsanitize=fuzzer-no-link)
endif()

foreach(target IN ITEMS FuzzMeshValidation FuzzCornerClassification)
  if(POLYCUBE_FUZZ)
    add_executable(${target} ${target}.cpp FuzzInput.h)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${target}.cpp FuzzInput.h StandaloneFuzzDriver.cpp)
  endif()
  target_link_libraries(${target} PRIVATE PolycubeCore PolycubeTestGenerator)
  if(NOT POLYCUBE_FUZZ)
    add_test(NAME Fuzz.Smoke.${target}
      COMMAND ${target} -max_total_time=${POLYCUBE_FUZZ_SMOKE_SECONDS} -seed=1
        "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
    set_tests_properties(Fuzz.Smoke.${target} PROPERTIES LABELS "fuzz;core" PASS_REGULAR_EXPRESSION "no crash"
      TIMEOUT 300 WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
endforeach()
