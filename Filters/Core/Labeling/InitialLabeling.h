// InitialLabeling: the first polycube labeling of a surface, by multi-label graph cut.
//
// Energy over labels l_t (0:+X 1:-X 2:+Y 3:-Y 4:+Z 5:-Z):
//   E = sum_t a_t D_t(l_t) + sum_(s,t) w_st [l_s != l_t]
// D_t(l) = fidelity * 100 * (1 - exp(-((n_t . d_l - 1) / 0.2)^2 / 2)) penalises labels far from
// the normal; w_st = compactness * 100 * exp(-((n_s . n_t - 1) / 0.25)^2 / 2) * len_st / mean_len
// makes cuts cheap along sharp edges and expensive across flat regions. a_t = area_t / mean area
// keeps the two terms in proportion on irregular meshes. The Potts term is a metric, so
// alpha-expansion (Boykov, Veksler, Zabih 2001) solves each move exactly with one max-flow.
#pragma once

#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct LabelingOptions
{
  enum class Method
  {
    GraphCut = 0,    // alpha-expansion on the energy above
    ClosestAxis = 1, // each triangle takes the label closest to its normal (baseline)
  };
  Method method = Method::GraphCut;
  double fidelity = 3.0;
  double compactness = 1.0;
  /// Scale the smoothness weight by the shared edge length over the mean edge length.
  bool weightByEdgeLength = true;
  /// Scale the data term by the triangle area over the mean area.
  bool weightByArea = true;
  /// Upper bound on full sweeps over the six labels; expansion stops earlier when a sweep
  /// changes nothing.
  int maximumSweeps = 5;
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
