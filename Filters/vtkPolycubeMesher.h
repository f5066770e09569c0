/**
 * @class   vtkPolycubeMesher
 * @brief   The whole pipeline in one filter: a closed triangle surface in, a hex mesh that
 *          passes the quality gates out -- or the closest one, with the reason it does not.
 *
 * Runs the core's searching pipeline (PipelineSearch.h), the same one `polycube run` uses:
 * labeling, I-GA optimisation, deformation and hex extraction with the stages' defaults; when a
 * stage fails or the mesh misses a quality gate, it retries (remeshed for CAD exports; when the
 * mesh is too far from the surface, the labeling searched again with the shape kept there, thin
 * layers collapsed and twice the hexes; other seeds) within TimeBudget seconds
 * and keeps the best attempt. The stage filters expose every option of each stage; this filter
 * exposes the ones that matter for a whole run.
 *
 * Output 0: the hex mesh, as vtkPolycubeHexExtraction writes it (ScaledJacobian, ...,
 * QualityGatesPassed, QualityGateFailures), plus field data `BestAttempt`, `Attempts`,
 * `PolycubeAxes` and `AxesTurnedDegrees` (AutomaticAxes).
 * Output 1: the best attempt's optimised labeling, as vtkPolycubeLabelOptimizer writes it, with
 * `PolycubeAxes` and `AxesTurnedDegrees`.
 * Output 2 (vtkTable): one row per attempt: Attempt, Change, Meshed, Passed, Seconds, Hexes,
 * InvertedHexes, MinScaledJacobian, RelativeHausdorffDistance, Message.
 * When no attempt makes a mesh, the filter fails with the best attempt's stage and reason.
 */
#ifndef vtkPolycubeMesher_h
#define vtkPolycubeMesher_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"      // for VTK_WRAPEXCLUDE

#include "PipelineSearch.h" // for the core options

#include <vtkUnstructuredGridAlgorithm.h>

class vtkPolyData;
class vtkTable;

class POLYCUBEFILTERS_EXPORT vtkPolycubeMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPolycubeMesher* New();
  vtkTypeMacro(vtkPolycubeMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Remesh the surface first (CAD exports with long thin triangles). Default off; the search
  /// remeshes on its own when the input looks like one and the first attempt fails.
  void SetRemesh(bool value);
  bool GetRemesh();
  void RemeshOn() { this->SetRemesh(true); }
  void RemeshOff() { this->SetRemesh(false); }
  ///@}

  ///@{
  /// Approximate number of hexes wanted. Default 3000.
  void SetTargetHexCount(int value);
  int GetTargetHexCount();
  ///@}

  ///@{
  /// Random seed of the I-GA (the retries use the next seeds). Default 1.
  void SetSeed(int seed);
  int GetSeed();
  ///@}

  ///@{
  /// Seconds the run and its retries may take; 0 (default): 120 s per 20,000 triangles, at
  /// least 120 s. A stage still running when it is used up stops.
  void SetTimeBudget(double seconds);
  double GetTimeBudget();
  ///@}

  ///@{
  /// Attempts at most (1: no retries). Default 6.
  void SetMaximumAttempts(int value);
  int GetMaximumAttempts();
  ///@}

  ///@{
  /// Turn a model lying at an angle to its axes into the frame a polycube fits best before
  /// meshing, and the outputs back (AxisFrame.h: the given frame is kept when within 2 % of the
  /// best one's area-weighted L1 norm of the normals). Default on. The labels then name the axes
  /// of that frame: field data PolycubeAxes gives them in the input's coordinates.
  void SetAutomaticAxes(bool value);
  bool GetAutomaticAxes();
  void AutomaticAxesOn() { this->SetAutomaticAxes(true); }
  void AutomaticAxesOff() { this->SetAutomaticAxes(false); }
  ///@}

  ///@{
  /// Quality gates (as on vtkPolycubeHexExtraction): inverted hexes allowed (default 0) and the
  /// largest certified Hausdorff distance to the input over its bounding-box diagonal (default
  /// 0.01).
  void SetMaximumInvertedHexes(int value);
  int GetMaximumInvertedHexes();
  void SetMaximumRelativeHausdorff(double value);
  double GetMaximumRelativeHausdorff();
  ///@}

  /// Output 1: the best attempt's optimised labeling.
  vtkPolyData* GetLabelingOutput();
  /// Output 2: the attempts.
  vtkTable* GetAttemptsOutput();

  /// The core options the setters above write (C++ only).
  VTK_WRAPEXCLUDE const polycube::PipelineOptions& GetPipelineOptions() const { return this->Pipeline; }
  VTK_WRAPEXCLUDE const polycube::SearchOptions& GetSearchOptions() const { return this->Search; }

protected:
  vtkPolycubeMesher();
  ~vtkPolycubeMesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// What the setters above write (defaults in the core's Options structs).
  polycube::PipelineOptions Pipeline;
  polycube::SearchOptions Search;

private:
  vtkPolycubeMesher(const vtkPolycubeMesher&) = delete;
  void operator=(const vtkPolycubeMesher&) = delete;
};

#endif
