# Benchmarks: one executable per Bench*.cpp; each prints median timings. Not run by ctest
# (timings are not tests); scripts/bench runs them all.
file(GLOB POLYCUBE_BENCHMARKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Bench*.cpp")
foreach(bench_source IN LISTS POLYCUBE_BENCHMARKS)
  get_filename_component(bench_name "${bench_source}" NAME_WE)
  add_executable(${bench_name} "${bench_source}")
  target_link_libraries(${bench_name} PRIVATE PolycubeCore PolycubeTestGenerator)
  target_compile_definitions(${bench_name} PRIVATE POLYCUBE_DATA_DIR="${POLYCUBE_DATA_DIR}")
endforeach()
