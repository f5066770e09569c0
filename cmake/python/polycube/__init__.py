"""Polycube filters as VTK classes (the wrapped PolycubeFilters VTK module).

    from polycube import vtkPolycubeInitialLabeling, vtkPolycubeCornerClassifier

Every class of the module is re-exported here; the VTK modules it depends on
(vtkmodules.vtkCommonExecutionModel, ...) are imported by the wrapped module itself.
"""
from .PolycubeFilters import *  # noqa: F401,F403 -- the package is the module's namespace
