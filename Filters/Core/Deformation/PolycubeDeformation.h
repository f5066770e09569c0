// PolycubeDeformation: volumetric polycube map of a labeled, tetrahedralised solid.
//
// Unknowns are the polycube positions u_i of every tet vertex. The planarity of every chart is
// a hard constraint by variable sharing: per axis d, a disjoint-set merges the vertices of all
// charts of axis d, so each chart's d-coordinate is one unknown (its plane value). The map is
// computed on a copy of the tet mesh in which every interior edge, interior face and tet whose
// vertices all lie on one chart plane is split (such a simplex would be flattened onto the plane
// or folded across it), in two phases:
//  1. As-rigid-as-possible local/global iterations (per-tet best rotation by a scaled Newton
//     polar iteration, SVD where it does not converge or det J <= 0; per axis one
//     sparse solve with the cotangent tet Laplacian on the merged variables, factorised once).
//     Then every polycube edge (chain of chart-boundary edges between two corners) that came
//     out non-monotone along its axis, e.g. a boundary that turns back in a hairpin next to a
//     corner, gets a penalty tying each of its vertices to its arc-length position between the
//     chain's ends, and ARAP runs again (up to 3 rounds); the penalties stay in phase 2. Without
//     them such a chain folds the charts beside it and the refinement cannot unfold it.
//  2. If any tet is inverted or flat: foldover-free refinement (Garanzha, Kaporin, Kudryavtseva,
//     Protais, Ray, Sokolov 2021) minimising sum_t w_t ((1-theta) tr(J^T J)/chi(det J)^(2/3)
//     + theta (det J^2 + 1)/chi(det J)), chi(D) = (D + sqrt(eps^2 + D^2))/2, by L-BFGS with a
//     decreasing eps (capped at 0.1: with a free boundary a large eps makes collapsing the
//     whole map cheap), until every det J > 0 and the energy stalls. It runs first on the
//     vertices within 3 tet rings of the bad tets (chart planes fixed, only nearby tets
//     evaluated) and, when that leaves something inverted, on the whole mesh.
// Labelings that cannot be realised are rejected up front where a cheap check suffices, by the
// rules of RealisabilityChecker (missing label, opposite labels across an edge, a chart not
// bordering both other axes, a triangle whose vertices all lie on one plane of another axis);
// otherwise the solver gives up after its iteration limits and reports the charts next to the
// inverted tets. Every stage is bounded by iteration limits; the result reports what was
// reached. PolycubeMapSolver carries out one map step by step.
#pragma once

