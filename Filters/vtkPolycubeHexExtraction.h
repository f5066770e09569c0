/**
 * @class   vtkPolycubeHexExtraction
 * @brief   All-hexahedral mesh from a polycube map, measured by the scaled Jacobian.
 *
 * Input: the tetrahedral output of vtkPolycubeDeformation (point array `PolycubeCoordinates`,
 * field arrays `BoundaryTriangles` and `BoundaryLabels`). The chart planes are quantised to an
 * integer grid (distinct planes stay distinct and in order, every chart keeps a positive
 * extent), every grid cell inside the integer polycube becomes a hexahedron, and its corners are
 * mapped back to the model by point location in the polycube-domain tets and barycentric
 * interpolation. Shared corners are merged, so the mesh is conforming. Then smoothing that keeps
 * the boundary on the input surface, and a padding (pillow) layer inserted into the smoothed
 * mesh, which is smoothed again (off, on, or kept when it is better: the default). The
 * smoothing: Laplacian sweeps and a worst-hex optimisation whose moves never lower the local
 * minimum scaled Jacobian, and a surface fitting whose moves may lower it to 0.2 (or to where it
 * was, if lower). Maps with up to 1 % inverted tets are accepted (their
 * hexes rely on the smoothing). The rules live in the core's RunHexStage (HexStage.h).
 *
 * Output (vtkUnstructuredGrid of VTK_HEXAHEDRON): cell array `ScaledJacobian` (VTK's
 * Verdict-based vtkMeshQuality; a value above 1, Verdict's 1e30 for a collapsed edge, counts as
 * invalid), cell array `SurfaceDeviation` (the largest distance between the hex's boundary faces
 * and the input surface, both ways; 0 inside; its maximum is `HausdorffDistance`), cell array
 * `EdgeRatio` (Verdict's longest over shortest edge), point array
 * `PolycubeGridCoordinates` (integer grid point; fractional for the inner
 * vertices of the padding layer); field data `NumberOfHexes`,
 * `MinScaledJacobian`, `MeanScaledJacobian`, `MaxScaledJacobian`, `InvertedHexes` (scaled
 * Jacobian <= 0 or invalid), `MaxEdgeRatio`, `NeedleHexes` (edge ratio above 100), `HausdorffDistance`, `RelativeHausdorffDistance` (over the
 * bounding-box diagonal; two-sided), `HausdorffUncertainty`, `RelativeHausdorffUncertainty`
 * (the true distance is at most this much larger: 1e-4 x the diagonal unless an exact flat case
 * exhausts the certification's budget), `HausdorffPoint` (where it is attained: on the hex boundary or on the input surface),
 * `HausdorffCertified` (1 when the certification reached its tolerance), `HexScale` (hexes per
 * model unit), `GridExtents` (cells per axis, collapsed layers removed), `CollapsedLayers`
 * (see CollapseThinLayers), `Padded` (1 when the mesh has a padding layer), `PaddedSelectively`
 * (1 when that layer is the selective one), `PaddedCharts` (charts under the layer, charts of the
 * boundary; 0 charts when no selection was made), `PaddingHexes`,
 * and what the smoothing did: `SmoothingSweeps`, `FittingSweeps`, `FittedMoves`,
 * `FinalFittedMoves`, `OptimizationSweeps`, `OptimizedMoves`, `InversionRepairSweeps`,
 * `CornerPassMoves` (moves of the corner pass, see CornerOptimization), `MovedCorners` (of
 * which moves of polycube corners),
 * `ExtractionSeconds`; and the verdict of the quality gates: `QualityGatesPassed`,
 * `QualityGateFailures` (see MaximumInvertedHexes).
 */
#ifndef vtkPolycubeHexExtraction_h
#define vtkPolycubeHexExtraction_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"    // for VTK_WRAPEXCLUDE

#include "HexStage.h" // for the core options

#include <vtkUnstructuredGridAlgorithm.h>

