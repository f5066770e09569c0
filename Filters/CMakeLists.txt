# The PolycubeFilters VTK module: one vtkAlgorithm per pipeline stage, each a thin wrapper
# that converts VTK data, calls PolycubeCore, and writes result arrays.
set(classes
  vtkPolycubeCornerClassifier
  vtkPolycubeDeformation
  vtkPolycubeHexExtraction
  vtkPolycubeInitialLabeling
  vtkPolycubeLabelOptimizer
  vtkPolycubeMesher
  vtkPolycubeSurfaceRemeshing
  vtkPolycubeXMLPolyDataReader
  vtkPolycubeXMLUnstructuredGridReader
  vtkPolycubeXMLWriter)

set(headers
  PolycubeArrayNames.h
  PolycubeStageOutputs.h)

# Functions (no class) of the module.
set(sources
  PolycubeStageOutputs.cxx)

set(private_classes
  vtkPolycubeSurfaceAdapter
  vtkPolycubeXMLDataParser)

vtk_module_add_module(Polycube::PolycubeFilters
  CLASSES ${classes}
  HEADERS ${headers}
  SOURCES ${sources}
  PRIVATE_CLASSES ${private_classes})
# PUBLIC: each filter keeps its stage's core options (the filter's setters write into them).
vtk_module_link(Polycube::PolycubeFilters PUBLIC PolycubeCore)
# dlopen/dlsym: vtkPolycubeXMLDataParser finds expat's reparse-deferral switch at run time.
vtk_module_link(Polycube::PolycubeFilters PRIVATE ${CMAKE_DL_LIBS})
