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
  vtkSetClampMacro(Method, int, GRAPH_CUT, CLOSEST_AXIS);
  vtkGetMacro(Method, int);
  void SetMethodToGraphCut() { this->SetMethod(GRAPH_CUT); }
  void SetMethodToClosestAxis() { this->SetMethod(CLOSEST_AXIS); }
  ///@}

  ///@{
  /// Weight of the data term (closeness of labels to normals). Default 3.
  vtkSetClampMacro(Fidelity, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Fidelity, double);
  ///@}

  ///@{
  /// Weight of the smoothness term (fewer, rounder charts). Default 1.
  vtkSetClampMacro(Compactness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Compactness, double);
  ///@}

  ///@{
  /// Scale each edge's smoothness cost by its length over the mean edge length. Default on.
  vtkSetMacro(WeightByEdgeLength, bool);
  vtkGetMacro(WeightByEdgeLength, bool);
  vtkBooleanMacro(WeightByEdgeLength, bool);
  ///@}

  ///@{
  /// Scale each triangle's data cost by its area over the mean area. Default on.
  vtkSetMacro(WeightByArea, bool);
  vtkGetMacro(WeightByArea, bool);
  vtkBooleanMacro(WeightByArea, bool);
  ///@}

  ///@{
  /// Upper bound on alpha-expansion sweeps over the six labels. Default 5.
  vtkSetClampMacro(MaximumSweeps, int, 1, 100);
  vtkGetMacro(MaximumSweeps, int);
  ///@}

protected:
  vtkPolycubeInitialLabeling();
  ~vtkPolycubeInitialLabeling() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = GRAPH_CUT;
  double Fidelity = 3.0;
  double Compactness = 1.0;
  bool WeightByEdgeLength = true;
  bool WeightByArea = true;
  int MaximumSweeps = 5;

private:
  vtkPolycubeInitialLabeling(const vtkPolycubeInitialLabeling&) = delete;
  void operator=(const vtkPolycubeInitialLabeling&) = delete;
};

#endif
