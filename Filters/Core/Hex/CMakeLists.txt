# Hex: quantisation of the polycube, grid extraction, padding, smoothing and quality, and the
# certified distance to the input surface (stage 5).
polycube_core_stage(PolycubeHex
  SOURCES
    HexBoundaryStructure.cpp
    HexCornerJacobian.h
    HexExtraction.cpp HexExtraction.h
    HexLayerCollapse.cpp HexLayerCollapse.h
    HexMesh.cpp HexMesh.h
    HexMeshBuilder.cpp HexMeshBuilder.h
    HexPadding.cpp HexPadding.h
    HexQuality.cpp HexQuality.h
    HexSmoother.cpp
    HexSmoothing.cpp HexSmoothing.h
    HexStage.cpp HexStage.h
    HexSurfaceDistance.cpp HexSurfaceDistance.h
    HexSurfaceFidelity.cpp
    MovingVertexQuality.cpp MovingVertexQuality.h
    PolycubeQuantization.cpp PolycubeQuantization.h
  INTERNAL
    HexBoundaryStructure.h HexSmoother.h HexSurfaceFidelity.h
  DEPENDS PolycubeMesh PolycubeDeformation)
