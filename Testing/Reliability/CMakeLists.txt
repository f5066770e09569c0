# Reliability tests: bad-input corpus, determinism. See Documentation/Reliability.md.
include(GoogleTest)

# VTK-free: determinism of the core under threads (also built and run by the sanitizer stage).
add_executable(CoreTestDeterminism TestCoreDeterminism.cpp)
target_link_libraries(CoreTestDeterminism PRIVATE PolycubeCore PolycubeTestGenerator GTest::gtest GTest::gtest_main)
target_compile_definitions(CoreTestDeterminism PRIVATE POLYCUBE_DATA_DIR="${POLYCUBE_DATA_DIR}")
gtest_discover_tests(CoreTestDeterminism TEST_PREFIX "Reliability." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "reliability;core")

if(POLYCUBE_CORE_ONLY)
  return()
endif()

set(table "${CMAKE_CURRENT_SOURCE_DIR}/CorpusTable.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${table}")
set(vtk_modules VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOGeometry)

add_library(PolycubeReliabilityCorpus STATIC BadCorpus.cxx BadCorpus.h ReliabilityTestUtilities.cxx
  ReliabilityTestUtilities.h)
target_include_directories(PolycubeReliabilityCorpus PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PolycubeReliabilityCorpus PUBLIC Polycube::PolycubeFilters PolycubeCore PolycubeTestGenerator
  ${vtk_modules})
set_target_properties(PolycubeReliabilityCorpus PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(polycube-make-bad-corpus MakeBadCorpus.cxx)
target_link_libraries(polycube-make-bad-corpus PRIVATE PolycubeReliabilityCorpus)
vtk_module_autoinit(TARGETS polycube-make-bad-corpus MODULES VTK::IOXML)

foreach(test_name IN ITEMS TestReliabilityCorpus TestFilterDeterminism TestLargeSurface TestBadParameters)
  add_executable(Reliability${test_name} ${test_name}.cxx)
  target_link_libraries(Reliability${test_name} PRIVATE PolycubeReliabilityCorpus GTest::gtest GTest::gtest_main)
  target_compile_definitions(Reliability${test_name} PRIVATE
    POLYCUBE_DATA_DIR="${POLYCUBE_DATA_DIR}" POLYCUBE_CORPUS_TABLE="${table}")
  vtk_module_autoinit(TARGETS Reliability${test_name} MODULES Polycube::PolycubeFilters ${vtk_modules})
endforeach()
gtest_discover_tests(ReliabilityTestReliabilityCorpus TEST_PREFIX "Reliability." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "reliability;filters")
gtest_discover_tests(ReliabilityTestFilterDeterminism TEST_PREFIX "Reliability." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "reliability;filters")
gtest_discover_tests(ReliabilityTestBadParameters TEST_PREFIX "Reliability." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "reliability;filters")
gtest_discover_tests(ReliabilityTestLargeSurface TEST_PREFIX "Reliability." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "reliability;filters;large" TIMEOUT 300 RUN_SERIAL ON)

# The CLI table: every row of CorpusTable.txt on the files the generator writes.
set(corpus "${CMAKE_CURRENT_BINARY_DIR}/bad")
set(out "${CMAKE_CURRENT_BINARY_DIR}/cli")
file(MAKE_DIRECTORY "${corpus}" "${out}")
add_test(NAME Reliability.CLI.MakeCorpus COMMAND polycube-make-bad-corpus "${corpus}")
set_tests_properties(Reliability.CLI.MakeCorpus PROPERTIES FIXTURES_SETUP bad_corpus LABELS "reliability;cli")
file(STRINGS "${table}" rows REGEX "^[^#].*\\|")
foreach(row IN LISTS rows)
  string(REPLACE "|" ";" columns "${row}")
  list(LENGTH columns n)
  list(GET columns 0 input)
  list(GET columns 1 filter)
  list(GET columns 2 scope)
  list(GET columns 3 status)
  set(expect "")
  if(n GREATER 4)
    list(GET columns 4 expect)
  endif()
  foreach(v input filter scope status expect)
    string(STRIP "${${v}}" ${v})
  endforeach()
  if(scope STREQUAL "filter")
    continue()
  endif()
  set(args "${filter};${corpus}/${input}")
  if(filter STREQUAL "deform")
    list(APPEND args "-o" "${out}/${filter}_${input}.vtu")
  elseif(NOT filter STREQUAL "validate")
    list(APPEND args "-o" "${out}/${filter}_${input}.vtp")
  endif()
  set(name "Reliability.CLI.${filter}.${input}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:polycube>" "-DARGS=${args}"
    "-DSTATUS=${status}" "-DEXPECT=${expect}" -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectOutcome.cmake")
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED bad_corpus LABELS "reliability;cli")
endforeach()
