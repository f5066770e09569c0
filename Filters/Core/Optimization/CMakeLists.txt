# Optimization: the immune genetic algorithm over labelings (stage 3), its repairs and the
# surface polycube map behind the distortion term, the proxy search of large surfaces.
polycube_core_stage(PolycubeOptimization
  SOURCES
    ChartOverlapRepair.cpp ChartOverlapRepair.h
    FacingAwayRepair.cpp FacingAwayRepair.h
    LabelOptimizer.cpp LabelOptimizer.h
    LabelOptimizerFitness.cpp
    LabelOptimizerMutations.cpp
    LabelOptimizerSelection.cpp
    LabelTransfer.cpp LabelTransfer.h
    SurfacePolycubeMap.cpp SurfacePolycubeMap.h
    TurningBoundaryRepair.cpp TurningBoundaryRepair.h
  INTERNAL
    LabelOptimizerEngine.h
  DEPENDS PolycubeMesh PolycubeRemeshing PolycubeLabeling PolycubeValidity)
