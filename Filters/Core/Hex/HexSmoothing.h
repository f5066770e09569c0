// HexSmoothing: quality-guarded Laplacian smoothing of a hex mesh that keeps its boundary on the
// input surface.
//
// The boundary structure comes from HexMesh::polycubePoints (HexBoundaryStructure.h): each
// boundary quad gets the label of its polycube normal; a boundary vertex with one label is a face
// vertex, with two a crease vertex, with three or more (or a crease vertex without exactly two
// crease neighbours) a corner, which only the snapping, the fitting and the corner pass move. Face
// vertices are projected to the closest point of the input triangles (of their own label when
// labels are given); crease vertices to the closest point of their initial crease polyline (the
// two initial segments at the vertex). The passes, in order (HexSmoother.h runs them):
//
// Laplacian sweeps. Per sweep every free vertex moves by Relaxation x (neighbour average -
// position), over hex edges for interior vertices, boundary edges for face vertices, crease
// edges for crease vertices, then is projected. A move is kept only if every incident hex keeps a
// scaled Jacobian >= the mesh minimum at the start of the sweep and > 0, so the minimum never
// decreases and no hex inverts.
//
// Worst-hex optimisation. Each movable vertex of a hex whose scaled Jacobian is below a threshold
// tries moves towards its neighbour average and along the 26 lattice directions (at 0.2, 0.05 and
// 0.01 of its mean edge length), projected as above, and keeps the one that best raises the
// minimum scaled Jacobian of its incident hexes (plus 0.2 x their mean; the minimum never drops).
// This also repairs inverted hexes, which the Laplacian pass cannot move; while some remain after
// the regular sweeps, the inversion repair's sweeps work on the hexes around them only.
//
// Untangling. Hexes still inverted after the repair get up to 60 sweeps over the vertices within
// three rings of them, each vertex taking the candidate (the optimisation's, plus lattice steps of
// 0.5 and 1 edge length) of least corner energy: over the corners of its hexes, the squared
// shortfall of the corner's scaled Jacobian from 0.3. No guard on the minimum: the repair's guard
// is what keeps a row of flattened hexes closed (one vertex opens one hex only by closing the
// next). The result is kept only when fewer hexes end inverted (or as many, with a higher
// minimum); runs with the inversion repair only.
//
// Surface fidelity (fitting tolerance > 0, default 0.4 % of the surface's bounding-box diagonal;
// HexSurfaceFidelity.h). The deviation of a boundary quad is the larger of the distances from its
// 4 x 4 parameter grid, centre and edge midpoints to the surface and from the surface samples
// (vertices, triangle centroids) whose closest quad it is to the quad (a fan of four triangles
// around its centre). A Laplacian move of a boundary vertex must leave every quad of the vertex
// within the tolerance; a worst-hex move may not raise their largest deviation past max(before,
// tolerance), unless it repairs an inverted hex. Without this guard the Laplacian moves slide
// quads across fillets and off thin parts. Before the sweeps, corners go to their closest surface
// point and crease vertices are projected back onto the surface after their polyline. Between
// the Laplacian sweeps and the optimisation, the fitting pass moves the boundary vertices
// (corners included) of quads above the tolerance along their worst gap and the lattice
// directions, keeping the move that most lowers the deviation while no incident hex drops below
// min(its value before, the quality floor 0.2). After the optimisation a final fitting pass (same
// moves) keeps every incident hex at or above the worst of them before the move, so the minimum
// cannot drop, and brings back the quads that the repair of inverted hexes pushed off the
// surface.
//
// Corner pass (SetCornerOptimization), last. Where a corner lies on a straight crease of the
// surface, its hex has two collinear edges there and nothing above can open it. The vertices of
// the hexes below 0.3 at a corner try the worst-hex moves once more, the corner itself projected
// onto the whole surface. No boundary vertex whose quads are beyond the tolerance moves, and a
// boundary move must keep every surface sample of the vertex's quads (near ones too) within the
// allowance, so a corner cannot leave a sharp tip behind. The minimum cannot drop.
#pragma once

#include "HexMesh.h"
#include "TriangleMesh.h"

