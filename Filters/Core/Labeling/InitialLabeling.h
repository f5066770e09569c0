// InitialLabeling: the first polycube labeling of a surface, by multi-label graph cut.
//
// Minimises the labeling energy of LabelingEnergy.h (data term from the angle between normal and
// label axis, Potts smoothness term from neighbouring normals) over the whole surface. The Potts
// term is a metric, so alpha-expansion (Boykov, Veksler, Zabih 2001) solves each move exactly
// with one max-flow.
#pragma once

#include "LabelingEnergy.h"
#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct LabelingOptions
{
  enum class Method
  {
    GraphCut = 0,    // alpha-expansion on the labeling energy
    ClosestAxis = 1, // each triangle takes the label closest to its normal (baseline)
  };
  Method method = Method::GraphCut;
  /// Weights of the data and smoothness terms (see LabelingEnergy.h).
  double fidelity = 3.0;
  double compactness = 1.0;
  /// Scale the smoothness weight by the shared edge length over the mean edge length.
  bool weightByEdgeLength = true;
  /// Scale the data term by the triangle area over the mean area.
  bool weightByArea = true;
  /// Upper bound on full sweeps over the six labels; expansion stops earlier when a sweep
  /// changes nothing.
  int maximumSweeps = 5;

  /// The energy's weights among these options.
  LabelingWeights Weights() const
  {
    LabelingWeights weights;
    weights.fidelity = this->fidelity;
    weights.compactness = this->compactness;
    weights.weightByArea = this->weightByArea;
    weights.weightByEdgeLength = this->weightByEdgeLength;
    return weights;
  }
};

struct LabelingResult
{
  std::vector<int> labels;
  double dataEnergy = 0;
  double smoothnessEnergy = 0;
  double TotalEnergy() const { return this->dataEnergy + this->smoothnessEnergy; }
  int sweeps = 0;
  int expansionMoves = 0;
};

class InitialLabeling
{
public:
  /// Labels every triangle. The mesh must be closed, manifold and outward with adjacency built
  /// (see MeshValidator::CheckAndOrient).
  static LabelingResult Compute(const TriangleMesh& mesh, const LabelingOptions& options);

  /// Data and smoothness energies of any labeling under the given options.
  static void EvaluateEnergy(const TriangleMesh& mesh, const LabelingOptions& options,
    const std::vector<int>& labels, double& dataEnergy, double& smoothnessEnergy);

  /// One alpha-expansion move from `labels` (public so that tests can compare it with a brute
  /// force over all 2^n expansion moves). Returns whether any label changed.
  static bool ExpansionMove(const TriangleMesh& mesh, const LabelingOptions& options, int alpha,
    std::vector<int>& labels);
};

} // namespace polycube
