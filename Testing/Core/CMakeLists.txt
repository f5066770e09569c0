# One GoogleTest executable per Test*.cpp file; each test case becomes a ctest test.
include(GoogleTest)
file(GLOB POLYCUBE_CORE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cpp")
foreach(test_source IN LISTS POLYCUBE_CORE_TESTS)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(Core${test_name} "${test_source}")
  target_link_libraries(Core${test_name} PRIVATE PolycubeCore PolycubeTestGenerator GTest::gtest GTest::gtest_main)
  target_compile_definitions(Core${test_name} PRIVATE
    POLYCUBE_DATA_DIR="${POLYCUBE_DATA_DIR}"
    POLYCUBE_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data"
    POLYCUBE_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/data/corpus")
  gtest_discover_tests(Core${test_name} TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endforeach()
