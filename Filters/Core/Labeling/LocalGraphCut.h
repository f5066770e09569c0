// LocalGraphCut: multi-label graph cut (alpha-expansion) on a band of triangles, the others
// fixed; the I-GA's mutation that changes a region the way the graph-cut start labeling would.
//
// Energy: the labeling energy of LabelingEnergy.h (area and edge-length normalisations on), so
// that an untouched region keeps the start labeling's balance, written for the band:
//   E = sum_t a_t D_t(l_t) + s sum_(p,q) w_pq V(l_p, l_q)
// s is a per-call compactness scale. V is 0 for equal labels, 1 for different ones and
// `oppositePenalty` for opposite ones (>= 1). A label a triangle may not take costs
// `forbiddenCost`. Edges from the band to fixed triangles become unary terms. Where a move's
// pairwise term is not submodular (opposite penalty above 2), it is truncated: the move may be
// less than optimal but never raises the energy of the band.
#pragma once

#include "TriangleMesh.h"

#include <array>
#include <memory>
#include <vector>

namespace maxflow
{
template <typename captype, typename tcaptype, typename flowtype>
class Graph;
}

namespace polycube
{

class LocalGraphCut
{
public:
  struct Options
  {
    /// Weights of the data and smoothness terms (defaults: InitialLabeling's); give the ones the
    /// start labeling was made with.
    double fidelity = 3.0;
    double compactness = 1.0;
    /// Multiple of the edge weight charged for opposite labels across an edge.
    double oppositePenalty = 1.0;
    /// Full sweeps over the candidate labels (stops earlier when a sweep changes nothing).
    int maximumSweeps = 2;
  };

  /// Per-call buffers; one per thread (Solve itself only reads the LocalGraphCut).
  struct Scratch
  {
    Scratch();
    ~Scratch(); // out of line: the max-flow graph type is complete only in the .cpp
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    std::vector<int> localIndex; // triangle -> index in the band, -1 outside
    std::vector<int> current;
    std::vector<int> candidate;
    std::unique_ptr<maxflow::Graph<double, double, double>> graph;
    int nodeCapacity = 0;
    int edgeCapacity = 0;
  };

  LocalGraphCut() = default;
  /// Precomputes the data and smoothness terms of the mesh (adjacency built).
  LocalGraphCut(const TriangleMesh& mesh, const Options& options);

  /// Data cost of label l on triangle t.
  double DataCost(int t, int l) const { return this->data[t][l]; }

  /// Relabels the triangles of `band` (distinct ids) by alpha-expansion over the labels of
  /// `labelMask` (bit l: label l may be used); triangles outside the band keep their labels.
  /// `forbidden[i]` (same length as band, or empty) is a mask of labels band[i] may not take.
  /// Labels currently in the band that are not in labelMask may stay where the cut prefers.
  /// `compactnessScale` multiplies every edge weight for this call. Returns the number of band
  /// triangles whose label changed.
  int Solve(std::vector<int>& labels, const std::vector<int>& band, unsigned labelMask,
    const std::vector<unsigned char>& forbidden, double compactnessScale, Scratch& scratch) const;

  /// Energy of the band under the call's parameters (for tests): data of band triangles and
  /// smoothness of every edge with at least one band triangle.
  double BandEnergy(const std::vector<int>& labels, const std::vector<int>& band,
    const std::vector<unsigned char>& forbidden, double compactnessScale, Scratch& scratch) const;

  /// Cost added for a forbidden label.
  static constexpr double forbiddenCost = 1e9;

private:
  class BandSolver;

  double Pair(int a, int b) const;
  /// Sizes the scratch buffers and the max-flow graph for a band of `bandSize` triangles.
  void PrepareScratch(int bandSize, Scratch& scratch) const;

  const TriangleMesh* mesh = nullptr;
  Options options;
  std::vector<std::array<double, 6>> data;
  std::vector<std::array<double, 3>> weight; // per triangle edge k
};

} // namespace polycube
