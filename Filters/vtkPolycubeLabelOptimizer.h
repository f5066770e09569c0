/**
 * @class   vtkPolycubeLabelOptimizer
 * @brief   Immune genetic algorithm (I-GA) that turns a labeling into a valid, low-distortion one.
 *
 * Input: a labeled closed surface (cell array `PolycubeLabel`, e.g. from
 * vtkPolycubeInitialLabeling). Paper Algorithm 1 (He et al. 2024): a population of labelings
 * seeded from the input, fitness w1 Ev + w2 Ew + w3 Ef + w4 Ec (validity energy of the theorem,
 * distortion of a fast surface polycube map, fidelity, compactness), immune sorting that keeps
 * diverse antibodies, mutations aimed at the defects the validity report names, region
 * crossover, an archive of the best. Deterministic for a given Seed whatever NumberOfThreads.
 *
 * Output 0: the optimised surface with `PolycubeLabel` and the classifier's arrays and field
 * data (`ChartId`, `CornerType`, ..., `EnhancedValid`, `ValidityEnergy`, ...), plus field data
 * `OptimizerFitness`, `OptimizerDistortion`, `OptimizerFidelity`, `OptimizerCompactness`,
 * `OptimizerGenerations`, `OptimizerEvaluations`, `OptimizerChangedTriangles`,
 * `OptimizerSeconds`, `OptimizerValid`, `OptimizerTurningBoundaries`, `OptimizerRepairedTriangles`,
 * `OptimizerFacingAwayRepairs`. Output 1 (vtkTable): one row per generation with columns
 * Generation, BestFitness, ValidityEnergy, Distortion, Fidelity, Compactness, Charts, Seconds.
 */
#ifndef vtkPolycubeLabelOptimizer_h
#define vtkPolycubeLabelOptimizer_h

#include "PolycubeFiltersModule.h" // for export macro

#include <vtkPolyDataAlgorithm.h>

#include <string>

class vtkTable;

class POLYCUBEFILTERS_EXPORT vtkPolycubeLabelOptimizer : public vtkPolyDataAlgorithm
{
public:
  static vtkPolycubeLabelOptimizer* New();
  vtkTypeMacro(vtkPolycubeLabelOptimizer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ValidityModes
  {
    ENHANCED = 0,   ///< the validity theorem of He et al. 2024
    TRADITIONAL = 1 ///< PolyCut / Evocube: 3-connected corners, no opposite neighbours, 4+ neighbours
  };

  ///@{
  /// Which solvable space to search: ENHANCED (default) or TRADITIONAL.
  vtkSetClampMacro(ValidityMode, int, ENHANCED, TRADITIONAL);
  vtkGetMacro(ValidityMode, int);
  ///@}

  ///@{
  /// Population size M (default 16) and offspring per generation N (default 24).
  vtkSetClampMacro(PopulationSize, int, 2, 10000);
  vtkGetMacro(PopulationSize, int);
  vtkSetClampMacro(OffspringCount, int, 1, 10000);
  vtkGetMacro(OffspringCount, int);
  ///@}

  ///@{
  /// Generations t at most (default 300); stop after StallGenerations without improvement once
  /// a valid labeling exists (default 15), or InvalidStallGenerations without a lower Ev before
  /// (default 80).
  vtkSetClampMacro(MaximumGenerations, int, 0, 1000000);
  vtkGetMacro(MaximumGenerations, int);
  vtkSetClampMacro(StallGenerations, int, 1, 1000000);
  vtkGetMacro(StallGenerations, int);
  vtkSetClampMacro(InvalidStallGenerations, int, 1, 1000000);
  vtkGetMacro(InvalidStallGenerations, int);
  ///@}

  ///@{
  /// Fitness weights w1 (validity, default 1000), w2 (distortion, 1), w3 (fidelity, 10),
  /// w4 (compactness, 0.05).
  vtkSetClampMacro(ValidityWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ValidityWeight, double);
  vtkSetClampMacro(DistortionWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(DistortionWeight, double);
  vtkSetClampMacro(FidelityWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FidelityWeight, double);
  vtkSetClampMacro(CompactnessWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CompactnessWeight, double);
  ///@}

  ///@{
  /// Mutations per child at most (default 2) and their largest radius in triangle rings
  /// (default 8); probability of crossover (default 0.2).
  vtkSetClampMacro(MaximumMutations, int, 1, 1000);
  vtkGetMacro(MaximumMutations, int);
  vtkSetClampMacro(MaximumMutationRadius, int, 0, 1000);
  vtkGetMacro(MaximumMutationRadius, int);
  vtkSetClampMacro(CrossoverProbability, double, 0.0, 1.0);
  vtkGetMacro(CrossoverProbability, double);
  ///@}

  ///@{
  /// Random seed (default 1): same seed, same labels, whatever the thread count.
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Threads for fitness evaluation; 0 (default) uses the hardware concurrency.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Use the general-valence form of the theorem (V_k, k >= 7). Default off.
  vtkSetMacro(GeneralValence, bool);
  vtkGetMacro(GeneralValence, bool);
  vtkBooleanMacro(GeneralValence, bool);
  ///@}

  ///@{
  /// After the I-GA, relabel next to polycube edges that turn back along their axis (a hairpin
  /// beside a corner, which any map must fold: fandisk), keeping the labeling valid and
  /// realisable. Default on. Field data `OptimizerTurningBoundaries` (left) and
  /// `OptimizerRepairedTriangles`.
  vtkSetMacro(RepairTurningBoundaries, bool);
  vtkGetMacro(RepairTurningBoundaries, bool);
  vtkBooleanMacro(RepairTurningBoundaries, bool);
  ///@}

  ///@{
  /// Then relabel clusters of at least 5 triangles whose label faces away from their normal to
  /// the closest direction, where that keeps the labeling valid and realisable (spot). Default
  /// on. Field data `OptimizerFacingAwayRepairs`.
  vtkSetMacro(RepairFacingAway, bool);
  vtkGetMacro(RepairFacingAway, bool);
  vtkBooleanMacro(RepairFacingAway, bool);
  ///@}

  ///@{
  /// Name of the cell array holding the start labels. Default "PolycubeLabel".
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);
  ///@}

  /// Output 1: the run table.
  vtkTable* GetRunTableOutput();

protected:
  vtkPolycubeLabelOptimizer();
  ~vtkPolycubeLabelOptimizer() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int ValidityMode = ENHANCED;
  int PopulationSize = 16;
  int OffspringCount = 24;
  int MaximumGenerations = 300;
  int StallGenerations = 15;
  int InvalidStallGenerations = 80;
  double ValidityWeight = 1000.0;
  double DistortionWeight = 1.0;
  double FidelityWeight = 10.0;
  double CompactnessWeight = 0.05;
  int MaximumMutations = 2;
  int MaximumMutationRadius = 8;
  double CrossoverProbability = 0.2;
  int Seed = 1;
  int NumberOfThreads = 0;
  bool GeneralValence = false;
  bool RepairTurningBoundaries = true;
  bool RepairFacingAway = true;
  std::string LabelArrayName = "PolycubeLabel";

private:
  vtkPolycubeLabelOptimizer(const vtkPolycubeLabelOptimizer&) = delete;
  void operator=(const vtkPolycubeLabelOptimizer&) = delete;
};

#endif
