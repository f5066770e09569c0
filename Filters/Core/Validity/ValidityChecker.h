// ValidityChecker: classifies the corners of a labeling and evaluates the validity theorem of
// He et al. (IMR 2024) and the traditional PolyCut/Evocube criterion.
//
// Corners are found by chart sectors around each vertex (a sector is a maximal fan of
// same-chart triangles), classified by the rules of Documentation/Method.md ("Classifying corners on a
// triangle mesh"); each sector gets a T index, boundary loops are chained per sector and their
// T passages counted. The checker keeps its buffers between calls, so the I-GA can call
// Evaluate() thousands of times without reallocating.
//
// Decisions of ours (see Documentation/Method.md for the rules themselves):
// - Outer loop: of a chart's loops, the one with the largest signed area projected on the
//   plane of the chart's label axis (the chart's mean normal for an out-of-range label). On a
//   planar chart the outer loop is the only one with positive area.
// - General valence (option): a vertex with 5 or >= 7 sectors becomes V_k, k = sum of its
//   sector T indices. A sector's T parity is fixed by its neighbours' labels: the two polycube
//   edges bounding a sector of label c between labels p and n run along p x c and c x n, so its
//   angle is an odd multiple of pi/2 when p and n have different axes (T1 if the angle is below
//   pi, else T3) and an even one when they share an axis (T2 below 3pi/2, else T4). Where a
//   neighbour has the opposite label (a fold) the angle is rounded to 1..4. The paper's rules
//   stay in use for 3, 4 and 6 sectors. Note
//   that an embedded polycube has k <= 6 (the link of a corner visits each of the six axis
//   half-lines at most once), so V_k with k >= 7 only describes immersed maps.
// - Turning points: along each polycube edge between labels a and b (not opposite), a vertex
//   where the step along the axis a x b reverses sign (zero steps are skipped).
// - Traditional criterion: "boundaries between opposite labels" counts polycube edges.
// - Condition 2: corners are vertices of three or more sectors, hence always on loops; what
//   can fail is a chart without any boundary (its singularities are isolated) and error
//   vertices (corners that are no V_i).
// - Error vertices, isolated singularities (charts without boundary) and out-of-range labels
//   make condition 2 (respectively labelsValid) fail and add 1 each to Ev; a chart with a
//   handle is not planar, makes condition 3 fail and adds 1 per handle.
#pragma once

#include "TriangleMesh.h"
#include "ValidityReport.h"

#include <vector>

namespace polycube
{

class ValidityChecker
{
public:
  struct Options
  {
    /// Classify vertices with 5 or >= 7 sectors as V_k instead of error vertices, and use
    /// sum_k (4 - k) n(V_k) = 8 - 8g in condition 1.
    bool generalValence = false;
    /// Fill ValidityReport::failures (the I-GA may switch it off to save the string work).
    bool describeFailures = true;
    /// At most this many messages per kind of failure (then one "... and N more").
    int maxMessagesPerKind = 8;
  };

  ValidityChecker() = default;
  explicit ValidityChecker(const Options& options) : options(options) {}

  void SetOptions(const Options& opts) { this->options = opts; }
  const Options& GetOptions() const { return this->options; }

  /// Evaluates a labeling (one label per triangle, 0..5; other values are reported, never
  /// trusted). The mesh must be closed, manifold, outward oriented and have its adjacency
  /// built. The returned report is owned by the checker and overwritten by the next call.
  const ValidityReport& Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels);

  /// The report of the last Evaluate() call.
  const ValidityReport& GetReport() const { return this->report; }

private:
  struct Sector
  {
    int chart;
    int label;
    double angle;   // sum of the triangle angles at the vertex (computed at corners only)
    int t;          // T index at a corner, 0 where the vertex is no corner
    int firstTri;   // CW-most triangle of the fan
    int firstLocal; // index of the vertex in firstTri
    int lastTri;    // CCW-most triangle
    int lastLocal;
  };

  void BuildSectors(const TriangleMesh& mesh);
  void ClassifyCorner(int v, int first, int count);
  void BuildLoops(const TriangleMesh& mesh);
  void BuildPolycubeEdges(const TriangleMesh& mesh);
  void MarkTurningPoints(const TriangleMesh& mesh, int loop, int begin, int end, int axis, bool closed);
  void Summarize(const TriangleMesh& mesh);
  void ResetForUnusableMesh(const TriangleMesh& mesh);
  void Describe();

  Options options;
  ValidityReport report;

  // Buffers reused between calls.
  std::vector<int> labelBuffer;
  std::vector<Sector> sectors;
  std::vector<int> vertexFirstSector;
  std::vector<int> vertexSectorCount;
  std::vector<int> fanTri;
  std::vector<int> fanLocal;
  std::vector<int> nextHalfEdge;   // boundary half-edge 3t+k -> the next one on its loop
  std::vector<int> departSector;   // boundary half-edge -> sector it leaves its tail vertex by
  std::vector<char> halfEdgeSeen;
  std::vector<int> loopHalfEdgeOffsets;
  std::vector<int> loopHalfEdges;
  std::vector<int> rotated;
  std::vector<int> chartInteriorVertices;
  std::vector<int> chartInteriorEdges;
  std::vector<int> shellGenus;
  std::vector<int> shellCurvature; // sum_k (4 - k) n(V_k) on each shell
  std::vector<int> shellV3;
  std::vector<int> chartOuterLoop;
  std::vector<long long> chartPairs;
  std::vector<Vec3> chartNormal;
  double zeroLength = 0.0;
  int firstInvalidTriangle = -1;
  int firstInvalidValue = 0;
  size_t labelCount = 0;
};

} // namespace polycube