#include "Charts.h"
#include "TetMesh.h"
#include "TriangleMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct PolycubeMapResult
{
  /// True when the map is valid: no inverted or flat tet, no flipped boundary triangle, no
  /// collapsed chart, not aborted.
  bool ok = false;
  /// Why ok is false (or a short summary when ok).
  std::string message;
  /// True when the progress callback asked to stop.
  bool aborted = false;

  /// The tet mesh the map is defined on: the input mesh with every interior edge, interior face
  /// and tet whose vertices all lie on one chart plane split (such simplices would be flattened
  /// onto the plane). Points 0 .. n-1 and tets' boundary faces are the input's; new points follow.
  TetMesh mesh;
  /// Number of points inserted by those splits.
  int insertedPoints = 0;
  /// Polycube position of every vertex of `mesh`.
  std::vector<Eigen::Vector3d> points;
  /// Per tet: det J of the map (polycube volume / original volume).
  std::vector<double> tetDeterminant;
  /// Per tet: conformal distortion tr(J^T J) / (3 det J^(2/3)) (1 for a similarity, +inf when
  /// det J <= 0).
  std::vector<double> tetConformal;
  /// Per tet: sigma_max / sigma_min of J (1 for a similarity, +inf when det J <= 0).
  std::vector<double> tetStretch;

  int invertedTets = 0;              ///< tets with det J <= 0
  int flippedBoundaryTriangles = 0;  ///< boundary triangles whose polycube normal opposes the label
  double minDeterminant = 0.0;
  double maxDeterminant = 0.0;
  double meanConformal = 0.0, maxConformal = 0.0;
  double meanStretch = 0.0, maxStretch = 0.0;
  /// Max over charts of the spread of the chart's fixed coordinate, over the input bbox diagonal.
  double planarityError = 0.0;

  /// The charts of the labeling (ids used below and in messages).
  ChartSet charts;
  /// Plane value (coordinate along its label's axis) of every chart.
  std::vector<double> chartPlane;
  /// Polycube area / original area of every chart.
  std::vector<double> chartAreaRatio;
  /// Charts found collapsed or next to inverted tets when ok is false.
  std::vector<int> collapsedCharts;

  /// Polycube edges (chains of chart-boundary edges between two corners) that ARAP left
  /// non-monotone along their axis and that were then straightened (arc-length positions).
  int straightenedEdges = 0;
  int arapIterations = 0;
  int untangleIterations = 0;  ///< outer (eps) iterations of the refinement (local + global)
  /// Tets of the local refinement around the bad elements (0 when it did not run).
  int localRefinementTets = 0;
  int lbfgsIterations = 0;     ///< total L-BFGS iterations of the refinement
  /// The refinement stopped early because only splittable triangles stayed flipped
  /// (PolycubeDeformation::SetSplittableTriangles).
  bool stoppedAtSplittableFlips = false;
  /// The refinement stopped early because too many tets were still inverted to come within
  /// reach of a valid map (PolycubeDeformation::SetHopelessInvertedFraction).
  bool stoppedAsHopeless = false;
  double seconds = 0.0;          ///< total wall-clock time of Map
  double setupSeconds = 0.0;     ///< checks, splits, variables, Laplacian factorisation
  double arapSeconds = 0.0;      ///< ARAP iterations
  double untangleSeconds = 0.0;  ///< foldover-free refinement
};

class Tetrahedralizer;

/// What PolycubeDeformation::TetrahedralizeAndMap did besides the map.
struct TetrahedralizeAndMapRecord
{
  /// Defects of the first map (equal to the result's when no second map was kept).
  int firstInvertedTets = 0, firstFlippedBoundaryTriangles = 0;
  /// Points inserted by SplitCornerSpanningTriangles when the second map was kept, else 0.
  int cornerSplits = 0;
  /// The first map's refinement stopped early at flipped triangles that the corner splits
  /// repair (PolycubeDeformation::SetSplittableTriangles), after this many outer iterations.
  bool firstMapStoppedEarly = false;
  int firstUntangleIterations = 0;
  double tetrahedralizationSeconds = 0.0; ///< both TetGen runs
};

class PolycubeDeformation
{
public:
  /// Maximum ARAP local/global iterations.
  void SetMaxArapIterations(int n) { this->maxArapIterations = n; }
  int GetMaxArapIterations() const { return this->maxArapIterations; }

  /// ARAP stops when the relative energy decrease is below this.
  void SetArapTolerance(double tol) { this->arapTolerance = tol; }
  double GetArapTolerance() const { return this->arapTolerance; }

  /// Maximum outer (eps update) iterations of the foldover-free refinement.
  void SetMaxUntangleIterations(int n) { this->maxUntangleIterations = n; }
  int GetMaxUntangleIterations() const { return this->maxUntangleIterations; }

  /// Maximum L-BFGS iterations per outer refinement iteration.
  void SetMaxLbfgsIterations(int n) { this->maxLbfgsIterations = n; }
  int GetMaxLbfgsIterations() const { return this->maxLbfgsIterations; }

  /// Weight theta of the volume term of the refinement energy (0..1).
  void SetVolumeWeight(double theta) { this->volumeWeight = theta; }
  double GetVolumeWeight() const { return this->volumeWeight; }

  /// Also refine when ARAP already gives det J > 0 everywhere, but some det J is below this
  /// (0: refine only when something is inverted or flat).
  void SetMinDeterminantTarget(double d) { this->minDeterminantTarget = d; }
  double GetMinDeterminantTarget() const { return this->minDeterminantTarget; }

