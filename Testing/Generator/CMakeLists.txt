# The exact-polycube generator used as ground truth by the tests and benchmarks.
file(GLOB POLYCUBE_GENERATOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(PolycubeTestGenerator STATIC ${POLYCUBE_GENERATOR_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
set_target_properties(PolycubeTestGenerator PROPERTIES LINKER_LANGUAGE CXX POSITION_INDEPENDENT_CODE ON)
target_include_directories(PolycubeTestGenerator PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PolycubeTestGenerator PUBLIC PolycubeCore)
