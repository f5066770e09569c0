/**
 * @class   vtkPolycubeInitialLabeling
 * @brief   Labels every triangle of a closed surface with one of six polycube directions.
 *
 * Input: a closed, connected, manifold triangle surface (vtkPolyData). Output: the same surface
 * (oriented outward if it was not) with the cell array `PolycubeLabel` (int, 0:+X 1:-X 2:+Y 3:-Y
 * 4:+Z 5:-Z) and field data `LabelingDataEnergy`, `LabelingSmoothnessEnergy`, `LabelingEnergy`,
 * `NumberOfCharts`, `Genus`, `LabelingSweeps`.
 *
 * Method GraphCut (default) minimises a fidelity + compactness energy by alpha-expansion
 * (Boykov-Kolmogorov max-flow): the data term grows with the angle between the triangle normal
 * and the label axis (weight Fidelity), the smoothness term charges every edge between different
 * labels by how flat the surface is there and by the edge length (weight Compactness). Method
 * ClosestAxis gives every triangle the label closest to its normal (the baseline).
 *
 * Bad input (open, non-manifold, several components, degenerate or non-triangle cells,
 * non-finite coordinates, empty) makes the filter fail with an error naming each defect and
 * its count; the input is never modified.
 */
#ifndef vtkPolycubeInitialLabeling_h
#define vtkPolycubeInitialLabeling_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"    // for VTK_WRAPEXCLUDE

#include "InitialLabeling.h" // for the core options

#include <vtkPolyDataAlgorithm.h>

class POLYCUBEFILTERS_EXPORT vtkPolycubeInitialLabeling : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeInitialLabeling* New();
  vtkTypeMacro(vtkPolycubeInitialLabeling, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LabelingMethod
  {
    GRAPH_CUT = 0,
    CLOSEST_AXIS = 1
  };

  ///@{
  /// Labeling method: GRAPH_CUT (default) or CLOSEST_AXIS.
  void SetMethod(int method);
  int GetMethod();
  void SetMethodToGraphCut() { this->SetMethod(GRAPH_CUT); }
  void SetMethodToClosestAxis() { this->SetMethod(CLOSEST_AXIS); }
  ///@}

  ///@{
  /// Weight of the data term (closeness of labels to normals). Default 3.
  void SetFidelity(double value);
  double GetFidelity();
  ///@}

  ///@{
  /// Weight of the smoothness term (fewer, rounder charts). Default 1.
  void SetCompactness(double value);
  double GetCompactness();
  ///@}

  ///@{
  /// Scale each edge's smoothness cost by its length over the mean edge length. Default on.
  void SetWeightByEdgeLength(bool value);
  bool GetWeightByEdgeLength();
  void WeightByEdgeLengthOn() { this->SetWeightByEdgeLength(true); }
  void WeightByEdgeLengthOff() { this->SetWeightByEdgeLength(false); }
  ///@}

  ///@{
  /// Scale each triangle's data cost by its area over the mean area. Default on.
  void SetWeightByArea(bool value);
  bool GetWeightByArea();
  void WeightByAreaOn() { this->SetWeightByArea(true); }
  void WeightByAreaOff() { this->SetWeightByArea(false); }
  ///@}

  ///@{
  /// Upper bound on alpha-expansion sweeps over the six labels. Default 5.
  void SetMaximumSweeps(int value);
  int GetMaximumSweeps();
  ///@}

  /// The core options the setters above write (C++ only: for the whole-pipeline mesher and the
  /// `polycube` tool).
  VTK_WRAPEXCLUDE const polycube::LabelingOptions& GetCoreOptions() const { return this->Options; }

protected:
  vtkPolycubeInitialLabeling();
  ~vtkPolycubeInitialLabeling() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;


  /// What the setters above write: the labeling's options (defaults in InitialLabeling.h).
  polycube::LabelingOptions Options;

private:
  vtkPolycubeInitialLabeling(const vtkPolycubeInitialLabeling&) = delete;
  void operator=(const vtkPolycubeInitialLabeling&) = delete;
};

#endif
