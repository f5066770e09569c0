# Remeshing: feature-preserving isotropic remeshing of CAD triangulations (before labeling): the
# input's feature graph and closest points, the corner-table work mesh and its operations.
polycube_core_stage(PolycubeRemeshing
  SOURCES
    RemeshInputSurface.cpp RemeshInputSurface.h
    RemeshSmoothing.cpp
    RemeshWorkMesh.cpp RemeshWorkMesh.h
    SurfaceRemesher.cpp SurfaceRemesher.h
  DEPENDS PolycubeMesh)
