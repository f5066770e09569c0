# PolycubeCore: the algorithms in plain C++17 + Eigen, no VTK. One folder per stage, each an
# object library that lists its sources and the stages it uses; a stage sees only the headers of
# what it declares. The objects of every stage make the one shared library PolycubeCore that the
# VTK module, the tests and the benchmarks link.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(MAXFLOW REQUIRED IMPORTED_TARGET maxflow)
# TetGen 1.5 (Debian's libtet1.5-dev ships a header and a library, no CMake or pkg-config file).
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)

set(POLYCUBE_CORE_STAGES "" CACHE INTERNAL "the stage libraries of PolycubeCore")
set(POLYCUBE_CORE_HEADERS "" CACHE INTERNAL "the public headers of PolycubeCore")
set(POLYCUBE_CORE_INCLUDE_DIRS "" CACHE INTERNAL "the stage folders of PolycubeCore")

# polycube_core_stage(NAME SOURCES ... [INTERNAL header ...] [DEPENDS stage ...]): one stage's
# object library; its folder is its public include directory. SOURCES' headers are installed;
# INTERNAL headers (the stage's own pieces, no other stage includes them) are not.
function(polycube_core_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 stage "" "" "SOURCES;INTERNAL;DEPENDS")
  add_library(${name} OBJECT ${stage_SOURCES} ${stage_INTERNAL})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen Threads::Threads ${stage_DEPENDS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
  endif()
  if(POLYCUBE_SANITIZE)
    target_compile_options(${name} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  endif()
  set(headers)
  foreach(source IN LISTS stage_SOURCES)
    if(source MATCHES "\\.h$")
      list(APPEND headers "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
    endif()
  endforeach()
  set(POLYCUBE_CORE_STAGES ${POLYCUBE_CORE_STAGES} ${name} CACHE INTERNAL "")
  set(POLYCUBE_CORE_HEADERS ${POLYCUBE_CORE_HEADERS} ${headers} CACHE INTERNAL "")
  set(POLYCUBE_CORE_INCLUDE_DIRS ${POLYCUBE_CORE_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
endfunction()

# In dependency order: each stage uses only those above it.
add_subdirectory(Mesh)
add_subdirectory(Remeshing)
add_subdirectory(Labeling)
add_subdirectory(Validity)
add_subdirectory(Optimization)
add_subdirectory(Deformation)
add_subdirectory(Hex)
add_subdirectory(Pipeline)

set(objects)
foreach(stage IN LISTS POLYCUBE_CORE_STAGES)
  list(APPEND objects $<TARGET_OBJECTS:${stage}>)
endforeach()
set(include_dirs)
foreach(dir IN LISTS POLYCUBE_CORE_INCLUDE_DIRS)
  list(APPEND include_dirs $<BUILD_INTERFACE:${dir}>)
endforeach()
add_library(PolycubeCore ${objects})
add_library(Polycube::PolycubeCore ALIAS PolycubeCore)
target_include_directories(PolycubeCore PUBLIC ${include_dirs} $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/polycube>)
target_link_libraries(PolycubeCore PUBLIC Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::MAXFLOW ${TETGEN_LIBRARY})
set_target_properties(PolycubeCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(POLYCUBE_SANITIZE)
  target_compile_options(PolycubeCore PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(PolycubeCore PUBLIC -fsanitize=address,undefined)
endif()

install(TARGETS PolycubeCore EXPORT PolycubeFilters
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${POLYCUBE_CORE_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/polycube)