  /// Weight of the boundary term of the refinement energy: the same energy on the in-plane 2D
  /// Jacobian of every boundary triangle (area-weighted, summing to this weight), which keeps
  /// charts from folding within their planes (0 switches it off).
  void SetBoundaryWeight(double w) { this->boundaryWeight = w; }
  double GetBoundaryWeight() const { return this->boundaryWeight; }

  /// Start the global refinement's L-BFGS from the inverse of ARAP's Laplacian instead of a
  /// multiple of the identity (default on). Near a rotation the energy's Hessian is about twice
  /// that Laplacian, so the steps follow the mesh's stiffness and far fewer iterations are needed.
  void SetPreconditionedRefinement(bool on) { this->preconditionedRefinement = on; }
  bool GetPreconditionedRefinement() const { return this->preconditionedRefinement; }

  /// Worker threads for the per-tet loops (1 or more); with 2 or more, the three per-axis
  /// factorisations and solves run on a thread each.
  void SetNumberOfThreads(int n) { this->numberOfThreads = n < 1 ? 1 : n; }
  int GetNumberOfThreads() const { return this->numberOfThreads; }

  /// Axes with at most this many free variables are solved by a sparse Cholesky factorisation
  /// (exact, factorised once), larger ones by warm-started preconditioned conjugate gradients:
  /// the factorisation's time and memory grow much faster than the variables (the fill of a 3D
  /// Laplacian), so beyond some size the repeated CG solves are cheaper (default 20000).
  void SetDirectSolverLimit(int n) { this->directSolverLimit = n; }
  int GetDirectSolverLimit() const { return this->directSolverLimit; }

  /// Triangles of the surface that a split could repair (those SplitCornerSpanningTriangles
  /// would change, by index). When, for StuckOuterIterations outer refinement iterations in a
  /// row, boundary triangles are flipped and each has a vertex on one of these, the refinement
  /// stops (PolycubeMapResult::stoppedAtSplittableFlips): it does not unflip the triangles at a
  /// chart corner that one triangle alone spans, and would spend its whole budget trying (spot:
  /// 40 outer iterations with the same two triangles flipped, 18 s of a 23 s map at 4x). Empty
  /// (the default): never stops so.
  void SetSplittableTriangles(std::vector<int> triangles) { this->splittableTriangles = std::move(triangles); }
  const std::vector<int>& GetSplittableTriangles() const { return this->splittableTriangles; }
  static constexpr int StuckOuterIterations = 5;

  /// The refinement over the whole mesh stops after HopelessCheckIterations outer iterations
  /// when more than this fraction of the tets is still inverted (PolycubeMapResult::
  /// stoppedAsHopeless; 0: never). Measured at that point: maps that end valid had at most
  /// 0.03 % inverted (fandisk, rocker-arm), maps that fail 0.09 % (fandisk seed 2) to 2.3 % (a
  /// remeshed screw thread, which then took 60 s per map to end at 1.8 %; a pipe helix: 1.2 %,
  /// 100 s, 0.75 %). Default 0.005, five times the fraction the deformation stage passes on as
  /// nearly injective.
  void SetHopelessInvertedFraction(double fraction) { this->hopelessInvertedFraction = fraction; }
  double GetHopelessInvertedFraction() const { return this->hopelessInvertedFraction; }
  static constexpr int HopelessCheckIterations = 5;

  /// Called with the progress in [0,1]; returning false aborts (result.aborted, ok = false).
  void SetProgressCallback(std::function<bool(double)> callback) { this->progress = std::move(callback); }

  /// Relabels triangles that have all three vertices on one plane of an axis other than their
  /// label's (Map rejects them) with the label of a neighbour of that axis, when this puts no
  /// opposite labels across an edge and does not raise the labeling's validity energy
  /// (ValidityChecker). Such a triangle is a tooth on the boundary of the neighbour's chart;
  /// joining that chart keeps its vertices where the map puts them anyway, while splitting it
  /// (RefineDegenerateTriangles) leaves a strip that the map must squeeze to zero width.
  /// Returns the number of relabeled triangles (-1 on bad input: no adjacency, a label count
  /// that does not match or a label outside 0..5).
  static int RelabelDegenerateTriangles(const TriangleMesh& surface, std::vector<int>& labels);

