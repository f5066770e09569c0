# Remeshing: feature-preserving isotropic remeshing of CAD triangulations (before labeling): the
# input's feature graph and closest points, the corner-table work mesh and its operations.
polycube_core_stage(PolycubeRemeshing
  SOURCES
    RemeshInputSurface.cpp
    RemeshSmoothing.cpp
    RemeshWorkMesh.cpp
    SurfaceRemesher.cpp SurfaceRemesher.h
  INTERNAL
    RemeshInputSurface.h RemeshWorkMesh.h
  DEPENDS PolycubeMesh)
