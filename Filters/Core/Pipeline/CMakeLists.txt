# Pipeline: the stages composed, from a closed surface to a hex mesh.
polycube_core_stage(PolycubePipeline
  SOURCES
    Pipeline.cpp Pipeline.h
    PipelineSearch.cpp PipelineSearch.h
  DEPENDS PolycubeMesh PolycubeRemeshing PolycubeLabeling PolycubeValidity PolycubeOptimization
    PolycubeDeformation PolycubeHex)