#include <functional>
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
  int optimizationSweeps = 0; ///< its sweeps (the inversion repair's included)
  int inversionRepairs = 0;      ///< 1 when hexes were still inverted after the regular sweeps
  int inversionRepairSweeps = 0; ///< sweeps of the inversion repair
  int fittedMoves = 0;        ///< accepted moves of the surface fitting
  int fittingSweeps = 0;      ///< its sweeps
  int untangleSweeps = 0;     ///< sweeps of the untangling (hexes still inverted after the repair)
  int untangledHexes = 0;     ///< inverted hexes the untangling removed (0 when it was not kept)
  int finalFittedMoves = 0;   ///< accepted moves of the final fitting (after the optimisation)
  int finalFittingSweeps = 0; ///< its sweeps
  int snappedCorners = 0;     ///< corner vertices moved onto the surface
  int cornerPassSweeps = 0;   ///< sweeps of the corner pass
  int cornerPassMoves = 0;    ///< its accepted moves
  int movedCorners = 0;       ///< of which moves of corners
  bool aborted = false;       ///< the progress callback asked to stop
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
  /// Extra sweeps of the worst-hex optimisation, run only while some hex is still inverted
  /// after the regular ones and only on the hexes within two vertex rings of the inverted ones
  /// (default 100, 0: off). Meshes the regular sweeps leave without inverted hexes are unchanged.
  void SetInversionRepairIterations(int n) { this->inversionRepairIterations = n; }
  int GetInversionRepairIterations() const { return this->inversionRepairIterations; }
  /// Hexes with a scaled Jacobian below this have their vertices optimised (default 1: every
  /// hex; a threshold above 0.5 reaches the fair hexes too, so the pass raises the mean as well as
  /// the minimum).
  void SetOptimizationThreshold(double q) { this->optimizationThreshold = q; }
  double GetOptimizationThreshold() const { return this->optimizationThreshold; }

  /// Surface fidelity tolerance relative to the bounding-box diagonal of the surface (default
  /// 0.004; 0 turns the fidelity guard and the fitting off). No boundary move lets the deviation
  /// of its quads from the surface grow past max(before, tolerance).
  void SetFittingTolerance(double t) { this->fittingTolerance = t; }
  double GetFittingTolerance() const { return this->fittingTolerance; }
  /// Sweeps of the surface fitting, which lowers the deviation where it exceeds the tolerance
  /// (default 20, 0: off).
  void SetFittingIterations(int n) { this->fittingIterations = n; }
  int GetFittingIterations() const { return this->fittingIterations; }
  /// After the optimisation, fit once more (same moves and sweeps), now keeping every incident
  /// hex at or above the worst of them before the move, so the minimum cannot drop (default on).
  /// The optimisation's repair of inverted hexes puts quality before fidelity and can push quads
  /// off the surface; this brings them back.
  void SetFinalFitting(bool on) { this->finalFitting = on; }
  bool GetFinalFitting() const { return this->finalFitting; }
  /// After the optimisation and the untangling, the vertices of the hexes below 0.3 try the
  /// worst-hex moves once more with the polycube's corners free to slide on the surface (within
  /// the fidelity guard): this opens the hexes at a corner that lies on a straight crease. It
  /// cannot lower the minimum (default on; needs the fitting tolerance > 0).
  void SetCornerOptimization(bool on) { this->cornerOptimization = on; }
  bool GetCornerOptimization() const { return this->cornerOptimization; }
  /// A fitting move may lower an incident hex's scaled Jacobian down to this floor, never below
  /// it (nor below the hex's value before, when that is lower) (default 0.2).
  void SetFittingQualityFloor(double q) { this->fittingQualityFloor = q; }
  double GetFittingQualityFloor() const { return this->fittingQualityFloor; }

  /// Called after every sweep of every pass with the progress in [0,1] (Laplacian sweeps up to
  /// 0.15, fitting up to 0.3, optimisation up to 1); returning false stops the smoothing there
  /// (result.aborted). The moves made so far stay: each passed the quality guards, so the mesh
  /// is no worse than before. None by default.
  void SetProgressCallback(std::function<bool(double)> callback) { this->progress = std::move(callback); }

  /// Smooths `mesh` in place. `surface` is the input surface; `labels` (one per triangle, or
  /// empty) restricts each face vertex's projection to the triangles of its label.
  void Smooth(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
    HexSmoothingResult* result = nullptr) const;
  /// Only the corner pass (SetCornerOptimization) on a mesh smoothed without it; sets the corner
  /// pass's figures and the quality after in `result`, leaving its other figures (those of the
  /// smoothing before) as they are.
  void SmoothCorners(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
    HexSmoothingResult* result = nullptr) const;

private:
  int iterations = 10;
  double relaxation = 0.5;
  bool smoothInterior = true;
  bool smoothBoundary = true;
  int optimizationIterations = 30;
  int inversionRepairIterations = 100;
  static constexpr int inversionRepairRings = 2;
  double optimizationThreshold = 1.0;
  double fittingTolerance = 0.004;
  int fittingIterations = 20;
  double fittingQualityFloor = 0.2;
  bool finalFitting = true;
  bool cornerOptimization = true;
  std::function<bool(double)> progress;
};

} // namespace polycube