  /// Refines `surface` (adjacency built) so that no triangle has all three vertices on one plane
  /// of an axis other than its label's (Map rejects such triangles: they would map to a
  /// segment). Each such triangle is split at the midpoint of its longest edge shared with a
  /// same-label neighbour (both triangles are split), or at its centroid when every edge is a
  /// chart boundary. The new vertex lies on a chart of the triangle's own axis only, so it is
  /// free along the other axes. The geometry is unchanged, the triangulation refined: new points
  /// and triangles are appended (triangle t keeps its index for its first part), new triangles
  /// inherit their label. Call it before tetrahedralising. Returns the number of inserted
  /// points (-1 on bad input: no adjacency, a label count that does not match or a label
  /// outside 0..5).
  static int RefineDegenerateTriangles(TriangleMesh& surface, std::vector<int>& labels);

  /// Splits, as RefineDegenerateTriangles does, every triangle that alone covers its chart's
  /// angle at a chart corner (a vertex with three or more labels around it) while both its other
  /// vertices lie on the chart boundary. Such a triangle is fixed by the two polycube edges it
  /// spans, and it flips (with the tets under it) where the map makes the chart's angle there
  /// reflex; the split gives the chart an interior vertex at the corner. TetrahedralizeAndMap
  /// (used by the deformation filter) calls it and maps again only when a map has inverted tets
  /// or flipped boundary triangles: on maps that succeed the splits change the map, and over
  /// seeds 1-5 of the bundled models splitting first lowered the hexes' minimum scaled
  /// Jacobian in 9 of 20 runs (raised it in 2). Returns the inserted points (-1 on bad input).
  static int SplitCornerSpanningTriangles(TriangleMesh& surface, std::vector<int>& labels);

  /// Tetrahedralises `surface` and maps it (Map). When that map has inverted tets or flipped
  /// boundary triangles, splits the triangles spanning chart corners
  /// (SplitCornerSpanningTriangles), tetrahedralises and maps once more, and keeps the second map
  /// when it is valid or has fewer defects; `surface` and `labels` are then the refined ones.
  /// The first map's refinement stops early when only triangles that the splits repair stay
  /// flipped (SetSplittableTriangles); if the second map is then not kept, the first is computed
  /// again in full. The progress callback sees [0,1] for the first map and [0.5,1] for later ones. Returns
  /// false, with `problem` set, only when the first tetrahedralisation fails; the map's own
  /// outcome is in `result` (ok, aborted, defects).
  bool TetrahedralizeAndMap(Tetrahedralizer& tetrahedralizer, TriangleMesh& surface, std::vector<int>& labels,
    PolycubeMapResult& result, TetrahedralizeAndMapRecord* record = nullptr, std::string* problem = nullptr) const;

  /// Maps the solid (see PolycubeMapResult::mesh for the refined tet mesh). `surface` is the
  /// closed, outward triangle surface (adjacency built) that `tets` was made from
  /// (TetMesh::numberOfSurfacePoints == surface points, one boundary face per triangle);
  /// `labels` has one label 0..5 per triangle. Returns result.ok.
  bool Map(const TriangleMesh& surface, const std::vector<int>& labels, const TetMesh& tets,
    PolycubeMapResult& result) const;

private:
  int maxArapIterations = 50;
  double arapTolerance = 1e-5;
  int maxUntangleIterations = 40;
  std::vector<int> splittableTriangles;
  double hopelessInvertedFraction = 0.005;
  int maxLbfgsIterations = 300;
  double volumeWeight = 0.5;
  double minDeterminantTarget = 0.0;
  bool preconditionedRefinement = true;
  double boundaryWeight = 0.5;
  int numberOfThreads = 2;
  int directSolverLimit = 20000;
  std::function<bool(double)> progress;
};

} // namespace polycube
