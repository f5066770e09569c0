# Labeling: the frame the polycube's axes take (AxisFrame), the graph-cut labeling (stage 1)
# and the local graph cut the optimiser re-solves bands with, on one labeling energy; both graph
# cuts use the Boykov-Kolmogorov max-flow library.
polycube_core_stage(PolycubeLabeling
  SOURCES
    AxisFrame.cpp AxisFrame.h
    InitialLabeling.cpp InitialLabeling.h
    LabelingEnergy.cpp LabelingEnergy.h
    LocalGraphCut.cpp LocalGraphCut.h
  INTERNAL
    MaxFlowErrors.h
  DEPENDS PolycubeMesh)
target_link_libraries(PolycubeLabeling PRIVATE PkgConfig::MAXFLOW)
