# Remeshing: feature-preserving isotropic remeshing of CAD triangulations (before labeling).
polycube_core_stage(PolycubeRemeshing
  SOURCES
    SurfaceRemesher.cpp SurfaceRemesher.h
  DEPENDS PolycubeMesh)
