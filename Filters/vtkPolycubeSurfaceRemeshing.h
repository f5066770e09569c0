/**
 * @class   vtkPolycubeSurfaceRemeshing
 * @brief   Feature-preserving isotropic remeshing of a closed triangle surface.
 *
 * CAD exports (STL with few, long, thin triangles) are unusable for labeling and
 * tetrahedralisation as they are. This filter rebuilds the surface with well-shaped triangles of
 * a target edge length (Botsch-Kobbelt split / collapse / flip / tangential smoothing with
 * projection onto the input) and keeps sharp features exactly: feature edges (dihedral angle
 * above FeatureAngle) are never flipped, feature vertices slide only along their feature line,
 * corners never move.
 *
 * Output: the new surface (no input arrays carried over) with field data
 * `RemeshTargetEdgeLength`, `RemeshMinimumAngle` (degrees), `RemeshFeatureEdges`,
 * `RemeshCornerVertices`, `RemeshMaximumDistance` (largest distance of an output vertex to the
 * input). Input must be a closed, connected, manifold triangle surface; otherwise the filter
 * fails with a message naming each defect.
 */
#ifndef vtkPolycubeSurfaceRemeshing_h
#define vtkPolycubeSurfaceRemeshing_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"    // for VTK_WRAPEXCLUDE

#include "SurfaceRemesher.h" // for the core options

#include <vtkPolyDataAlgorithm.h>

class POLYCUBEFILTERS_EXPORT vtkPolycubeSurfaceRemeshing : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeSurfaceRemeshing* New();
  vtkTypeMacro(vtkPolycubeSurfaceRemeshing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Target edge length; 0 (default) picks the smaller of the input's mean edge length and its
  /// bounding-box diagonal / 50.
  void SetTargetEdgeLength(double value);
  double GetTargetEdgeLength();
  ///@}

  ///@{
  /// Dihedral angle (degrees, between normals) above which an edge is a sharp feature. Default 40.
  void SetFeatureAngle(double value);
  double GetFeatureAngle();
  ///@}

  ///@{
  /// Remeshing rounds. Default 5.
  void SetNumberOfIterations(int value);
  int GetNumberOfIterations();
  ///@}

  ///@{
  /// Collapse edges shorter than 4/5 of the target (default on). Off: refine only, every input
  /// vertex is kept.
  void SetCollapseShortEdges(bool value);
  bool GetCollapseShortEdges();
  void CollapseShortEdgesOn() { this->SetCollapseShortEdges(true); }
  void CollapseShortEdgesOff() { this->SetCollapseShortEdges(false); }
  ///@}

  ///@{
  /// Dangling feature chains shorter than this many target lengths are treated as noise and
  /// dropped (default 1; 0 keeps every feature).
  void SetPruneFeatureLength(double value);
  double GetPruneFeatureLength();
  ///@}

  ///@{
  /// The filter fails rather than produce more triangles than this (default 5,000,000).
  void SetMaximumNumberOfTriangles(int value);
  int GetMaximumNumberOfTriangles();
  ///@}

  /// The core options the setters above write (C++ only: for the whole-pipeline mesher and the
  /// `polycube` tool).
  VTK_WRAPEXCLUDE const polycube::RemeshOptions& GetCoreOptions() const { return this->Options; }

protected:
  vtkPolycubeSurfaceRemeshing();
  ~vtkPolycubeSurfaceRemeshing() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;


  /// What the setters above write: the remesher's options (defaults in SurfaceRemesher.h).
  polycube::RemeshOptions Options;

private:
  vtkPolycubeSurfaceRemeshing(const vtkPolycubeSurfaceRemeshing&) = delete;
  void operator=(const vtkPolycubeSurfaceRemeshing&) = delete;
};

#endif
