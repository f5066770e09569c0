# Deformation: TetGen tetrahedralisation and the volumetric polycube map (stage 4).
polycube_core_stage(PolycubeDeformation
  SOURCES
    DeformationStage.cpp DeformationStage.h
    PolycubeDeformation.cpp PolycubeDeformation.h
    Tetrahedralizer.cpp Tetrahedralizer.h
    ArapSystem.cpp
    ConstrainedSimplexSplit.cpp
    MapProblem.cpp
    PolycubeMapSolver.cpp
  INTERNAL
    ArapSystem.h ConstrainedSimplexSplit.h MapProblem.h PolycubeMapSolver.h SimplexKeys.h
  DEPENDS PolycubeMesh PolycubeValidity)
target_include_directories(PolycubeDeformation PRIVATE ${TETGEN_INCLUDE_DIR})
target_compile_definitions(PolycubeDeformation PRIVATE TETLIBRARY)
