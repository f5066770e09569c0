// PolycubeMapSolver: one run of PolycubeDeformation::Map, one method per step.
//
// Run() checks the input, rejects the labelings RealisabilityChecker finds unrealisable, splits
// the interior simplices that lie in one chart plane (ConstrainedSimplexSplit), numbers the
// variables (one per plane set and axis, one per free vertex and axis), sets up the reference
// geometry, runs ARAP, straightens the polycube edges ARAP leaves non-monotone, refines where
// tets are inverted or flat (around them first, then everywhere) and fills the
// PolycubeMapResult: points, per-tet figures, chart figures and the message. See
// PolycubeDeformation.h for the method. The steps share their state through the members; a
// solver computes one map.
#pragma once

#include "ArapSystem.h"
#include "MapProblem.h"
#include "PolycubeDeformation.h"
#include "RealisabilityChecker.h"

#include <array>
#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace polycube
{

class PolycubeMapSolver
{
public:
  /// A solver for the map of `surface` and `labels` on `inputMesh` (as PolycubeDeformation::Map
  /// takes them) with the settings of `settings`; `progress` (may be empty) is called with the
  /// progress in [0,1] and aborts when it returns false. Everything is held by reference and must
  /// outlive the solver.
  PolycubeMapSolver(const PolycubeDeformation& settings, const std::function<bool(double)>& progress,
    const TriangleMesh& surface, const std::vector<int>& labels, const TetMesh& inputMesh, PolycubeMapResult& result);

  /// Computes the map into the result. Returns result.ok.
  bool Run();

private:
  using Mat3 = MapProblem::Mat3;
  using VecX = MapProblem::VecX;
  /// A position in the scan of the surface's edges: (triangle, local edge).
  using EdgePosition = std::pair<int, int>;

  // --- Steps, in the order Run() takes them; those returning bool return false after Finish.
  /// Adjacency, sizes, label range, tet vertex indices.
  bool CheckInput();
  /// The charts and the rejection rules of RealisabilityChecker (plus a closed surface and the
  /// 2^21 surface points the face keys allow), each with its message.
  bool CheckLabeling();
  /// result.mesh: the input tet mesh with the interior simplices in one chart plane split.
  void SplitConstrainedSimplices();
  /// problem.index, offsets, counts and pinned variables; planeVariable.
  void NumberVariables();
  /// Barycentric gradients and volume weights of the tets; false on a tet that is not
  /// positively oriented.
  bool SetTetGeometry();
  /// The boundary faces of the in-plane energy term (when the boundary weight is positive).
  void SetBoundaryFaces();
  /// x: every variable at the mean original coordinate of the vertices sharing it.
  void StartAtMeanCoordinates();
  /// Traces the polycube edges, assembles and factorises the three axes' systems and reports
  /// the set-up's progress.
  bool SetUpArap();
  /// ARAP local/global iterations until the energy stalls, at most maxIterations.
  void RunArap(int maxIterations, double progressBegin, double progressEnd);
  /// Up to 3 rounds: penalise the polycube edges ARAP left non-monotone, ARAP again.
  bool StraightenEdges();
  /// Foldover-free refinement when a tet is inverted or flat (or below the target determinant).
  void Refine();
  /// result.points and the per-tet figures (det J, conformal distortion, stretch).
  void StoreMap();
  /// Chart planes, planarity, area ratios, flipped boundary triangles; returns the collapsed
  /// charts followed by the other charts next to inverted tets.
  std::vector<int> MeasureCharts();
  /// The result's message from the figures: valid map, or what is wrong and where.
  bool Summarise(const std::vector<int>& collapsed);

  // --- Helpers of the steps.
  /// The first surface edge without a neighbour across it; (nt, 0) when there is none.
  EdgePosition FirstOpenEdge() const;
  /// The first of the report's opposite-label edges in the same scan; (nt, 0) when none.
  EdgePosition FirstOppositeEdge(const RealisabilityReport& realisability) const;
  /// Marks the chains that are non-monotone along their axis as straightened; returns the axes
  /// that got one.
  std::array<bool, 3> MarkNonMonotoneChains(double tolerance);
  /// L-BFGS rounds of decreasing eps on `active` until det J > 0 everywhere and the energy
  /// stalls, at most maxOuter.
  void RefineProblem(const MapProblem& active, const std::function<void(VecX&)>& precondition, int maxOuter,
    double progressBegin, double progressEnd);
  /// After an outer refinement iteration: counts the iterations in a row in which boundary
  /// triangles are flipped and each has a vertex on a splittable triangle (PolycubeDeformation::
  /// SetSplittableTriangles); true once that reaches StuckOuterIterations.
  bool StuckAtSplittableFlips();
  /// Charts touching an inverted or flat tet and not in `collapsed`, most touched first.
  std::vector<int> ChartsNearInvertedTets(const std::vector<int>& collapsed) const;
  /// The message naming the turning polycube edges RealisabilityChecker finds, if any.
  std::string TurningBoundaryHint();
  /// Reports progress; false once aborted.
  bool Report(double fraction);
  /// Sets ok, message and the total time; returns ok.
  bool Finish(bool ok, const std::string& message);
  /// Seconds since Run() started.
  double Elapsed() const;

  const PolycubeDeformation& settings;
  const std::function<bool(double)>& progress;
  const TriangleMesh& surface;
  const std::vector<int>& labels;
  const TetMesh& inputMesh;
  PolycubeMapResult& result;

  std::chrono::steady_clock::time_point start;
  bool aborted = false;
  /// Its plane sets (GetPlaneSets) are the variable sharing.
  RealisabilityChecker checker;
  MapProblem problem;
  /// Threads of the per-axis work (factorisations, solves): one per axis whenever more than one
  /// thread is allowed, since on two cores three threads finish the three solves sooner than two.
  const int axisThreads;
  ArapSystem arap;
  /// Per variable: 1 when it is a chart plane's coordinate.
  std::vector<char> planeVariable;
  /// The unknowns (see MapProblem).
  VecX x;
  /// The polycube edges and which of them are straightened.
  std::vector<ChartBoundaryChain> chains;
  std::vector<char> straightened;
  /// ARAP's per-tet rotations.
  std::vector<Mat3> rotations;
  /// The refinement's state: smallest det J and number of inverted elements.
  double minDet = 0.0;
  int inverted = 0;
  /// Per surface point: 1 on a splittable triangle; and the outer iterations in a row stuck there.
  std::vector<char> nearSplittable;
  int stuckIterations = 0;
};

} // namespace polycube
