# The ParaView plugin: server-manager XML proxies for the PolycubeFilters module, one file per
# filter. REQUIRED_ON_SERVER so that it works in client-server mode.
paraview_add_plugin(PolycubePlugin
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES Polycube::PolycubeFilters
  SERVER_MANAGER_XML
    PolycubeCornerClassifier.xml
    PolycubeDeformation.xml
    PolycubeHexExtraction.xml
    PolycubeInitialLabeling.xml
    PolycubeLabelOptimizer.xml
    PolycubeSurfaceRemeshing.xml)
