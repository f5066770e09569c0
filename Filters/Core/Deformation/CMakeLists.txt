# Deformation: TetGen tetrahedralisation and the volumetric polycube map (stage 4).
polycube_core_stage(PolycubeDeformation
  SOURCES
    ArapSystem.cpp ArapSystem.h
    ConstrainedSimplexSplit.cpp ConstrainedSimplexSplit.h
    MapProblem.cpp MapProblem.h
    PolycubeDeformation.cpp PolycubeDeformation.h
    PolycubeMapSolver.cpp PolycubeMapSolver.h
    SimplexKeys.h
    Tetrahedralizer.cpp Tetrahedralizer.h
  DEPENDS PolycubeMesh PolycubeValidity)
target_include_directories(PolycubeDeformation PRIVATE ${TETGEN_INCLUDE_DIR})
target_compile_definitions(PolycubeDeformation PRIVATE TETLIBRARY)
