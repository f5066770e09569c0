# PolycubeCore: the algorithms in plain C++17 + Eigen, no VTK.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MAXFLOW REQUIRED IMPORTED_TARGET maxflow)

# TetGen 1.5 (Debian's libtet1.5-dev ships a header and a library, no CMake or pkg-config file).
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)

file(GLOB POLYCUBE_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB POLYCUBE_CORE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")

add_library(PolycubeCore ${POLYCUBE_CORE_SOURCES} ${POLYCUBE_CORE_HEADERS})
add_library(Polycube::PolycubeCore ALIAS PolycubeCore)
target_include_directories(PolycubeCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/polycube>)
target_include_directories(PolycubeCore PRIVATE ${TETGEN_INCLUDE_DIR})
target_compile_definitions(PolycubeCore PRIVATE TETLIBRARY)
target_link_libraries(PolycubeCore PUBLIC Eigen3::Eigen PRIVATE PkgConfig::MAXFLOW ${TETGEN_LIBRARY})
find_package(Threads REQUIRED)
target_link_libraries(PolycubeCore PUBLIC Threads::Threads)
set_target_properties(PolycubeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(PolycubeCore PRIVATE -Wall -Wextra)
endif()
if(POLYCUBE_SANITIZE)
  target_compile_options(PolycubeCore PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(PolycubeCore PUBLIC -fsanitize=address,undefined)
endif()

install(TARGETS PolycubeCore EXPORT PolycubeFilters
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${POLYCUBE_CORE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/polycube)
