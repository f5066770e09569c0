#include "PolycubeDeformation.h"

#include "ConstrainedSimplexSplit.h"
#include "MapProblem.h"
#include "Tetrahedralizer.h"

#include "Labels.h"
#include "RealisabilityChecker.h"
#include "ValidityChecker.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>

namespace polycube
{

namespace
{
using Mat3 = MapProblem::Mat3;
using Mat34 = MapProblem::Mat34;
using VecX = MapProblem::VecX;

// The rotation closest to J in the Frobenius norm. For det J > 0 it is the orthogonal polar
// factor, found by Higham's scaled Newton iteration X <- (zeta X + X^-T / zeta) / 2 (5-6
// iterations of a cofactor matrix each, half the time of a 3x3 JacobiSVD); otherwise, or if the
// iteration has not converged, U V^T from the SVD with the sign of U's last column fixed.
Mat3 ClosestRotation(const Mat3& J)
{
  Mat3 X = J;
  for (int iteration = 0; iteration < 20; ++iteration)
  {
    Mat3 C; // cofactors: X^-T = C / det X
    C.row(0) = X.row(1).cross(X.row(2));
    C.row(1) = X.row(2).cross(X.row(0));
    C.row(2) = X.row(0).cross(X.row(1));
    const double det = X.row(0).dot(C.row(0));
    if (!(det > 0.0))
    {
      break;
    }
    const Mat3 inverseTranspose = C / det;
    const double zeta = std::sqrt(std::sqrt(inverseTranspose.squaredNorm() / X.squaredNorm()));
    const Mat3 next = 0.5 * (zeta * X + inverseTranspose / zeta);
    const double change = (next - X).squaredNorm();
    X = next;
    if (change < 1e-26)
    {
      return X;
    }
  }
  Eigen::JacobiSVD<Mat3> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  const Mat3 V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0)
  {
    U.col(2) *= -1.0;
  }
  return U * V.transpose();
}

// Triangles that alone cover their chart's angle at a chart corner (a vertex with three or more
// labels around it) while both other vertices lie on the chart's boundary: the triangle is then
// fixed by the two polycube edges it spans and flips where the chart's angle there is reflex in
// the polycube (spot: two such triangles beside the ears, 2 inverted tets). Splitting its edge
// opposite the corner gives the chart an interior vertex there.
std::vector<int> FindCornerSpanningTriangles(const TriangleMesh& surface, const std::vector<int>& labels)
{
  const int nv = surface.NumberOfPoints();
  // Labels around each vertex, one bit each.
  std::vector<unsigned> labelMask(nv, 0);
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    for (int v : surface.Tri(t))
    {
      labelMask[v] |= 1u << labels[t];
    }
  }
  auto labelCount = [&](int v) { return __builtin_popcount(labelMask[v]); };
  std::vector<int> found;
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = surface.Tri(t);
    for (int k = 0; k < 3; ++k)
    {
      const int corner = tri[k];
      if (labelCount(corner) < 3 || labelCount(tri[(k + 1) % 3]) < 2 || labelCount(tri[(k + 2) % 3]) < 2)
      {
        continue;
      }
      int sameLabel = 0;
      for (const int* n = surface.VertexTrianglesBegin(corner); n != surface.VertexTrianglesEnd(corner); ++n)
      {
        sameLabel += labels[*n] == labels[t];
      }
      if (sameLabel == 1)
      {
        found.push_back(t);
        break;
      }
    }
  }
  return found;
}

bool AllLabelsValid(const std::vector<int>& labels)
{
  return std::all_of(labels.begin(), labels.end(), IsValidLabel);
}

std::string JoinIds(const std::vector<int>& ids, size_t limit = 12)
{
  std::ostringstream s;
  for (size_t i = 0; i < ids.size() && i < limit; ++i)
  {
    s << (i ? ", " : "") << ids[i];
  }
  if (ids.size() > limit)
  {
    s << ", ...";
  }
  return s.str();
}
} // namespace

int PolycubeDeformation::RelabelDegenerateTriangles(const TriangleMesh& surface, std::vector<int>& labels)
{
  if (!surface.HasAdjacency() || static_cast<int>(labels.size()) != surface.NumberOfTriangles() ||
    !AllLabelsValid(labels))
  {
    return -1;
  }
  ValidityChecker checker;
  ValidityChecker::Options options;
  options.describeFailures = false;
  checker.SetOptions(options);
  const int startEnergy = checker.Evaluate(surface, labels).validityEnergy;
  RealisabilityChecker realisability;
  int relabeled = 0;
  for (int pass = 0; pass < 4; ++pass)
  {
    // The plane sets and flattened triangles of the labels as the pass starts.
    const std::vector<int>& degenerate = realisability.Evaluate(surface, labels).flattenedTriangleIds;
    const std::array<std::vector<int>, 3>& setOf = realisability.GetPlaneSets();
    int changed = 0;
    for (int t : degenerate)
    {
      const Triangle& tri = surface.Tri(t);
      const int own = labels[t];
      for (int k = 0; k < 3 && labels[t] == own; ++k)
      {
        // A neighbour of the axis whose plane holds the triangle: the triangle is a tooth of
        // that chart's boundary, and joining it keeps its vertices where they already are.
        const int n = surface.TriangleNeighbor(t, k);
        const int candidate = labels[n];
        const int axis = LabelAxis(candidate);
        if (axis == LabelAxis(own) || setOf[axis][tri[0]] < 0 || setOf[axis][tri[0]] != setOf[axis][tri[1]] ||
          setOf[axis][tri[0]] != setOf[axis][tri[2]])
        {
          continue;
        }
        bool opposite = false;
        for (int j = 0; j < 3; ++j)
        {
          opposite |= labels[surface.TriangleNeighbor(t, j)] == OppositeLabel(candidate);
        }
        if (opposite)
        {
          continue;
        }
        labels[t] = candidate;
        if (checker.Evaluate(surface, labels).validityEnergy > startEnergy)
        {
          labels[t] = own;
          continue;
        }
        ++changed;
      }
    }
    relabeled += changed;
    if (changed == 0)
    {
      break;
    }
  }
  return relabeled;
}

