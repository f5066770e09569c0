/**
 * @class   vtkPolycubeDeformation
 * @brief   Volumetric polycube map of a labeled closed surface: tets whose charts become planes.
 *
 * Input: a labeled closed surface (cell array `PolycubeLabel`), valid by the validity theorem
 * (the filter checks and refuses invalid labelings, naming the failing conditions). Triangles the
 * map would flatten (three vertices on one plane of another axis) are relabeled where that keeps
 * the labeling valid, or split. The volume is tetrahedralised with TetGen keeping that surface,
 * then every vertex gets polycube coordinates: each chart is an axis-aligned plane (hard
 * constraint by variable sharing), the map minimises distortion (as-rigid-as-possible with
 * straightened polycube edges, then a foldover-free barrier refinement after Garanzha et al.
 * 2021). When the first map inverts tets under triangles that span chart corners, those
 * triangles are split and the map is made again. A map with inverted tets or flipped boundary
 * triangles fails, unless they are at most MaximumDefectFraction of the tets: it is then passed
 * on with a warning and `MapValid` = 0. The rules live in the core's RunDeformation
 * (DeformationStage.h).
 *
 * Output 0 (vtkUnstructuredGrid): the tetrahedra at their original positions, point array
 * `PolycubeCoordinates` (3 components), cell arrays `VolumeRatio` (det J), `Stretch`
 * (sigma_max / sigma_min of J) and `ConformalDistortion` (tr(J^T J) / (3 det J^(2/3))). Field
 * data: `NumberOfTets`, `InvertedTets`, `FlippedBoundaryTriangles`, `PlanarityError` (relative to
 * the bounding-box diagonal), `MinVolumeRatio`, `MaxVolumeRatio`, `MeanStretch`, `MaxStretch`,
 * `MeanConformalDistortion`, `MaxConformalDistortion`, `DeformationSeconds`, `MapValid` (1 when
 * no tet is inverted and no boundary triangle flipped), `RelabeledTriangles`,
 * `InsertedSurfacePoints` (repairs of triangles the map would flatten), `CornerSplits`
 * (triangles split for the second map), `StraightenedEdges`
 * (polycube edges tied to their arc-length parametrisation), `TetrahedralizationSeconds`,
 * `ArapSeconds`, `UntangleSeconds`, `ArapIterations`, `LbfgsIterations`, and the labeled
 * boundary that hex extraction needs: `BoundaryTriangles` (3 point ids per surface triangle;
 * points 0..n-1 are the surface vertices) and `BoundaryLabels`.
 *
 * Output 1 (vtkPolyData): the polycube surface (the boundary triangles in polycube
 * coordinates) with cell arrays `PolycubeLabel` and `ChartId`, point array
 * `OriginalCoordinates`, and field array `ChartPlane` (the plane value of every chart).
 */
#ifndef vtkPolycubeDeformation_h
#define vtkPolycubeDeformation_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"    // for VTK_WRAPEXCLUDE
#include "PolycubeArrayNames.h"

#include "DeformationStage.h" // for the core options

#include <vtkUnstructuredGridAlgorithm.h>

#include <string>

class vtkPolyData;

