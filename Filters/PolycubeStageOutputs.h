// The stages' results as VTK data: what every Polycube filter writes into its outputs, in one
// place, so that the stage filters and the whole-pipeline mesher (vtkPolycubeMesher, the
// `polycube` tool) write the same arrays (PolycubeArrayNames.h) from the same core results.
// Each function replaces the contents of its outputs. Not wrapped for Python (it takes core
// types); the filters are the API there.
#pragma once

#include "PolycubeFiltersModule.h" // for export macro

#include "AxisFrame.h"
#include "DeformationStage.h"
#include "HexStage.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "MeshValidator.h"
#include "SurfaceRemesher.h"
#include "ValidityReport.h"

#include <string>

class vtkFieldData;
class vtkPolyData;
class vtkTable;
class vtkUnstructuredGrid;

namespace polycube_vtk
{

/// `input` as a core surface, checked (closed, connected, manifold, finite, triangles only) and
/// oriented outward as every filter checks its input. Returns false with a message naming each
/// defect and its count; `report` holds the warnings (repaired orientation) and the genus.
POLYCUBEFILTERS_EXPORT bool ReadSurfaceMesh(vtkPolyData* input, polycube::TriangleMesh& mesh,
  polycube::ValidationReport& report, std::string& error);

/// The labeled surface: `input`'s data with cell array PolycubeLabel and the labeling's field
/// data, the graph-cut weights `options` used among them. `mesh` is the checked surface
/// (`reoriented` when the checks turned triangles around, whose cells then replace input's),
/// `genus` its genus.
POLYCUBEFILTERS_EXPORT void WriteLabeling(vtkPolyData* input, const polycube::TriangleMesh& mesh, bool reoriented,
  int genus, const polycube::LabelingOptions& options, const polycube::LabelingResult& labeling, vtkPolyData* output);

/// The classifier's three outputs: the surface with charts, corners and validity field data; the
/// boundary loops as closed polylines; the corners as vertices.
POLYCUBEFILTERS_EXPORT void WriteClassification(vtkPolyData* input, const polycube::TriangleMesh& mesh,
  bool reoriented, const polycube::ValidityReport& report, vtkPolyData* surface, vtkPolyData* loops,
  vtkPolyData* corners);

/// The optimised surface (input's data, its `inputLabelArray` replaced by PolycubeLabel, the
/// validity arrays of `report` and the optimiser's field data) and the run table.
POLYCUBEFILTERS_EXPORT void WriteOptimization(vtkPolyData* input, const char* inputLabelArray,
  const polycube::TriangleMesh& mesh, bool reoriented, const polycube::LabelOptimizer::Result& result,
  const polycube::ValidityReport& report, vtkPolyData* output, vtkTable* table);

/// The remeshed surface with the remesher's field data.
POLYCUBEFILTERS_EXPORT void WriteRemeshing(
  const polycube::TriangleMesh& remeshed, const polycube::RemeshResult& result, vtkPolyData* output);

/// The tetrahedra with their polycube coordinates, distortion, the map's figures and the labeled
/// boundary the hex extraction reads; and the polycube surface.
POLYCUBEFILTERS_EXPORT void WriteDeformation(
  const polycube::DeformationResult& stage, vtkUnstructuredGrid* tets, vtkPolyData* polycubeSurface);

/// What the hex extraction reads from the deformation's tetrahedra. Returns an empty string, or
/// the reason `input` is unusable.
POLYCUBEFILTERS_EXPORT std::string ReadHexStageInput(vtkUnstructuredGrid* input, polycube::HexStageInput& stage);

/// Field data PolycubeAxes and AxesTurnedDegrees: the frame the whole pipeline's polycube took.
POLYCUBEFILTERS_EXPORT void WriteAxisFrame(const polycube::AxisFrameResult& frame, vtkFieldData* fields);

/// The hexes with Verdict's scaled Jacobian (vtkMeshQuality), the surface deviation, the stage's
/// figures and the quality gates' verdict (on the Verdict figures). Returns false when Verdict
/// produced no quality array; `verdict` receives the gates' verdict.
POLYCUBEFILTERS_EXPORT bool WriteHexes(const polycube::HexStageResult& stage, const polycube::HexStageOptions& options,
  vtkUnstructuredGrid* output, polycube::QualityVerdict& verdict);

} // namespace polycube_vtk