// Splits each listed triangle (and, for an edge split, its neighbour) once: at the midpoint of
// its longest edge shared with a same-label neighbour, else at its centroid. Returns the points
// inserted.
static int SplitTriangles(TriangleMesh& surface, std::vector<int>& labels, const std::vector<int>& degenerate)
{
  int inserted = 0;
  std::vector<Vec3> points = surface.Points();
  std::vector<Triangle> triangles = surface.Triangles();
  std::vector<char> touched(triangles.size(), 0);
  for (int t : degenerate)
  {
    if (touched[t])
    {
      continue;
    }
    // Longest edge shared with a same-label neighbour: its midpoint is interior to the chart.
    int bestEdge = -1;
    double bestLength = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      const int n = surface.TriangleNeighbor(t, k);
      const double length = surface.EdgeLength(surface.TriangleEdge(t, k));
      if (n >= 0 && !touched[n] && labels[n] == labels[t] && length > bestLength)
      {
        bestEdge = k;
        bestLength = length;
      }
    }
    const Triangle tri = triangles[t];
    const int m = static_cast<int>(points.size());
    touched[t] = 1;
    if (bestEdge >= 0)
    {
      const int a = tri[bestEdge], b = tri[(bestEdge + 1) % 3], c = tri[(bestEdge + 2) % 3];
      const int n = surface.TriangleNeighbor(t, bestEdge);
      const Triangle other = triangles[n];
      const int j = surface.LocalIndex(n, b); // other = (b, a, d) from j
      const int d = other[(j + 2) % 3];
      points.push_back(0.5 * (points[a] + points[b]));
      triangles[t] = { a, m, c };
      triangles.push_back({ m, b, c });
      labels.push_back(labels[t]);
      triangles[n] = { b, m, d };
      triangles.push_back({ m, a, d });
      labels.push_back(labels[n]);
      touched[n] = 1;
    }
    else
    {
      points.push_back((points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0);
      triangles[t] = { tri[0], tri[1], m };
      triangles.push_back({ tri[1], tri[2], m });
      triangles.push_back({ tri[2], tri[0], m });
      labels.push_back(labels[t]);
      labels.push_back(labels[t]);
    }
    touched.resize(triangles.size(), 1);
    ++inserted;
  }
  surface.SetGeometry(std::move(points), std::move(triangles));
  surface.BuildAdjacency();
  return inserted;
}

// Splits what `find` reports until it reports nothing (a split can take a neighbour's edge, which
// a later pass handles), at most `passes` times. Returns the points inserted, -1 on bad input.
static int SplitInPasses(TriangleMesh& surface, std::vector<int>& labels, int passes,
  const std::function<std::vector<int>(const TriangleMesh&, const std::vector<int>&)>& find)
{
  if (!surface.HasAdjacency() || static_cast<int>(labels.size()) != surface.NumberOfTriangles())
  {
    return -1;
  }
  int inserted = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    const std::vector<int> triangles = find(surface, labels);
    if (triangles.empty())
    {
      break;
    }
    inserted += SplitTriangles(surface, labels, triangles);
  }
  return inserted;
}

int PolycubeDeformation::RefineDegenerateTriangles(TriangleMesh& surface, std::vector<int>& labels)
{
  if (!AllLabelsValid(labels))
  {
    return -1;
  }
  // The new vertex of a split belongs to charts of the triangle's own axis only.
  RealisabilityChecker realisability;
  return SplitInPasses(surface, labels, 8, [&realisability](const TriangleMesh& mesh, const std::vector<int>& l) {
    return realisability.Evaluate(mesh, l).flattenedTriangleIds;
  });
}

int PolycubeDeformation::SplitCornerSpanningTriangles(TriangleMesh& surface, std::vector<int>& labels)
{
  return SplitInPasses(surface, labels, 4, FindCornerSpanningTriangles);
}

bool PolycubeDeformation::TetrahedralizeAndMap(Tetrahedralizer& tetrahedralizer, TriangleMesh& surface,
  std::vector<int>& labels, PolycubeMapResult& result, TetrahedralizeAndMapRecord* record, std::string* problem) const
{
  TetrahedralizeAndMapRecord info;
  auto tetrahedralizeAndMap = [&](const TriangleMesh& mesh, const std::vector<int>& meshLabels,
                                const PolycubeDeformation& deformation, PolycubeMapResult& map) {
    TetMesh tets;
    const auto start = std::chrono::steady_clock::now();
    const bool ok = tetrahedralizer.Tetrahedralize(mesh, tets);
    info.tetrahedralizationSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ok)
    {
      deformation.Map(mesh, meshLabels, tets, map);
    }
    return ok;
  };
  if (!tetrahedralizeAndMap(surface, labels, *this, result))
  {
    if (problem)
    {
      *problem = "tetrahedralisation failed: " + tetrahedralizer.GetMessage();
    }
    return false;
  }
  info.firstInvertedTets = result.invertedTets;
  info.firstFlippedBoundaryTriangles = result.flippedBoundaryTriangles;
  const int defects = result.invertedTets + result.flippedBoundaryTriangles;
  // Inverted tets or flipped boundary triangles often sit under a triangle that alone spans a
  // chart corner: split those and map once more.
  if (!result.ok && !result.aborted && !result.points.empty() && defects > 0)
  {
    TriangleMesh refined = surface;
    std::vector<int> refinedLabels = labels;
    const int inserted = SplitCornerSpanningTriangles(refined, refinedLabels);
    PolycubeDeformation second = *this;
    second.SetProgressCallback([this](double fraction) { return !this->progress || this->progress(0.5 + 0.5 * fraction); });
    PolycubeMapResult map;
    if (inserted > 0 && tetrahedralizeAndMap(refined, refinedLabels, second, map) && !map.aborted &&
      !map.points.empty() && (map.ok || map.invertedTets + map.flippedBoundaryTriangles < defects))
    {
      surface = std::move(refined);
      labels = std::move(refinedLabels);
      result = std::move(map);
      info.cornerSplits = inserted;
    }
    else if (map.aborted)
    {
      result.aborted = true;
    }
  }
  if (record)
  {
    *record = info;
  }
  return true;
}

