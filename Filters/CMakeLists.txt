# The PolycubeFilters VTK module: one vtkAlgorithm per pipeline stage, each a thin wrapper
# that converts VTK data, calls PolycubeCore, and writes result arrays.
set(classes
  vtkPolycubeCornerClassifier
  vtkPolycubeDeformation
  vtkPolycubeHexExtraction
  vtkPolycubeInitialLabeling
  vtkPolycubeLabelOptimizer
  vtkPolycubeSurfaceRemeshing)

set(private_classes
  vtkPolycubeSurfaceAdapter)

vtk_module_add_module(Polycube::PolycubeFilters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes})
vtk_module_link(Polycube::PolycubeFilters PRIVATE PolycubeCore)
