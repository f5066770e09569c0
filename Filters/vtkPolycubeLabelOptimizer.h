/**
 * @class   vtkPolycubeLabelOptimizer
 * @brief   Immune genetic algorithm (I-GA) that turns a labeling into a valid, low-distortion one.
 *
 * Input: a labeled closed surface (cell array `PolycubeLabel`, e.g. from
 * vtkPolycubeInitialLabeling). Paper Algorithm 1 (He et al. 2024): a population of labelings
 * seeded from the input, fitness w1 Ev + w2 Ew + w3 Ef + w4 Ec (validity energy of the theorem,
 * distortion of a fast surface polycube map, fidelity, compactness), immune sorting that keeps
 * diverse antibodies, mutations aimed at the defects the validity report names, region
 * crossover, an archive of the best. The distortion term Ew is not evaluated during the search
 * (it counts as 0 there): it picks the winner among the archived valid labelings at the end.
 * After the search two repairs run on the winner, each kept only when the labeling stays valid:
 * polycube edges that turn back along their axis are straightened (RepairTurningBoundaries) and
 * clusters of triangles labeled against their normal are relabeled (RepairFacingAway); a third,
 * off by default, cuts steps into charts that overlap themselves along their axis
 * (RepairChartOverlaps).
 * A surface of more than 1.5 x ProxyTriangles triangles is searched on a proxy of about
 * ProxyTriangles triangles (the surface remeshed, features kept) and the result carried back
 * and checked on the surface, so the search's cost follows the shape, not the tessellation.
 * Deterministic for a given Seed whatever NumberOfThreads.
 *
 * Output 0: the optimised surface with `PolycubeLabel` and the classifier's arrays and field
 * data (`ChartId`, `CornerType`, ..., `EnhancedValid`, `ValidityEnergy`, ...), plus field data
 * `OptimizerFitness`, `OptimizerDistortion`, `OptimizerStartDistortion` (Ew of the input
 * labeling), `OptimizerFidelity`, `OptimizerCompactness`, `OptimizerGenerations`,
 * `OptimizerRestarts`, `OptimizerEvaluations`, `OptimizerChangedTriangles`, `OptimizerSeconds`,
 * `OptimizerValid`, `OptimizerTurningBoundaries`, `OptimizerRepairedTriangles`,
 * `OptimizerFacingAwayRepairs`, `OptimizerOverlapSteps`, `OptimizerOverlappingCharts`,
 * `OptimizerProxyTriangles`, `OptimizerProxyGenerations`, and
 * `OptimizerOperators` (one 4-component tuple per I-GA operator, named in
 * `OptimizerOperatorNames`: children, kept, validity drops, best validity drops).
 * Output 1 (vtkTable): one row per generation with columns
 * Generation, BestFitness, ValidityEnergy, Distortion, Fidelity, Compactness, Charts, Seconds,
 * then per operator "Children: NAME", "Kept: NAME", "ValidityDrops: NAME" and
 * "BestValidityDrops: NAME" for that generation's children (summed over the rows:
 * OptimizerOperators).
 */
#ifndef vtkPolycubeLabelOptimizer_h
#define vtkPolycubeLabelOptimizer_h

#include "PolycubeFiltersModule.h" // for export macro
#include "vtkWrappingHints.h"    // for VTK_WRAPEXCLUDE
#include "PolycubeArrayNames.h"

