# Validity: corners, loops and the three conditions of the validity theorem (stage 2), and the
# realisability rules a volumetric map needs beyond them.
polycube_core_stage(PolycubeValidity
  SOURCES
    RealisabilityChecker.cpp RealisabilityChecker.h
    ValidityChecker.cpp ValidityChecker.h
    ValidityReport.h
  DEPENDS PolycubeMesh)
