// HexSmoother: one run of HexSmoothing::Smooth on one mesh (HexSmoothing.h says what each pass
// does and why).
//
// It holds what the passes share: the boundary structure, the projection targets (the input
// triangles, per label and all, and the initial crease polylines), the surface-fidelity tracker,
// the trial evaluator of the moving vertex and the buffers the sweeps reuse. Every pass moves
// one vertex at a time and keeps a move only when its guards hold, so a pass stopped anywhere
// (the progress callback) leaves a mesh no worse than before it.
#pragma once

#include "HexBoundaryStructure.h"
#include "HexMesh.h"
#include "HexSmoothing.h"
#include "HexSurfaceFidelity.h"
#include "MovingVertexQuality.h"
#include "TriangleClosestPoint.h"
#include "TriangleMesh.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace polycube
{

class HexSmoother
{
public:
  /// Prepares the smoothing of `mesh` by the settings of `options` (`progress`, which may be
  /// empty, and the rings of the inversion repair are passed apart since HexSmoothing keeps them
  /// to itself). `surface` and `labels` as in HexSmoothing::Smooth. The mesh is not changed yet.
  HexSmoother(const HexSmoothing& options, const std::function<bool(double)>& progress, int inversionRepairRings,
    HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels);

  /// Runs the passes in order (corner snapping, Laplacian sweeps, fitting, worst-hex
  /// optimisation with the inversion repair, final fitting) and returns their figures.
  HexSmoothingResult Run();
  /// The corner pass alone (HexSmoothing::SmoothCorners).
  HexSmoothingResult RunCornerPass();

private:
  // The untangling's sweeps at most and the corner value it aims for.
  static constexpr int untangleSweeps = 60;
  static constexpr double untangleTarget = 0.3;
  // The corner pass: its sweeps at most, and the hexes whose vertices it moves.
  static constexpr int cornerSweeps = 30;
  static constexpr double cornerThreshold = 0.3;
  // No early stop for a trial evaluation.
  static constexpr double noBound = -std::numeric_limits<double>::infinity();

  // The passes.
  void SnapCorners();
  void LaplacianSweeps(double startMinimum);
  void Fit(bool final);
  void OptimizeWorstHexes();
  void Untangle();
  void OptimizeCorners();

  // One vertex of a pass; true when it moved.
  bool LaplacianMove(int v, double threshold);
  bool FitVertex(int v, bool final);
  bool OptimizeVertex(int v);
  // The untangling energy of the hexes around v with v at p: over their corners, the squares of
  // how far each corner's scaled Jacobian falls short of untangleTarget (a collapsed corner
  // counts as -1).
  double CornerEnergy(int v, const Eigen::Vector3d& p) const;
  // The candidate positions of the worst-hex optimisation for v at `old`.
  void CollectCandidates(int v, const Eigen::Vector3d& old, double edge, bool fair);

  // Progress after a sweep; false (and info.aborted) when the callback asks to stop.
  bool KeepGoing(double fraction);
  // Whether the Laplacian and worst-hex passes may move v: never a corner, interior and other
  // boundary vertices as the settings say.
  bool IsMovable(int v) const;
  // Whether the worst-hex moves may move v: as IsMovable, and corners during the corner pass.
  bool IsOptimizable(int v) const;
  // The average of v's smoothing neighbours; false when it has none.
  bool NeighbourAverage(int v, Eigen::Vector3d& average) const;
  // `target` moved back onto the surface for boundary vertex v (face vertices onto the triangles
  // of their label, crease vertices onto their initial crease polyline, corners onto the whole
  // surface); interior: `target`.
  Eigen::Vector3d Project(int v, const Eigen::Vector3d& target) const;
  // Minimum and mean scaled Jacobian of the hexes around v; a collapsed edge (exactly 0) counts
  // as worse than any inverted hex, so that no move merges two vertices.
  double IncidentQuality(int v, double& mean) const;
  // PrepareTrials(v), then TrialQuality(p, mean) is IncidentQuality(v, mean) with v at p, bit
  // for bit, for about half the cost. Where the caller rejects the position anyway it stops
  // early and returns -inf: at a hex below `below` (the minimum would be), or when the score
  // minimum + 0.2 mean could not exceed `beat` even if the hexes left were perfect.
  void PrepareTrials(int v);
  double TrialQuality(const Eigen::Vector3d& p, double& mean, double below = noBound, double beat = noBound) const;
  // The mean length of v's hex edges.
  double MeanEdge(int v) const;
  // Active sets of the optimisation passes: a vertex is tried again only if it or one of its hex
  // neighbours moved in the previous sweep.
  bool IsActive(int v, const std::vector<char>& moved) const;

  const HexSmoothing& options;
  const std::function<bool(double)>& progress;
  const int inversionRepairRings;
  HexMesh& mesh;
  const HexBoundaryStructure structure;
  // The positions before smoothing: the crease polylines.
  const std::vector<Eigen::Vector3d> initial;
  const bool useLabels;
  std::array<TriangleClosestPoint, 6> labelTrees;
  TriangleClosestPoint surfaceTree;
  // Surface fidelity on: the guard, the fitting, corner snapping and creases back on the surface.
  const bool guard;
  const double tolerance;
  HexSurfaceFidelity fidelity;
  MovingVertexQuality trials;
  // The 26 lattice directions, normalised.
  std::vector<Eigen::Vector3d> directions;
  std::vector<char> movedBefore, movedNow;
  std::vector<double> quality;
  std::vector<Eigen::Vector3d> candidates;
  std::vector<std::pair<double, int>> ranked;
  HexSmoothingResult info;
  bool cornersMovable = false;
};

} // namespace polycube