bool PolycubeDeformation::Map(const TriangleMesh& surface, const std::vector<int>& labels, const TetMesh& inputMesh,
  PolycubeMapResult& result) const
{
  const auto start = std::chrono::steady_clock::now();
  result = PolycubeMapResult();
  auto finish = [&](bool ok, const std::string& message) {
    result.ok = ok;
    result.message = message;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ok;
  };
  bool aborted = false;
  auto report = [&](double fraction) {
    if (!aborted && this->progress && !this->progress(std::min(1.0, std::max(0.0, fraction))))
    {
      aborted = true;
    }
    return !aborted;
  };

  // --- Input checks -------------------------------------------------------------------------
  const int nt = surface.NumberOfTriangles();
  const int nsv = surface.NumberOfPoints();
  if (!surface.HasAdjacency())
  {
    return finish(false, "PolycubeDeformation: the surface adjacency is not built.");
  }
  if (static_cast<int>(labels.size()) != nt)
  {
    return finish(false, "PolycubeDeformation: " + std::to_string(labels.size()) + " labels for " +
        std::to_string(nt) + " triangles.");
  }
  if (inputMesh.numberOfSurfacePoints != nsv || static_cast<int>(inputMesh.boundaryFaces.size()) != nt ||
    inputMesh.NumberOfTets() == 0 || inputMesh.NumberOfPoints() < nsv)
  {
    return finish(false, "PolycubeDeformation: the tet mesh does not match the surface.");
  }
  for (int t = 0; t < nt; ++t)
  {
    if (!IsValidLabel(labels[t]))
    {
      return finish(false, "PolycubeDeformation: triangle " + std::to_string(t) + " has label " +
          std::to_string(labels[t]) + " outside 0..5.");
    }
  }
  for (const Tet& tet : inputMesh.tets)
  {
    for (int v : tet)
    {
      if (v < 0 || v >= inputMesh.NumberOfPoints())
      {
        return finish(false, "PolycubeDeformation: a tet has an out-of-range vertex.");
      }
    }
  }
  ComputeCharts(surface, labels, result.charts);
  const ChartSet& charts = result.charts;
  const int nc = charts.NumberOfCharts();
  // The labeling's rules are RealisabilityChecker's; its plane sets are the variable sharing.
  RealisabilityChecker checker;
  const RealisabilityReport& realisability = checker.Evaluate(surface, labels, charts);
  const std::array<std::vector<int>, 3>& setOf = checker.GetPlaneSets();
  if (realisability.missingLabels > 0)
  {
    std::string missing;
    for (int l : realisability.missingLabelIds)
    {
      missing += std::string(missing.empty() ? "" : " ") + LabelName(l);
    }
    return finish(false, "PolycubeDeformation: invalid labeling, no chart has label " + missing +
        " (a polycube needs all six).");
  }
  // An open edge and opposite labels across an edge are reported in the order a scan of the
  // triangles' edges meets them (an edge first from its lower triangle). Opposite labels would
  // fold the surface flat there.
  std::pair<int, int> open(nt, 0), opposite(nt, 0);
  for (int t = 0; t < nt && open.first == nt; ++t)
  {
    for (int k = 0; k < 3 && open.first == nt; ++k)
    {
      if (surface.TriangleNeighbor(t, k) < 0)
      {
        open = { t, k };
      }
    }
  }
  for (int e : realisability.oppositeEdgeIds)
  {
    const int t = std::min(surface.EdgeTriangle(e, 0), surface.EdgeTriangle(e, 1));
    for (int k = 0; k < 3; ++k)
    {
      if (surface.TriangleEdge(t, k) == e)
      {
        opposite = std::min(opposite, std::pair<int, int>(t, k));
      }
    }
  }
  if (open < opposite)
  {
    return finish(false, "PolycubeDeformation: the surface is not closed and manifold (triangle " +
        std::to_string(open.first) + ").");
  }
  if (opposite.first < nt)
  {
    const int t = opposite.first;
    const int n = surface.TriangleNeighbor(t, opposite.second);
    result.collapsedCharts = { charts.triangleChart[t], charts.triangleChart[n] };
    return finish(false, "PolycubeDeformation: invalid labeling, charts " + std::to_string(result.collapsedCharts[0]) +
        " (" + LabelName(labels[t]) + ") and " + std::to_string(result.collapsedCharts[1]) + " (" +
        LabelName(labels[n]) + ") have opposite labels across an edge.");
  }
  // A chart that does not border both other axes has edges in one direction only.
  if (realisability.chartsMissingAxis > 0)
  {
    const int c = realisability.chartsMissingAxisIds[0];
    result.collapsedCharts = { c };
    return finish(false, "PolycubeDeformation: invalid labeling, chart " + std::to_string(c) + " (" +
        LabelName(charts.chartLabel[c]) + ") does not border charts of both other axes, so it would collapse.");
  }
  if (nsv >= (1 << 21))
  {
    return finish(false, "PolycubeDeformation: more than 2^21 surface points are not supported.");
  }
  // A triangle whose three vertices share a plane of another axis than its own becomes a
  // segment: the surface is too coarse along that chart boundary for this labeling
  // (RefineDegenerateTriangles splits such triangles).
  {
    const std::vector<int>& degenerate = realisability.flattenedTriangleIds;
    if (!degenerate.empty())
    {
      for (int t : degenerate)
      {
        result.collapsedCharts.push_back(charts.triangleChart[t]);
      }
      std::sort(result.collapsedCharts.begin(), result.collapsedCharts.end());
      result.collapsedCharts.erase(std::unique(result.collapsedCharts.begin(), result.collapsedCharts.end()), result.collapsedCharts.end());
      return finish(false, "PolycubeDeformation: " + std::to_string(degenerate.size()) +
          " triangles (first " + std::to_string(degenerate[0]) + ") have all three vertices on one plane of another axis "
          "and would degenerate; refine the surface along the chart boundaries (RefineDegenerateTriangles). Charts: " + JoinIds(result.collapsedCharts) + ".");
    }
  }

  // --- Refined tet mesh: no interior simplex may lie in one chart plane ------------------------
  result.mesh = inputMesh;
  result.insertedPoints = SplitConstrainedSimplices(result.mesh, surface, setOf);
  const TetMesh& mesh = result.mesh;

  // --- Variables: one per plane set and axis, one per free vertex and axis --------------------
  MapProblem problem;
  problem.threads = this->numberOfThreads;
  // The per-axis work (factorisations, solves) gets a thread per axis whenever more than one is
  // allowed: on two cores three threads finish the three solves in about 1.5 solve times
  // instead of 2 (rocker-arm's preconditioner: 2.9 -> 2.3 s; the same results).
  const int axisThreads = problem.threads > 1 ? 3 : 1;
  problem.numberOfTets = mesh.NumberOfTets();
  problem.numberOfPoints = mesh.NumberOfPoints();
  problem.tets = mesh.tets;
  const int np = problem.numberOfPoints;
  problem.index.resize(np);
  for (int d = 0, offset = 0; d < 3; ++d)
  {
    // Plane sets are named by chart ids; variables are numbered in order of first vertex.
    std::vector<int> rootVariable(nc, -1);
    int count = 0;
    for (int v = 0; v < np; ++v)
    {
      if (v < nsv && setOf[d][v] >= 0)
      {
        const int r = setOf[d][v];
        if (rootVariable[r] < 0)
        {
          rootVariable[r] = count++;
        }
        problem.index[v][d] = offset + rootVariable[r];
      }
      else
      {
        problem.index[v][d] = offset + count++;
      }
    }
    problem.offset[d] = offset;
    problem.count[d] = count;
    problem.pinned[d] = problem.index[0][d];
    offset += count;
  }
  problem.IndexTets();
  const int nx = problem.offset[2] + problem.count[2];
  std::vector<char> planeVariable(nx, 0);
  for (int v = 0; v < nsv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      if (setOf[d][v] >= 0)
      {
        planeVariable[problem.index[v][d]] = 1;
      }
    }
  }

  // Reference geometry.
  problem.gradients.resize(problem.numberOfTets);
  problem.weights.resize(problem.numberOfTets);
  double totalVolume = 0.0;
  for (int t = 0; t < problem.numberOfTets; ++t)
  {
    const Tet& tet = mesh.tets[t];
    Mat3 Dm;
    for (int k = 0; k < 3; ++k)
    {
      Dm.col(k) = mesh.points[tet[k + 1]] - mesh.points[tet[0]];
    }
    const double vol = Dm.determinant() / 6.0;
    if (!(vol > 0.0))
    {
      return finish(false, "PolycubeDeformation: tet " + std::to_string(t) + " of the input mesh is not positively oriented.");
    }
    const Mat3 inv = Dm.inverse();
    Mat34 g;
    for (int k = 0; k < 3; ++k)
    {
      g.col(k + 1) = inv.row(k).transpose();
    }
    g.col(0) = -(g.col(1) + g.col(2) + g.col(3));
    problem.gradients[t] = g;
    problem.weights[t] = vol;
    totalVolume += vol;
  }
  for (double& w : problem.weights)
  {
    w /= totalVolume;
  }
  if (this->boundaryWeight > 0.0)
  {
    double totalArea = 0.0;
    for (int t = 0; t < nt; ++t)
    {
      totalArea += surface.TriangleArea(t);
    }
    for (int t = 0; t < nt; ++t)
    {
      const Triangle& tri = surface.Tri(t);
      const Eigen::Vector3d e1 = surface.Point(tri[1]) - surface.Point(tri[0]);
      const Eigen::Vector3d e2 = surface.Point(tri[2]) - surface.Point(tri[0]);
      const Eigen::Vector3d n = e1.cross(e2);
      const double area = 0.5 * n.norm();
      if (!(area > 0.0))
      {
        continue;
      }
      const Eigen::Vector3d a = e1.normalized();
      const Eigen::Vector3d b = n.normalized().cross(a);
      Eigen::Matrix2d dm;
      dm << e1.dot(a), e2.dot(a), e1.dot(b), e2.dot(b);
      const int axis = LabelAxis(labels[t]);
      // (axis+1, axis+2) is right-handed about +axis; a face of a negative label swaps them.
      std::array<int, 2> ax = { (axis + 1) % 3, (axis + 2) % 3 };
      if (LabelSign(labels[t]) < 0)
      {
        std::swap(ax[0], ax[1]);
      }
      problem.faces.push_back(tri);
      problem.faceAxes.push_back(ax);
      problem.faceInverse.push_back(dm.inverse());
      problem.faceWeights.push_back(this->boundaryWeight * area / totalArea);
    }
  }

  // Start: the mean original coordinate of every merged set.
  VecX x = VecX::Zero(nx);
  {
    VecX members = VecX::Zero(nx);
    for (int v = 0; v < np; ++v)
    {
      for (int d = 0; d < 3; ++d)
      {
        x[problem.index[v][d]] += mesh.points[v][d];
        members[problem.index[v][d]] += 1.0;
      }
    }
    x = x.cwiseQuotient(members);
  }

  // --- ARAP ---------------------------------------------------------------------------------
  // Per axis, the Laplacian on the non-pinned variables; reduced index = X index - offset,
  // minus one above the pinned one.
  // Small systems are factorised once; large ones (where the fill of a 3D Laplacian makes the
  // factorisation dominate) use conjugate gradients warm-started from the previous iterate.
  struct AxisSolver
  {
    bool direct = true;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    Eigen::SparseMatrix<double> matrix;
    bool failed = false;
  };
  std::array<AxisSolver, 3> solvers;
  std::array<VecX, 3> pinnedColumn;
  auto reduced = [&](int d, int xi) {
    const int local = xi - problem.offset[d];
    const int pin = problem.pinned[d] - problem.offset[d];
    return local == pin ? -1 : (local > pin ? local - 1 : local);
  };
  // Axis d's part of a vector over X in reduced indices (the pinned variable left out), and back
  // (the pinned entry of `full` left as it is).
  auto gatherAxis = [&](int d, const VecX& full) {
    const int pin = problem.pinned[d] - problem.offset[d];
    const int after = problem.count[d] - 1 - pin;
    VecX part(problem.count[d] - 1);
    part.head(pin) = full.segment(problem.offset[d], pin);
    part.tail(after) = full.segment(problem.pinned[d] + 1, after);
    return part;
  };
  auto scatterAxis = [&](int d, const VecX& part, VecX& full) {
    const int pin = problem.pinned[d] - problem.offset[d];
    const int after = problem.count[d] - 1 - pin;
    full.segment(problem.offset[d], pin) = part.head(pin);
    full.segment(problem.pinned[d] + 1, after) = part.tail(after);
  };
  // Polycube edges that ARAP leaves non-monotone along their axis (a chart boundary that turns
  // back, e.g. a hairpin beside a corner) fold the charts next to them, and the refinement
  // rarely unfolds that. Such an edge is straightened: a penalty ties each of its vertices to its
  // arc-length position between the edge's two ends, and ARAP runs again.
  const std::vector<ChartBoundaryChain> chains = TraceChartBoundaryChains(surface, charts);
  std::vector<char> straightened(chains.size(), 0);
  const double straighteningWeight = 100.0;
  std::array<std::vector<MapProblem::LinearPenalty>, 3> axisPenalties;
  auto assemble = [&](int d) {
    const int n = problem.count[d] - 1;
    pinnedColumn[d] = VecX::Zero(n);
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(16 * problem.numberOfTets);
    std::vector<double> diagonal(n, 0.0);
    for (int t = 0; t < problem.numberOfTets; ++t)
    {
      const Mat34& g = problem.gradients[t];
      const Eigen::Matrix4d local = problem.weights[t] * (g.transpose() * g);
      const Tet& tet = mesh.tets[t];
      for (int a = 0; a < 4; ++a)
      {
        const int ra = reduced(d, problem.index[tet[a]][d]);
        if (ra < 0)
        {
          continue;
        }
        for (int b = 0; b < 4; ++b)
        {
          const int rb = reduced(d, problem.index[tet[b]][d]);
          if (rb < 0)
          {
            pinnedColumn[d][ra] += local(a, b);
          }
          else
          {
            triplets.emplace_back(ra, rb, local(a, b));
            if (ra == rb)
            {
              diagonal[ra] += local(a, b);
            }
          }
        }
      }
    }
    axisPenalties[d].clear();
    const double meanDiagonal = n > 0 ? std::accumulate(diagonal.begin(), diagonal.end(), 0.0) / n : 1.0;
    for (size_t c = 0; c < chains.size(); ++c)
    {
      if (!straightened[c] || chains[c].axis != d)
      {
        continue;
      }
      const ChartBoundaryChain& chain = chains[c];
      const int first = problem.index[chain.vertices.front()][d];
      const int last = problem.index[chain.vertices.back()][d];
      for (size_t i = 1; i + 1 < chain.vertices.size(); ++i)
      {
        // w (u_i - (1 - s) u_first - s u_last)^2, coefficients merged per variable.
        const double s = chain.arcFraction[i];
        const int own = problem.index[chain.vertices[i]][d];
        std::array<std::pair<int, double>, 3> terms = { { { own, 1.0 }, { first, -(1.0 - s) }, { last, -s } } };
        const int ro = reduced(d, own);
        const double w = straighteningWeight * (ro >= 0 ? diagonal[ro] : meanDiagonal);
        axisPenalties[d].push_back({ { own, first, last }, { 1.0, -(1.0 - s), -s }, w });
        for (const auto& [xj, aj] : terms)
        {
          const int rj = reduced(d, xj);
          if (rj < 0)
          {
            continue;
          }
          for (const auto& [xk, ak] : terms)
          {
            const int rk = reduced(d, xk);
            if (rk < 0)
            {
              pinnedColumn[d][rj] += w * aj * ak;
            }
            else
            {
              triplets.emplace_back(rj, rk, w * aj * ak);
            }
          }
        }
      }
    }
    solvers[d].matrix.resize(n, n);
    solvers[d].matrix.setFromTriplets(triplets.begin(), triplets.end());
    solvers[d].direct = n <= this->directSolverLimit;
  };
  auto factorise = [&](std::array<bool, 3> axes) {
  ParallelFor(3, axisThreads, [&](int begin, int end, int) {
    for (int d = begin; d < end; ++d)
    {
      if (!axes[d])
      {
        continue;
      }
      AxisSolver& solver = solvers[d];
      if (solver.direct)
      {
        solver.ldlt.compute(solver.matrix);
        solver.failed = solver.ldlt.info() != Eigen::Success;
      }
      else
      {
        // ARAP's outer iterations stop at a 1e-5 relative energy decrease; inner solves to 1e-6
        // (warm-started) suffice: 16-30 CG iterations instead of 200-300 at 358k tets, same map.
        solver.cg.setTolerance(1e-6);
        solver.cg.setMaxIterations(2000);
        solver.cg.compute(solver.matrix);
        solver.failed = solver.cg.info() != Eigen::Success;
      }
    }
  }, 1);
    for (int d = 0; d < 3; ++d)
    {
      if (axes[d] && solvers[d].failed)
      {
        return d;
      }
    }
    return -1;
  };
  for (int d = 0; d < 3; ++d)
  {
    assemble(d);
  }
  if (const int failedAxis = factorise({ true, true, true }); failedAxis >= 0)
  {
    return finish(false, "PolycubeDeformation: the Laplacian of axis " + std::to_string(failedAxis) +
        " could not be factorised (disconnected tet mesh?).");
  }
  if (!report(0.05))
  {
    result.aborted = true;
    return finish(false, "PolycubeDeformation: aborted.");
  }

  auto now = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  result.setupSeconds = now();
  std::vector<Mat3> rotations(problem.numberOfTets);
  auto runArap = [&](int maxIterations, double progressBegin, double progressEnd) {
  double previousEnergy = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    // Local step: the closest rotation to every tet's Jacobian.
    std::vector<double> partial(problem.threads, 0.0);
    ParallelFor(problem.numberOfTets, problem.threads, [&](int begin, int end, int thread) {
      for (int t = begin; t < end; ++t)
      {
        const Mat3 J = problem.Jacobian(x, t);
        rotations[t] = ClosestRotation(J);
        partial[thread] += problem.weights[t] * (J - rotations[t]).squaredNorm();
      }
    });
    const double energy = std::accumulate(partial.begin(), partial.end(), 0.0);
    if (energy < 1e-24 || previousEnergy - energy < this->arapTolerance * previousEnergy)
    {
      break;
    }
    previousEnergy = energy;
    // Global step: one solve per axis with the rotations as targets.
    ParallelFor(3, axisThreads, [&](int begin, int end, int) {
      for (int d = begin; d < end; ++d)
      {
        VecX rhs = -x[problem.pinned[d]] * pinnedColumn[d];
        for (int t = 0; t < problem.numberOfTets; ++t)
        {
          const Eigen::Matrix<double, 1, 4> row = problem.weights[t] * rotations[t].row(d) * problem.gradients[t];
          const Tet& tet = mesh.tets[t];
          for (int k = 0; k < 4; ++k)
          {
            const int r = reduced(d, problem.index[tet[k]][d]);
            if (r >= 0)
            {
              rhs[r] += row[k];
            }
          }
        }
        const VecX solution = solvers[d].direct ? VecX(solvers[d].ldlt.solve(rhs)) : VecX(solvers[d].cg.solveWithGuess(rhs, gatherAxis(d, x)));
        scatterAxis(d, solution, x);
      }
    }, 1);
    ++result.arapIterations;
    if (!report(progressBegin + (progressEnd - progressBegin) * (iteration + 1) / std::max(1, maxIterations)))
    {
      break;
    }
  }
  };

  runArap(this->maxArapIterations, 0.05, 0.2);
  const double monotonicityTolerance = 1e-9 * surface.BoundingBoxDiagonal();
  for (int round = 0; round < 3 && !aborted; ++round)
  {
    std::array<bool, 3> changed{};
    for (size_t c = 0; c < chains.size(); ++c)
    {
      if (straightened[c] || chains[c].axis < 0)
      {
        continue;
      }
      const ChartBoundaryChain& chain = chains[c];
      const int d = chain.axis;
      const double net = x[problem.index[chain.vertices.back()][d]] - x[problem.index[chain.vertices.front()][d]];
      if (std::abs(net) <= monotonicityTolerance)
      {
        continue; // a collapsed edge: straightening would crush it to a point
      }
      double backward = 0.0;
      for (size_t i = 1; i < chain.vertices.size(); ++i)
      {
        const double step = x[problem.index[chain.vertices[i]][d]] - x[problem.index[chain.vertices[i - 1]][d]];
        backward += std::max(0.0, net > 0.0 ? -step : step);
      }
      if (backward > monotonicityTolerance)
      {
        straightened[c] = 1;
        changed[d] = true;
        ++result.straightenedEdges;
      }
    }
    if (!changed[0] && !changed[1] && !changed[2])
    {
      break;
    }
    for (int d = 0; d < 3; ++d)
    {
      if (changed[d])
      {
        assemble(d);
      }
    }
    if (const int failedAxis = factorise(changed); failedAxis >= 0)
    {
      return finish(false, "PolycubeDeformation: the Laplacian of axis " + std::to_string(failedAxis) +
          " could not be factorised after straightening its edges.");
    }
    runArap(this->maxArapIterations, 0.2 + 0.03 * round, 0.23 + 0.03 * round);
  }

  result.arapSeconds = now() - result.setupSeconds;
  for (const auto& penalties : axisPenalties)
  {
    problem.penalties.insert(problem.penalties.end(), penalties.begin(), penalties.end());
  }
  // --- Foldover-free refinement -----------------------------------------------------------
  int inverted = 0;
  double minDet = problem.MinDeterminant(x, &inverted);
  if (!aborted && (inverted > 0 || minDet < this->minDeterminantTarget))
  {
    const double theta = this->volumeWeight;
    // With a free boundary a large eps makes shrinking everything towards a point cheap (chi
    // stays ~eps/2 while tr(J^T J) -> 0), so eps is capped well below the reference det of 1.
    const double maxEps = 0.1;
    std::vector<VecX> scratch;
    // The global refinement's L-BFGS starts from the inverse of ARAP's Laplacian (plus the
    // straightening penalties): the energy's Hessian near a rotation is about twice it, so the
    // steps follow the mesh's stiffness instead of the raw gradient. Axes solved by conjugate
    // gradients use the Laplacian's diagonal instead of a solve.
    std::array<VecX, 3> axisDiagonal;
    for (int d = 0; d < 3; ++d)
    {
      axisDiagonal[d] = solvers[d].direct ? VecX() : VecX(solvers[d].matrix.diagonal());
    }
    const std::function<void(VecX&)> laplacianInverse = [&](VecX& q) {
      ParallelFor(3, axisThreads, [&](int begin, int end, int) {
        for (int d = begin; d < end; ++d)
        {
          const VecX b = gatherAxis(d, q);
          scatterAxis(d, solvers[d].direct ? VecX(solvers[d].ldlt.solve(b)) : VecX(b.cwiseQuotient(axisDiagonal[d])), q);
          q[problem.pinned[d]] = 0.0;
        }
      }, 1);
    };
    const std::function<void(VecX&)> noPreconditioner;
    auto refine = [&](const MapProblem& active, const std::function<void(VecX&)>& precondition, int maxOuter,
                    double progressBegin, double progressEnd) {
    double eps = std::min(maxEps, std::sqrt(1e-10 + 0.04 * std::pow(std::min(minDet, 0.0), 2)));
    for (int outer = 0; outer < maxOuter && !aborted; ++outer)
    {
      const double before = active.Energy(x, eps, theta, nullptr, scratch);
      result.lbfgsIterations += MinimizeLbfgs(active, x, eps, theta, this->maxLbfgsIterations, eps > 1e-10,
        [&]() { return !aborted; }, precondition);
      const double after = active.Energy(x, eps, theta, nullptr, scratch);
      minDet = active.MinDeterminant(x, &inverted);
      ++result.untangleIterations;
      report(progressBegin + (progressEnd - progressBegin) * (outer + 1) / maxOuter);
      const double sigma = std::max(1.0 - after / before, 0.1);
      const double mu = (1.0 - sigma) * Chi(minDet, eps);
      const bool stalled = std::abs(before - after) <= 1e-4 * std::abs(after);
      if (minDet > std::max(0.0, this->minDeterminantTarget) && stalled)
      {
        break;
      }
      eps = minDet < mu ? std::min(maxEps, 2.0 * std::sqrt(mu * (mu - minDet))) : 1e-10;
    }
    };
    // First locally: only the vertices within a few tet rings of the bad tets and faces move,
    // chart planes fixed, and only the tets touching them are evaluated. On large meshes where
    // ARAP leaves a handful of flat tets this costs a fraction of the global refinement; when it
    // does not untangle everything, the global refinement continues from its result.
    const MapProblem local = LocalProblem(problem, x, planeVariable, this->minDeterminantTarget, 3);
    if (local.numberOfTets > 0 && local.numberOfTets * 4 < problem.numberOfTets)
    {
      refine(local, noPreconditioner, std::min(10, this->maxUntangleIterations), 0.3, 0.5);
      minDet = problem.MinDeterminant(x, &inverted);
      result.localRefinementTets = local.numberOfTets;
    }
    if (!aborted && (inverted > 0 || minDet < this->minDeterminantTarget))
    {
      // (The local problem's frozen variables have no matching factorisation: plain start there.)
      refine(problem, this->preconditionedRefinement ? laplacianInverse : noPreconditioner, this->maxUntangleIterations, 0.5, 1.0);
    }
  }
  result.untangleSeconds = now() - result.setupSeconds - result.arapSeconds;
  if (aborted)
  {
    result.aborted = true;
  }

  // --- Result -----------------------------------------------------------------------------
  result.points.resize(np);
  for (int v = 0; v < np; ++v)
  {
    const auto& id = problem.index[v];
    result.points[v] = Eigen::Vector3d(x[id[0]], x[id[1]], x[id[2]]);
  }
  const int ntet = problem.numberOfTets;
  result.tetDeterminant.resize(ntet);
  result.tetConformal.resize(ntet);
  result.tetStretch.resize(ntet);
  const double inf = std::numeric_limits<double>::infinity();
  ParallelFor(ntet, problem.threads, [&](int begin, int end, int) {
    for (int t = begin; t < end; ++t)
    {
      const Mat3 J = problem.Jacobian(x, t);
      const double det = J.determinant();
      result.tetDeterminant[t] = det;
      if (det > 0.0)
      {
        result.tetConformal[t] = J.squaredNorm() / (3.0 * std::cbrt(det * det));
        const Eigen::Vector3d s = Eigen::JacobiSVD<Mat3>(J).singularValues();
        result.tetStretch[t] = s[0] / s[2];
      }
      else
      {
        result.tetConformal[t] = inf;
        result.tetStretch[t] = inf;
      }
    }
  });
  result.invertedTets = 0;
  result.minDeterminant = inf;
  result.maxDeterminant = -inf;
  for (int t = 0; t < ntet; ++t)
  {
    const double det = result.tetDeterminant[t];
    result.invertedTets += det <= 0.0 ? 1 : 0;
    result.minDeterminant = std::min(result.minDeterminant, det);
    result.maxDeterminant = std::max(result.maxDeterminant, det);
    result.meanConformal += problem.weights[t] * result.tetConformal[t];
    result.meanStretch += problem.weights[t] * result.tetStretch[t];
    result.maxConformal = std::max(result.maxConformal, result.tetConformal[t]);
    result.maxStretch = std::max(result.maxStretch, result.tetStretch[t]);
  }

  // Charts: plane values, planarity, areas, orientation of the boundary.
  const double diagonal = surface.BoundingBoxDiagonal();
  result.chartPlane.assign(nc, 0.0);
  std::vector<double> low(nc, inf), high(nc, -inf), area(nc, 0.0), mappedArea(nc, 0.0);
  result.flippedBoundaryTriangles = 0;
  for (int t = 0; t < nt; ++t)
  {
    const int c = charts.triangleChart[t];
    const int axis = LabelAxis(labels[t]);
    const Triangle& tri = surface.Tri(t);
    for (int k = 0; k < 3; ++k)
    {
      low[c] = std::min(low[c], result.points[tri[k]][axis]);
      high[c] = std::max(high[c], result.points[tri[k]][axis]);
    }
    const Eigen::Vector3d n = 0.5 * (result.points[tri[1]] - result.points[tri[0]]).cross(result.points[tri[2]] - result.points[tri[0]]);
    area[c] += surface.TriangleArea(t);
    mappedArea[c] += n.norm();
    if (n[axis] * LabelSign(labels[t]) <= 0.0)
    {
      ++result.flippedBoundaryTriangles;
    }
  }
  result.chartAreaRatio.assign(nc, 0.0);
  result.planarityError = 0.0;
  std::vector<int> collapsed;
  for (int c = 0; c < nc; ++c)
  {
    result.chartPlane[c] = 0.5 * (low[c] + high[c]);
    result.planarityError = std::max(result.planarityError, (high[c] - low[c]) / diagonal);
    result.chartAreaRatio[c] = area[c] > 0.0 ? mappedArea[c] / area[c] : 0.0;
    if (result.chartAreaRatio[c] < 1e-4)
    {
      collapsed.push_back(c);
    }
  }
  if (result.invertedTets > 0)
  {
    // Charts touching an inverted or flat tet, most affected first.
    std::vector<int> touches(nc, 0);
    std::vector<int> lastTet(nc, -1);
    for (int t = 0; t < ntet; ++t)
    {
      if (result.tetDeterminant[t] > 0.0)
      {
        continue;
      }
      for (int v : mesh.tets[t])
      {
        if (v >= nsv)
        {
          continue;
        }
        for (const int* f = surface.VertexTrianglesBegin(v); f != surface.VertexTrianglesEnd(v); ++f)
        {
          const int c = charts.triangleChart[*f];
          if (lastTet[c] != t)
          {
            lastTet[c] = t;
            ++touches[c];
          }
        }
      }
    }
    std::vector<int> near;
    for (int c = 0; c < nc; ++c)
    {
      if (touches[c] > 0 && std::find(collapsed.begin(), collapsed.end(), c) == collapsed.end())
      {
        near.push_back(c);
      }
    }
    std::sort(near.begin(), near.end(), [&](int a, int b) { return touches[a] > touches[b]; });
    collapsed.insert(collapsed.end(), near.begin(), near.end());
  }
  result.collapsedCharts = collapsed;

  std::ostringstream summary;
  if (result.aborted)
  {
    return finish(false, "PolycubeDeformation: aborted.");
  }
  if (result.invertedTets > 0 || result.flippedBoundaryTriangles > 0 || !collapsed.empty())
  {
    summary << "PolycubeDeformation: no valid map found: " << result.invertedTets << " inverted or flat tets, "
            << result.flippedBoundaryTriangles << " boundary triangles facing against their label";
    if (!collapsed.empty())
    {
      summary << "; collapsed or affected charts: " << JoinIds(collapsed);
    }
    // Name the likely cause when the labeling has it: a polycube edge that turns back.
    checker.SetReportTurningBoundaries(true);
    const RealisabilityReport& turning = checker.Evaluate(surface, labels, charts);
    for (int i = 0; i < turning.turningBoundaries && i < 4; ++i)
    {
      summary << (i == 0 ? "; the edge between charts " : ", between charts ") << turning.turningCharts[i][0]
              << " and " << turning.turningCharts[i][1] << " turns back by " << turning.turningRetreat[i]
              << " at surface vertex " << turning.turningVertexIds[i];
      if (i + 1 == turning.turningBoundaries || i == 3)
      {
        summary << " (relabel there so that the boundary runs one way along its axis)";
      }
    }
    summary << ".";
    return finish(false, summary.str());
  }
  summary << "PolycubeDeformation: valid map, " << ntet << " tets, min det J " << result.minDeterminant
          << ", mean/max stretch " << result.meanStretch << "/" << result.maxStretch << ".";
  return finish(true, summary.str());
}

} // namespace polycube
