// HexSmoothing: quality-guarded Laplacian smoothing of a hex mesh that keeps its boundary on the
// input surface.
//
// The boundary structure comes from HexMesh::polycubePoints: each boundary quad gets the label of
// its polycube normal; a boundary vertex with one label is a face vertex, with two a crease
// vertex, with three or more (or a crease vertex without exactly two crease neighbours) a corner,
// which stays fixed. Per sweep every free vertex moves by Relaxation x (neighbour average -
// position), over hex edges for interior vertices, boundary edges for face vertices, crease edges
// for crease vertices. Face vertices are then projected to the closest point of the input
// triangles (of their own label when labels are given); crease vertices to the closest point of
// their initial crease polyline (the two initial segments at the vertex). A move is kept only if
// every incident hex keeps a scaled Jacobian >= the mesh minimum at the start of the sweep and
// > 0, so the minimum never decreases and no hex inverts.
// Then a worst-hex optimisation: each movable vertex of a hex whose scaled Jacobian is below a
// threshold tries moves towards its neighbour average and along the 26 lattice directions (at
// 0.2, 0.05 and 0.01 of its mean edge length), projected as above, and keeps the one that best
// raises the minimum scaled Jacobian of its incident hexes (plus 0.2 x their mean; the minimum
// never drops). This also repairs inverted hexes, which the Laplacian pass cannot move.
#pragma once

#include "HexMesh.h"
#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct HexSmoothingResult
{
  double minimumBefore = 0.0, meanBefore = 0.0;
  double minimumAfter = 0.0, meanAfter = 0.0;
  int acceptedMoves = 0, rejectedMoves = 0;
  int faceVertices = 0, creaseVertices = 0, cornerVertices = 0, interiorVertices = 0;
  int sweeps = 0;
  int optimizedMoves = 0;     ///< accepted moves of the worst-hex optimisation
  int optimizationSweeps = 0; ///< its sweeps
};

class HexSmoothing
{
public:
  /// Number of sweeps over the vertices (default 10).
  void SetIterations(int n) { this->iterations = n; }
  int GetIterations() const { return this->iterations; }
  /// Fraction of the step to the neighbour average (default 0.5).
  void SetRelaxation(double r) { this->relaxation = r; }
  double GetRelaxation() const { return this->relaxation; }
  /// Smooth interior vertices / boundary vertices (both on by default).
  void SetSmoothInterior(bool on) { this->smoothInterior = on; }
  bool GetSmoothInterior() const { return this->smoothInterior; }
  void SetSmoothBoundary(bool on) { this->smoothBoundary = on; }
  bool GetSmoothBoundary() const { return this->smoothBoundary; }

  /// Sweeps of the worst-hex optimisation run after the Laplacian sweeps (default 30, 0: off).
  void SetOptimizationIterations(int n) { this->optimizationIterations = n; }
  int GetOptimizationIterations() const { return this->optimizationIterations; }
  /// Hexes with a scaled Jacobian below this have their vertices optimised (default 0.5).
  void SetOptimizationThreshold(double q) { this->optimizationThreshold = q; }
  double GetOptimizationThreshold() const { return this->optimizationThreshold; }

  /// Smooths `mesh` in place. `surface` is the input surface; `labels` (one per triangle, or
  /// empty) restricts each face vertex's projection to the triangles of its label.
  void Smooth(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
    HexSmoothingResult* result = nullptr) const;

private:
  int iterations = 10;
  double relaxation = 0.5;
  bool smoothInterior = true;
  bool smoothBoundary = true;
  int optimizationIterations = 30;
  double optimizationThreshold = 0.5;
};

} // namespace polycube