class POLYCUBEFILTERS_EXPORT vtkPolycubeHexExtraction : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPolycubeHexExtraction* New();
  vtkTypeMacro(vtkPolycubeHexExtraction, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Approximate number of hexes wanted (used when Scale and TargetHexSize are 0). Default 3000.
  void SetTargetHexCount(int value);
  int GetTargetHexCount();
  ///@}

  ///@{
  /// Hexes per unit length of the model; 0 (default) derives it from TargetHexSize or
  /// TargetHexCount.
  void SetScale(double value);
  double GetScale();
  ///@}

  ///@{
  /// Target hex edge length in model units; 0 (default) uses TargetHexCount.
  void SetTargetHexSize(double value);
  double GetTargetHexSize();
  ///@}

  ///@{
  /// Keep each axis' extent at round(scale * length) instead of widening it to fit every plane;
  /// fails, naming the charts, when a chart cannot be realised at the scale. Default off.
  void SetKeepExtents(bool value);
  bool GetKeepExtents();
  void KeepExtentsOn() { this->SetKeepExtents(true); }
  void KeepExtentsOff() { this->SetKeepExtents(false); }
  ///@}

  ///@{
  /// Remove the sheets of hexes that the quantisation puts between two chart planes closer than
  /// half a cell (their hexes are as thin as the planes are close), where no chart needs the
  /// sheet and the boundary keeps its topology; with TargetHexCount the scale then grows so that
  /// the mesh keeps about the hexes asked for. Field data `CollapsedLayers` counts them.
  /// Default off.
  void SetCollapseThinLayers(bool value);
  bool GetCollapseThinLayers();
  void CollapseThinLayersOn() { this->SetCollapseThinLayers(true); }
  void CollapseThinLayersOff() { this->SetCollapseThinLayers(false); }
  ///@}

  ///@{
  /// Padding (pillow) layer at the boundary, inserted into the smoothed mesh: 0 Off, 1 On (under
  /// every boundary quad), 2 Automatic (default), 3 Selective (under the charts that have a
  /// polycube edge on a smooth part of the surface, boundary quads less than 40 degrees apart
  /// across it, closed over concave polycube edges). The layer helps where a polycube edge lies on
  /// a smooth part of the surface (hexes with two faces there are flat) and costs quality where
  /// polycube edges follow sharp features. Automatic builds the mesh without a layer, with the
  /// full one and, when it differs, with the selective one, each at PaddingThickness and
  /// SecondPaddingThickness, and keeps the best (fewer inverted hexes, then within the distance
  /// gate, then the higher minimum scaled Jacobian). Field data `Padded`, `PaddedSelectively` and
  /// `PaddingThickness` say which was kept.
  void SetPaddingMode(int mode);
  int GetPaddingMode();
  void SetPaddingModeToOff() { this->SetPaddingMode(0); }
  void SetPaddingModeToOn() { this->SetPaddingMode(1); }
  void SetPaddingModeToAutomatic() { this->SetPaddingMode(2); }
  void SetPaddingModeToSelective() { this->SetPaddingMode(3); }
  ///@}

  ///@{
  /// Padding layer thickness in mean hex edge lengths at each boundary vertex (its inner copy
  /// goes inward by it along the normal of each polycube label of its quads). Default 0.3.
  void SetPaddingThickness(double value);
  double GetPaddingThickness();
  ///@}

  ///@{
  /// Automatic padding builds the full and the selective layer at PaddingThickness and at this
  /// thickness, and keeps the best of all (field data PaddingThickness says which thickness).
  /// Default 0.4; 0: at PaddingThickness only. Otherwise clamped to 0.05-0.45.
  void SetSecondPaddingThickness(double value);
  double GetSecondPaddingThickness();
  ///@}

  ///@{
  /// Selective padding (PaddingMode Selective, and the selective candidate of Automatic) pads the
  /// charts that have a polycube edge whose two boundary quads' normals are less than this many
  /// degrees apart, where a hex with a face on each is nearly flat. Default 40 (0-90).
  void SetSmoothEdgeAngle(double degrees);
  double GetSmoothEdgeAngle();
  ///@}

  ///@{
  /// Smooth vertices (boundary kept on the input surface; moves that lower the local quality are
  /// rejected). Default on.
  void SetSmoothing(bool value);
  bool GetSmoothing();
  void SmoothingOn() { this->SetSmoothing(true); }
  void SmoothingOff() { this->SetSmoothing(false); }
  ///@}

  ///@{
  /// Smoothing iterations. Default 10.
  void SetSmoothingIterations(int value);
  int GetSmoothingIterations();
  ///@}

  ///@{
  /// Sweeps of the worst-hex optimisation that follows the smoothing (vertex moves that raise
  /// the minimum scaled Jacobian of the incident hexes; this is what repairs inverted hexes).
  /// Default 30.
  void SetOptimizationIterations(int value);
  int GetOptimizationIterations();
  ///@}

  ///@{
  /// Extra worst-hex sweeps run only while hexes are still inverted after the regular ones, on
  /// the hexes within two vertex rings of them (meshes without inverted hexes are unchanged);
  /// hexes still inverted after them get up to 60 untangling sweeps (HexSmoothing.h).
  /// Default 100; 0 turns the repair and the untangling off.
  void SetInversionRepairIterations(int value);
  int GetInversionRepairIterations();
  ///@}

  ///@{
  /// Hexes whose scaled Jacobian is below this are optimised. Default 1: every hex (above 0.5
  /// the pass raises the mean; it costs time, 0.5 is the faster choice).
  void SetOptimizationThreshold(double value);
  double GetOptimizationThreshold();
  ///@}

  ///@{
  /// Surface fidelity tolerance, relative to the bounding-box diagonal of the input surface.
  /// Smoothing moves of boundary vertices may not let the deviation of their quads from the
  /// surface (two-sided: quad points to the surface and surface samples to their closest quad)
  /// grow past max(before, tolerance), and the fitting sweeps lower it where it is above.
  /// Default 0.004 (0.4 %); 0 turns the guard and the fitting off.
  void SetFittingTolerance(double value);
  double GetFittingTolerance();
  ///@}

  ///@{
  /// Sweeps of the surface fitting (boundary vertex moves that lower the deviation of their quads
  /// while no incident hex drops below a scaled Jacobian of 0.2, or below its value before when
  /// that is lower). Default 20; 0 keeps only the guard.
  void SetFittingIterations(int value);
  int GetFittingIterations();
  ///@}

  ///@{
  /// After the worst-hex optimisation, fit once more while keeping every incident hex at or
  /// above the worst of them before the move (the minimum scaled Jacobian cannot drop): brings
  /// back quads the repair of inverted hexes pushed off the surface. Default on.
  void SetFinalFitting(bool value);
  bool GetFinalFitting();
  void FinalFittingOn() { this->SetFinalFitting(true); }
  void FinalFittingOff() { this->SetFinalFitting(false); }
  ///@}

  ///@{
  /// Last, the vertices of the hexes below a scaled Jacobian of 0.3 at a polycube corner try the
  /// worst-hex moves once more with the corner itself free to slide on the surface, within the
  /// fitting tolerance: opens the hexes at a corner that lies on a straight crease of the surface
  /// (two collinear edges). It cannot lower the minimum. Default on.
  void SetCornerOptimization(bool value);
  bool GetCornerOptimization();
  void CornerOptimizationOn() { this->SetCornerOptimization(true); }
  void CornerOptimizationOff() { this->SetCornerOptimization(false); }
  ///@}

  ///@{
  /// Quality gates: a mesh passes with at most MaximumInvertedHexes inverted hexes (default 0)
  /// and a certified Hausdorff distance to the input of at most MaximumRelativeHausdorff of the
  /// bounding-box diagonal (default 0.01). A mesh that fails is still the output, with field
  /// data `QualityGatesPassed` = 0, `QualityGateFailures` saying which gate and by how much, and
  /// a warning.
  void SetMaximumInvertedHexes(int value);
  int GetMaximumInvertedHexes();
  void SetMaximumRelativeHausdorff(double value);
  double GetMaximumRelativeHausdorff();
  ///@}

  /// The core options the setters above write (C++ only: for the whole-pipeline mesher and the
  /// `polycube` tool).
  VTK_WRAPEXCLUDE const polycube::HexStageOptions& GetCoreOptions() const { return this->Options; }

protected:
  vtkPolycubeHexExtraction() = default;
  ~vtkPolycubeHexExtraction() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// What the setters above write: the hex stage's options (defaults in HexStage.h).
  polycube::HexStageOptions Options;

private:
  vtkPolycubeHexExtraction(const vtkPolycubeHexExtraction&) = delete;
  void operator=(const vtkPolycubeHexExtraction&) = delete;
};

#endif