class POLYCUBEFILTERS_EXPORT vtkPolycubeDeformation : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPolycubeDeformation* New();
  vtkTypeMacro(vtkPolycubeDeformation, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// TetGen radius-edge quality bound (q). Default 1.5.
  void SetQualityRatio(double value);
  double GetQualityRatio();
  ///@}

  ///@{
  /// Maximum tet volume; 0 (default) uses a regular tet whose edge is the mean surface edge
  /// length times EdgeLengthFactor.
  void SetMaximumTetVolume(double value);
  double GetMaximumTetVolume();
  ///@}

  ///@{
  /// Scales the automatic tet size (only when MaximumTetVolume is 0). Default 2.5: interior tets
  /// 2.5 times the mean surface edge keep real models at tens of thousands of tets.
  void SetEdgeLengthFactor(double value);
  double GetEdgeLengthFactor();
  ///@}

  ///@{
  /// Lower bound of the automatic tet size as a fraction of the bounding-box diagonal (only when
  /// MaximumTetVolume is 0; 0 switches it off). Default 0.02: no effect on the bundled models
  /// (their 2.5 mean edges are larger), while a finely remeshed surface keeps a coarse interior,
  /// so the tet count grows like the triangle count instead of its 3/2 power.
  void SetMinimumEdgeFraction(double value);
  double GetMinimumEdgeFraction();
  ///@}

  ///@{
  /// As-rigid-as-possible iterations at most. Default 50.
  void SetMaximumArapIterations(int value);
  int GetMaximumArapIterations();
  ///@}

  ///@{
  /// Outer iterations of the foldover-free refinement at most. Default 40.
  void SetMaximumUntangleIterations(int value);
  int GetMaximumUntangleIterations();
  ///@}

  ///@{
  /// Weight of the volume term of the refinement energy, 0..1. Default 0.5.
  void SetVolumeWeight(double value);
  double GetVolumeWeight();
  ///@}

  ///@{
  /// Weight of the in-plane term that keeps boundary triangles from folding inside their chart
  /// plane (0..1). Default 0.5.
  void SetBoundaryWeight(double value);
  double GetBoundaryWeight();
  ///@}

  ///@{
  /// Start the refinement's quasi-Newton steps from the inverse of the mesh Laplacian instead of
  /// the identity: fewer iterations to a better-converged map (rocker-arm about 300 instead of 1,005).
  /// Default on.
  void SetPreconditionedRefinement(bool value);
  bool GetPreconditionedRefinement();
  void PreconditionedRefinementOn() { this->SetPreconditionedRefinement(true); }
  void PreconditionedRefinementOff() { this->SetPreconditionedRefinement(false); }
  ///@}

  ///@{
  /// A map whose only defects are inverted tets and flipped boundary triangles, at most this
  /// fraction of the tets, is passed on with a warning and `MapValid` = 0 (hex extraction and
  /// its smoothing can still give a valid mesh); more fails. Default 0.001; 0 accepts only
  /// injective maps.
  void SetMaximumDefectFraction(double value);
  double GetMaximumDefectFraction();
  ///@}

  ///@{
  /// Worker threads (per-tet loops; with 2 or more, one per axis for the solves). Default 2.
  void SetNumberOfThreads(int value);
  int GetNumberOfThreads();
  ///@}

  ///@{
  /// Refuse labelings that fail the validity theorem (default on). Off lets the map try anyway;
  /// it then fails where charts collapse.
  void SetRequireValidLabeling(bool value);
  bool GetRequireValidLabeling();
  void RequireValidLabelingOn() { this->SetRequireValidLabeling(true); }
  void RequireValidLabelingOff() { this->SetRequireValidLabeling(false); }
  ///@}

  ///@{
  /// Name of the cell array holding the labels. Default "PolycubeLabel".
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);
  ///@}

  /// Output 1: the polycube surface (output 0, GetOutput(), is the tetrahedral mesh).
  vtkPolyData* GetPolycubeSurfaceOutput();

  /// The core options the setters above write (C++ only: for the whole-pipeline mesher and the
  /// `polycube` tool).
  VTK_WRAPEXCLUDE const polycube::DeformationOptions& GetCoreOptions() const { return this->Options; }

protected:
  vtkPolycubeDeformation();
  ~vtkPolycubeDeformation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string LabelArrayName = polycube::names::PolycubeLabel;
  /// What the setters above write: the deformation stage's options (defaults in
  /// DeformationStage.h).
  polycube::DeformationOptions Options;

private:
  vtkPolycubeDeformation(const vtkPolycubeDeformation&) = delete;
  void operator=(const vtkPolycubeDeformation&) = delete;
};

#endif
