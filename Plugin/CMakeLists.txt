# The ParaView plugin: server-manager XML proxies for the PolycubeFilters module, one file per
# filter. REQUIRED_ON_SERVER so that it works in client-server mode. With ParaView's Qt GUI an
# auto-start object makes the label colour table PolycubeLabel's default colour map.
set(polycube_ui_interfaces)
set(polycube_ui_sources)
if(PARAVIEW_USE_QT)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqPolycubeAutoStart
    INTERFACES polycube_autostart_interfaces
    SOURCES polycube_autostart_sources)
  list(APPEND polycube_ui_interfaces ${polycube_autostart_interfaces})
  list(APPEND polycube_ui_sources ${polycube_autostart_sources} pqPolycubeAutoStart.cxx pqPolycubeAutoStart.h)
endif()

paraview_add_plugin(PolycubePlugin
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES Polycube::PolycubeFilters
  UI_INTERFACES ${polycube_ui_interfaces}
  SOURCES ${polycube_ui_sources}
  SERVER_MANAGER_XML
    PolycubeCornerClassifier.xml
    PolycubeDeformation.xml
    PolycubeHexExtraction.xml
    PolycubeInitialLabeling.xml
    PolycubeLabelOptimizer.xml
    PolycubeMesher.xml
    PolycubeReaders.xml
    PolycubeSurfaceRemeshing.xml)

if(PARAVIEW_USE_QT)
  target_link_libraries(PolycubePlugin PRIVATE ParaView::pqComponents ParaView::pqCore ParaView::RemotingViews ParaView::RemotingCore)
endif()