#include "LabelOptimizer.h" // for the core options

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
  void SetValidityMode(int mode);
  int GetValidityMode();
  ///@}

  ///@{
  /// Population size M (default 16) and offspring per generation N (default 24).
  void SetPopulationSize(int value);
  int GetPopulationSize();
  void SetOffspringCount(int value);
  int GetOffspringCount();
  ///@}

  ///@{
  /// Generations t at most (default 300); stop after StallGenerations without improvement once
  /// a valid labeling exists (default 15), or InvalidStallGenerations without a lower Ev before
  /// (default 80). A search for validity that stalls starts again from its best labeling with a
  /// new population, at most Restarts times (default 3), each restart stopping after
  /// RestartStallGenerations without a lower Ev (default 40).
  void SetMaximumGenerations(int value);
  int GetMaximumGenerations();
  void SetStallGenerations(int value);
  int GetStallGenerations();
  void SetInvalidStallGenerations(int value);
  int GetInvalidStallGenerations();
  void SetRestarts(int value);
  int GetRestarts();
  void SetRestartStallGenerations(int value);
  int GetRestartStallGenerations();
  ///@}

  ///@{
  /// Fitness weights w1 (validity, default 1000), w2 (distortion, 1), w3 (fidelity, 10),
  /// w4 (compactness, 0.05). Measured (Documentation/results.md, "The fitness weights"):
  /// fidelity 30 holds the labels so close to the normals that rocker-arm gets no valid
  /// labeling for two seeds of three; a third or three times w3 or w4 moves the meshes either way.
  void SetValidityWeight(double value);
  double GetValidityWeight();
  void SetDistortionWeight(double value);
  double GetDistortionWeight();
  void SetFidelityWeight(double value);
  double GetFidelityWeight();
  void SetCompactnessWeight(double value);
  double GetCompactnessWeight();
  ///@}

  ///@{
  /// Whether Ew counts while the population evolves, as in the paper's fitness (every valid
  /// child that can enter the population gets the surface polycube map of a coarse remeshing of
  /// about 5,000 triangles; the labeling returned, its exact Ew); off, Ew only chooses among the
  /// archived valid labelings at the end. Default off: on the bundled models it lowers Ew at 0.9
  /// to 1.5 times the optimiser's time, but the hex meshes of seeds 1-5 come out better in as
  /// many runs as worse.
  void SetDistortionInSearch(bool value);
  bool GetDistortionInSearch();
  void DistortionInSearchOn() { this->SetDistortionInSearch(true); }
  void DistortionInSearchOff() { this->SetDistortionInSearch(false); }
  ///@}

  ///@{
  /// Mutations per child at most (default 2) and their largest radius in triangle rings
  /// (default 8); probability of crossover (default 0.2).
  void SetMaximumMutations(int value);
  int GetMaximumMutations();
  void SetMaximumMutationRadius(int value);
  int GetMaximumMutationRadius();
  void SetCrossoverProbability(double value);
  double GetCrossoverProbability();
  ///@}

  /**
   * Probability that a mutation merges the two V5 corners of a short polycube edge into one
   * 4-connected V6 (the only move that builds a V6). Default 0 (off).
   */
  void SetCornerMergeProbability(double value);
  double GetCornerMergeProbability();

  ///@{
  /// Random seed (default 1): same seed, same labels, whatever the thread count.
  void SetSeed(int seed);
  int GetSeed();
  ///@}

  ///@{
  /// Threads for fitness evaluation; 0 (default) uses the hardware concurrency.
  void SetNumberOfThreads(int value);
  int GetNumberOfThreads();
  ///@}

  ///@{
  /// Also require what the deformation needs beyond the theorem (all six labels, no opposite
  /// labels across an edge, every chart bordering both other axes, no flattened triangle): each
  /// defect counts as one unit of the validity term. Default on; off, the theorem alone decides,
  /// and the deformation refuses what it cannot realise (Documentation/Method.md).
  void SetRequireRealisable(bool value);
  bool GetRequireRealisable();
  void RequireRealisableOn() { this->SetRequireRealisable(true); }
  void RequireRealisableOff() { this->SetRequireRealisable(false); }
  ///@}

  ///@{
  /// Use the general-valence form of the theorem (V_k, k >= 7). Default off.
  void SetGeneralValence(bool value);
  bool GetGeneralValence();
  void GeneralValenceOn() { this->SetGeneralValence(true); }
  void GeneralValenceOff() { this->SetGeneralValence(false); }
  ///@}

  ///@{
  /// After the I-GA, relabel next to polycube edges that turn back along their axis (a hairpin
  /// beside a corner, which any map must fold: fandisk), keeping the labeling valid and
  /// realisable. Default on. Field data `OptimizerTurningBoundaries` (left) and
  /// `OptimizerRepairedTriangles`.
  void SetRepairTurningBoundaries(bool value);
  bool GetRepairTurningBoundaries();
  void RepairTurningBoundariesOn() { this->SetRepairTurningBoundaries(true); }
  void RepairTurningBoundariesOff() { this->SetRepairTurningBoundaries(false); }
  ///@}

  ///@{
  /// Then relabel clusters of at least 5 triangles whose label faces away from their normal to
  /// the closest direction, where that keeps the labeling valid and realisable (spot). Default
  /// on. Field data `OptimizerFacingAwayRepairs`.
  void SetRepairFacingAway(bool value);
  bool GetRepairFacingAway();
  void RepairFacingAwayOn() { this->SetRepairFacingAway(true); }
  void RepairFacingAwayOff() { this->SetRepairFacingAway(false); }
  ///@}

  ///@{
  /// Then cut steps into the charts that overlap themselves along their axis by at least 2 % of
  /// the diagonal (the top of a helical ramp, which the map would flatten onto itself): the
  /// triangles where a chart's height crosses the middle of its two layers take the label of
  /// the direction the surface descends in, where that keeps the labeling valid and realisable.
  /// Default off (the pipeline's retries turn it on where such a labeling failed). Field data
  /// `OptimizerOverlapSteps`; `OptimizerOverlappingCharts` counts the charts of the output
  /// that still overlap themselves, whether or not this is on.
  void SetRepairChartOverlaps(bool value);
  bool GetRepairChartOverlaps();
  void RepairChartOverlapsOn() { this->SetRepairChartOverlaps(true); }
  void RepairChartOverlapsOff() { this->SetRepairChartOverlaps(false); }
  ///@}

  ///@{
  /// Triangles of the proxy a large surface is searched on (default 20000): a surface of more
  /// than 1.5 times this many is remeshed to about this many, the search runs there and its
  /// labeling is carried back and checked on the surface (when it is not valid there, a short
  /// search near its defects that keeps the proxy's charts, and only when that fails one over
  /// the whole surface). 0 searches on the surface itself. Field data
  /// `OptimizerProxyTriangles` (0 when no proxy was used) and `OptimizerProxyGenerations`.
  void SetProxyTriangles(int value);
  int GetProxyTriangles();
  ///@}

  ///@{
  /// Name of the cell array holding the start labels. Default "PolycubeLabel".
  vtkSetStdStringFromCharMacro(LabelArrayName);
  vtkGetCharFromStdStringMacro(LabelArrayName);
  ///@}

  /// Output 1: the run table.
  vtkTable* GetRunTableOutput();

  /// The core options the setters above write (C++ only: for the whole-pipeline mesher and the
  /// `polycube` tool).
  VTK_WRAPEXCLUDE const polycube::LabelOptimizer::Options& GetCoreOptions() const { return this->Options; }

protected:
  vtkPolycubeLabelOptimizer();
  ~vtkPolycubeLabelOptimizer() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string LabelArrayName = polycube::names::PolycubeLabel;
  /// What the setters above write: the optimiser's options (defaults in LabelOptimizer.h).
  polycube::LabelOptimizer::Options Options;

private:
  vtkPolycubeLabelOptimizer(const vtkPolycubeLabelOptimizer&) = delete;
  void operator=(const vtkPolycubeLabelOptimizer&) = delete;
};

#endif
