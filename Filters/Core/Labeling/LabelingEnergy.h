// LabelingEnergy: the polycube labeling energy that both graph cuts minimise, InitialLabeling
// over the whole surface and LocalGraphCut over a band of it (so a band the optimiser re-solves
// keeps the balance of the start labeling).
//
// Energy over labels l_t (0:+X 1:-X 2:+Y 3:-Y 4:+Z 5:-Z):
//   E = sum_t a_t D_t(l_t) + sum_(s,t) w_st [l_s != l_t]
// D_t(l) = fidelity * 100 * (1 - exp(-((n_t . d_l - 1) / 0.2)^2 / 2)) penalises labels far from
// the normal; w_st = compactness * 100 * exp(-((n_s . n_t - 1) / 0.25)^2 / 2) * len_st / mean_len
// makes cuts cheap along sharp edges and expensive across flat regions. a_t = area_t / mean area
// keeps the two terms in proportion on irregular meshes. Both normalisations can be switched off
// (a_t = 1, len_st / mean_len = 1).
#pragma once

#include "Labels.h"
#include "TriangleMesh.h"

#include <array>
#include <cmath>
#include <vector>

namespace polycube
{

/// The weights of the labeling energy; the defaults are InitialLabeling's.
struct LabelingWeights
{
  double fidelity = 3.0;
  double compactness = 1.0;
  /// Scale the data term by the triangle area over the mean area.
  bool weightByArea = true;
  /// Scale the smoothness weight by the shared edge length over the mean edge length.
  bool weightByEdgeLength = true;
};

/// The terms of the energy on one mesh, computed once: the data cost of every label on every
/// triangle and the smoothness weight of every edge.
struct LabelingEnergy
{
  /// Both terms are scaled by this, so that weights near 1 give costs far above round-off.
  static constexpr double termScale = 100.0;
  /// Width of the data term's Gaussian in n . d_l - 1: a label 40 degrees from the normal costs
  /// half the full weight, one 60 degrees away 96 % of it.
  static constexpr double dataWidth = 0.2;
  /// Width of the smoothness Gaussian in n_s . n_t - 1: a cut across a 45-degree edge costs half
  /// the full weight, across a 60-degree edge 14 % of it.
  static constexpr double smoothnessWidth = 0.25;

  /// a_t D_t(l) for a label whose direction makes cosine `normalDotLabel` with the normal.
  static double DataCost(double normalDotLabel, double fidelity, double areaWeight)
  {
    const double x = (normalDotLabel - 1.0) / dataWidth;
    return areaWeight * fidelity * termScale * (1.0 - std::exp(-0.5 * x * x));
  }

  /// w_st before the edge-length factor, for neighbours whose normals make cosine `normalDot`.
  static double SmoothnessWeight(double normalDot, double compactness)
  {
    const double x = (normalDot - 1.0) / smoothnessWidth;
    return compactness * termScale * std::exp(-0.5 * x * x);
  }

  /// Computes the terms of `mesh` (adjacency built).
  LabelingEnergy(const TriangleMesh& mesh, const LabelingWeights& weights);

  /// a_t D_t(l), per triangle t and label l.
  std::vector<std::array<double, NumberOfLabels>> data;
  /// w_st per mesh edge; 0 on edges that do not join exactly two triangles.
  std::vector<double> edgeWeight;
};

} // namespace polycube
