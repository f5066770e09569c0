/**
 * @class   vtkPolycubeCornerClassifier
 * @brief   Charts, boundary loops and corners of a polycube labeling, and its validity.
 *
 * Input: a labeled closed surface (cell array `PolycubeLabel`, or LabelArrayName). Evaluates
 * the validity theorem of He et al. (IMR 2024) and the traditional PolyCut/Evocube criterion
 * beside it.
 *
 * Output 0, the surface: cell array `ChartId`; point arrays `CornerType` (0 none, 3/5/6 for
 * V3/V5/V6, k >= 7 with GeneralValence, -1 error vertex), `CornerConnectivity` (polycube edges
 * at the corner) and `TurningPoint` (1 where a polycube edge stops being monotone along its
 * axis); field data `nV3 nV5 nV6 nV6Connectivity3 nV6Connectivity4 nV6Connectivity6
 * nErrorVertices nTurningPoints Genus NumberOfCharts NumberOfLoops NumberOfCorners Condition1 Condition2
 * Condition3 EnhancedValid TraditionalValid InvalidityScore ValidityEnergy` and the string array
 * `ValidityFailures` (one sentence per failing condition).
 *
 * Output 1, the boundary loops as closed polylines, with cell data `ChartId`, `PolycubeLabel`,
 * `LoopDelta` (+1 outer, -1 inner), `T1` `T2` `T3` `T4` and `LoopResidual`
 * = n(T1) - n(T3) - 2 n(T4) - 4 delta.
 *
 * Output 2, the corners as vertices with point data `CornerType` and `CornerConnectivity`
 * (for glyphs).
 *
 * Bad surfaces and labelings (missing array, wrong number of components, non-integer or
 * out-of-range values) make the filter fail with a message naming the defect and its count.
 */
#ifndef vtkPolycubeCornerClassifier_h
#define vtkPolycubeCornerClassifier_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"    // for VTK_WRAPEXCLUDE
#include "PolycubeArrayNames.h"

#include "ValidityChecker.h" // for the core options

#include <vtkPolyDataAlgorithm.h>

#include <string>

class POLYCUBEFILTERS_EXPORT vtkPolycubeCornerClassifier : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeCornerClassifier* New();
  vtkTypeMacro(vtkPolycubeCornerClassifier, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Classify vertices with 5 or 7+ chart sectors as V_k and use the general count
  /// sum_k (4 - k) n(V_k) = 8 - 8g (off by default: the paper's V3/V5/V6 form).
  void SetGeneralValence(bool value);
  bool GetGeneralValence();
  void GeneralValenceOn() { this->SetGeneralValence(true); }
  void GeneralValenceOff() { this->SetGeneralValence(false); }
  ///@}

  ///@{
  /// Name of the cell array holding the labels. Default "PolycubeLabel".
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);
  ///@}

  /// The three outputs (surface, loops, corners).
  vtkPolyData* GetLoopsOutput();
  vtkPolyData* GetCornersOutput();

  /// The core options the setters above write (C++ only: for the whole-pipeline mesher and the
  /// `polycube` tool).
  VTK_WRAPEXCLUDE const polycube::ValidityChecker::Options& GetCoreOptions() const { return this->Options; }

protected:
  vtkPolycubeCornerClassifier();
  ~vtkPolycubeCornerClassifier() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string LabelArrayName = polycube::names::PolycubeLabel;
  /// What the setters above write: the classifier's options (defaults in ValidityChecker.h).
  polycube::ValidityChecker::Options Options;

private:
  vtkPolycubeCornerClassifier(const vtkPolycubeCornerClassifier&) = delete;
  void operator=(const vtkPolycubeCornerClassifier&) = delete;
};

#endif
