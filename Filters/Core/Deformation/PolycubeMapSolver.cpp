#include "PolycubeMapSolver.h"

#include "ConstrainedSimplexSplit.h"
#include "Labels.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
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

PolycubeMapSolver::PolycubeMapSolver(const PolycubeDeformation& settingsIn, const std::function<bool(double)>& progressIn,
  const TriangleMesh& surfaceIn, const std::vector<int>& labelsIn, const TetMesh& inputMeshIn, PolycubeMapResult& resultIn)
  : settings(settingsIn)
  , progress(progressIn)
  , surface(surfaceIn)
  , labels(labelsIn)
  , inputMesh(inputMeshIn)
  , result(resultIn)
  , axisThreads(settingsIn.GetNumberOfThreads() > 1 ? 3 : 1)
  , arap(this->problem, this->axisThreads, settingsIn.GetDirectSolverLimit())
{
}

bool PolycubeMapSolver::Run()
{
  this->start = std::chrono::steady_clock::now();
  this->result = PolycubeMapResult();
  if (!this->CheckInput() || !this->CheckLabeling())
  {
    return false;
  }
  this->SplitConstrainedSimplices();
  this->NumberVariables();
  if (!this->SetTetGeometry())
  {
    return false;
  }
  this->SetBoundaryFaces();
  this->StartAtMeanCoordinates();
  if (!this->SetUpArap())
  {
    return false;
  }
  this->result.setupSeconds = this->Elapsed();
  this->RunArap(this->settings.GetMaxArapIterations(), 0.05, 0.2);
  if (!this->StraightenEdges())
  {
    return false;
  }
  this->result.arapSeconds = this->Elapsed() - this->result.setupSeconds;
  for (int d = 0; d < 3; ++d)
  {
    const std::vector<MapProblem::LinearPenalty>& penalties = this->arap.Penalties(d);
    this->problem.penalties.insert(this->problem.penalties.end(), penalties.begin(), penalties.end());
  }
  this->Refine();
  this->result.untangleSeconds = this->Elapsed() - this->result.setupSeconds - this->result.arapSeconds;
  if (this->aborted)
  {
    this->result.aborted = true;
  }
  this->StoreMap();
  return this->Summarise(this->MeasureCharts());
}

bool PolycubeMapSolver::CheckInput()
{
  const int nt = this->surface.NumberOfTriangles();
  const int nsv = this->surface.NumberOfPoints();
  const TetMesh& tets = this->inputMesh;
  if (!this->surface.HasAdjacency())
  {
    return this->Finish(false, "PolycubeDeformation: the surface adjacency is not built.");
  }
  if (static_cast<int>(this->labels.size()) != nt)
  {
    return this->Finish(false, "PolycubeDeformation: " + std::to_string(this->labels.size()) + " labels for " +
        std::to_string(nt) + " triangles.");
  }
  if (tets.numberOfSurfacePoints != nsv || static_cast<int>(tets.boundaryFaces.size()) != nt ||
    tets.NumberOfTets() == 0 || tets.NumberOfPoints() < nsv)
  {
    return this->Finish(false, "PolycubeDeformation: the tet mesh does not match the surface.");
  }
  for (int t = 0; t < nt; ++t)
  {
    if (!IsValidLabel(this->labels[t]))
    {
      return this->Finish(false, "PolycubeDeformation: triangle " + std::to_string(t) + " has label " +
          std::to_string(this->labels[t]) + " outside 0..5.");
    }
  }
  for (const Tet& tet : tets.tets)
  {
    for (int v : tet)
    {
      if (v < 0 || v >= tets.NumberOfPoints())
      {
        return this->Finish(false, "PolycubeDeformation: a tet has an out-of-range vertex.");
      }
    }
  }
  return true;
}

bool PolycubeMapSolver::CheckLabeling()
{
  ComputeCharts(this->surface, this->labels, this->result.charts);
  const ChartSet& charts = this->result.charts;
  const RealisabilityReport& realisability = this->checker.Evaluate(this->surface, this->labels, charts);
  if (realisability.missingLabels > 0)
  {
    std::string missing;
    for (int l : realisability.missingLabelIds)
    {
      missing += std::string(missing.empty() ? "" : " ") + LabelName(l);
    }
    return this->Finish(false, "PolycubeDeformation: invalid labeling, no chart has label " + missing +
        " (a polycube needs all six).");
  }
  // An open edge and opposite labels across an edge are reported in the order a scan of the
  // triangles' edges meets them. Opposite labels would fold the surface flat there.
  const EdgePosition open = this->FirstOpenEdge();
  const EdgePosition opposite = this->FirstOppositeEdge(realisability);
  if (open < opposite)
  {
    return this->Finish(false, "PolycubeDeformation: the surface is not closed and manifold (triangle " +
        std::to_string(open.first) + ").");
  }
  if (opposite.first < this->surface.NumberOfTriangles())
  {
    const int t = opposite.first;
    const int n = this->surface.TriangleNeighbor(t, opposite.second);
    this->result.collapsedCharts = { charts.triangleChart[t], charts.triangleChart[n] };
    return this->Finish(false, "PolycubeDeformation: invalid labeling, charts " +
        std::to_string(this->result.collapsedCharts[0]) + " (" + LabelName(this->labels[t]) + ") and " +
        std::to_string(this->result.collapsedCharts[1]) + " (" + LabelName(this->labels[n]) +
        ") have opposite labels across an edge.");
  }
  // A chart that does not border both other axes has edges in one direction only.
  if (realisability.chartsMissingAxis > 0)
  {
    const int c = realisability.chartsMissingAxisIds[0];
    this->result.collapsedCharts = { c };
    return this->Finish(false, "PolycubeDeformation: invalid labeling, chart " + std::to_string(c) + " (" +
        LabelName(charts.chartLabel[c]) + ") does not border charts of both other axes, so it would collapse.");
  }
  if (this->surface.NumberOfPoints() >= (1 << 21))
  {
    return this->Finish(false, "PolycubeDeformation: more than 2^21 surface points are not supported.");
  }
  // A triangle whose three vertices share a plane of another axis than its own becomes a
  // segment: the surface is too coarse along that chart boundary for this labeling
  // (RefineDegenerateTriangles splits such triangles).
  const std::vector<int>& degenerate = realisability.flattenedTriangleIds;
  if (!degenerate.empty())
  {
    std::vector<int>& collapsed = this->result.collapsedCharts;
    for (int t : degenerate)
    {
      collapsed.push_back(charts.triangleChart[t]);
    }
    std::sort(collapsed.begin(), collapsed.end());
    collapsed.erase(std::unique(collapsed.begin(), collapsed.end()), collapsed.end());
    return this->Finish(false, "PolycubeDeformation: " + std::to_string(degenerate.size()) + " triangles (first " +
        std::to_string(degenerate[0]) + ") have all three vertices on one plane of another axis "
        "and would degenerate; refine the surface along the chart boundaries (RefineDegenerateTriangles). Charts: " +
        JoinIds(collapsed) + ".");
  }
  return true;
}

PolycubeMapSolver::EdgePosition PolycubeMapSolver::FirstOpenEdge() const
{
  const int nt = this->surface.NumberOfTriangles();
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (this->surface.TriangleNeighbor(t, k) < 0)
      {
        return { t, k };
      }
    }
  }
  return { nt, 0 };
}

PolycubeMapSolver::EdgePosition PolycubeMapSolver::FirstOppositeEdge(const RealisabilityReport& realisability) const
{
  EdgePosition first(this->surface.NumberOfTriangles(), 0);
  for (int e : realisability.oppositeEdgeIds)
  {
    // The scan meets an edge first from its lower triangle.
    const int t = std::min(this->surface.EdgeTriangle(e, 0), this->surface.EdgeTriangle(e, 1));
    for (int k = 0; k < 3; ++k)
    {
      if (this->surface.TriangleEdge(t, k) == e)
      {
        first = std::min(first, EdgePosition(t, k));
      }
    }
  }
  return first;
}

void PolycubeMapSolver::SplitConstrainedSimplices()
{
  this->result.mesh = this->inputMesh;
  this->result.insertedPoints =
    polycube::SplitConstrainedSimplices(this->result.mesh, this->surface, this->checker.GetPlaneSets());
}

void PolycubeMapSolver::NumberVariables()
{
  const TetMesh& mesh = this->result.mesh;
  const std::array<std::vector<int>, 3>& planeSets = this->checker.GetPlaneSets();
  const int nsv = this->surface.NumberOfPoints();
  MapProblem& p = this->problem;
  p.threads = this->settings.GetNumberOfThreads();
  p.numberOfTets = mesh.NumberOfTets();
  p.numberOfPoints = mesh.NumberOfPoints();
  p.tets = mesh.tets;
  const int np = p.numberOfPoints;
  p.index.resize(np);
  for (int d = 0, offset = 0; d < 3; ++d)
  {
    // Plane sets are named by chart ids; variables are numbered in order of first vertex.
    std::vector<int> setVariable(this->result.charts.NumberOfCharts(), -1);
    int count = 0;
    for (int v = 0; v < np; ++v)
    {
      if (v < nsv && planeSets[d][v] >= 0)
      {
        const int s = planeSets[d][v];
        if (setVariable[s] < 0)
        {
          setVariable[s] = count++;
        }
        p.index[v][d] = offset + setVariable[s];
      }
      else
      {
        p.index[v][d] = offset + count++;
      }
    }
    p.offset[d] = offset;
    p.count[d] = count;
    p.pinned[d] = p.index[0][d];
    offset += count;
  }
  p.IndexTets();
  const int nx = p.offset[2] + p.count[2];
  this->planeVariable.assign(nx, 0);
  for (int v = 0; v < nsv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      if (planeSets[d][v] >= 0)
      {
        this->planeVariable[p.index[v][d]] = 1;
      }
    }
  }
}

bool PolycubeMapSolver::SetTetGeometry()
{
  const TetMesh& mesh = this->result.mesh;
  MapProblem& p = this->problem;
  p.gradients.resize(p.numberOfTets);
  p.weights.resize(p.numberOfTets);
  double totalVolume = 0.0;
  for (int t = 0; t < p.numberOfTets; ++t)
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
      return this->Finish(false, "PolycubeDeformation: tet " + std::to_string(t) +
          " of the input mesh is not positively oriented.");
    }
    const Mat3 inv = Dm.inverse();
    Mat34 g;
    for (int k = 0; k < 3; ++k)
    {
      g.col(k + 1) = inv.row(k).transpose();
    }
    g.col(0) = -(g.col(1) + g.col(2) + g.col(3));
    p.gradients[t] = g;
    p.weights[t] = vol;
    totalVolume += vol;
  }
  for (double& w : p.weights)
  {
    w /= totalVolume;
  }
  return true;
}

void PolycubeMapSolver::SetBoundaryFaces()
{
  const double boundaryWeight = this->settings.GetBoundaryWeight();
  if (!(boundaryWeight > 0.0))
  {
    return;
  }
  const TriangleMesh& s = this->surface;
  const int nt = s.NumberOfTriangles();
  MapProblem& p = this->problem;
  double totalArea = 0.0;
  for (int t = 0; t < nt; ++t)
  {
    totalArea += s.TriangleArea(t);
  }
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = s.Tri(t);
    const Eigen::Vector3d e1 = s.Point(tri[1]) - s.Point(tri[0]);
    const Eigen::Vector3d e2 = s.Point(tri[2]) - s.Point(tri[0]);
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
    const int axis = LabelAxis(this->labels[t]);
    // (axis+1, axis+2) is right-handed about +axis; a face of a negative label swaps them.
    std::array<int, 2> ax = { (axis + 1) % 3, (axis + 2) % 3 };
    if (LabelSign(this->labels[t]) < 0)
    {
      std::swap(ax[0], ax[1]);
    }
    p.faces.push_back(tri);
    p.faceAxes.push_back(ax);
    p.faceInverse.push_back(dm.inverse());
    p.faceWeights.push_back(boundaryWeight * area / totalArea);
  }
}

void PolycubeMapSolver::StartAtMeanCoordinates()
{
  const TetMesh& mesh = this->result.mesh;
  const MapProblem& p = this->problem;
  const int nx = p.offset[2] + p.count[2];
  this->x = VecX::Zero(nx);
  VecX members = VecX::Zero(nx);
  for (int v = 0; v < p.numberOfPoints; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      this->x[p.index[v][d]] += mesh.points[v][d];
      members[p.index[v][d]] += 1.0;
    }
  }
  this->x = this->x.cwiseQuotient(members);
}

bool PolycubeMapSolver::SetUpArap()
{
  this->chains = TraceChartBoundaryChains(this->surface, this->result.charts);
  this->straightened.assign(this->chains.size(), 0);
  for (int d = 0; d < 3; ++d)
  {
    this->arap.Assemble(d, this->chains, this->straightened);
  }
  if (const int failedAxis = this->arap.Factorise({ true, true, true }); failedAxis >= 0)
  {
    return this->Finish(false, "PolycubeDeformation: the Laplacian of axis " + std::to_string(failedAxis) +
        " could not be factorised (disconnected tet mesh?).");
  }
  if (!this->Report(0.05))
  {
    this->result.aborted = true;
    return this->Finish(false, "PolycubeDeformation: aborted.");
  }
  this->rotations.resize(this->problem.numberOfTets);
  return true;
}

void PolycubeMapSolver::RunArap(int maxIterations, double progressBegin, double progressEnd)
{
  const MapProblem& p = this->problem;
  const TetMesh& mesh = this->result.mesh;
  VecX& x = this->x;
  double previousEnergy = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    // Local step: the closest rotation to every tet's Jacobian.
    std::vector<double> partial(p.threads, 0.0);
    ParallelFor(p.numberOfTets, p.threads, [&](int begin, int end, int thread) {
      for (int t = begin; t < end; ++t)
      {
        const Mat3 J = p.Jacobian(x, t);
        this->rotations[t] = ClosestRotation(J);
        partial[thread] += p.weights[t] * (J - this->rotations[t]).squaredNorm();
      }
    });
    const double energy = std::accumulate(partial.begin(), partial.end(), 0.0);
    if (energy < 1e-24 || previousEnergy - energy < this->settings.GetArapTolerance() * previousEnergy)
    {
      break;
    }
    previousEnergy = energy;
    // Global step: one solve per axis with the rotations as targets.
    ParallelFor(3, this->axisThreads, [&](int begin, int end, int) {
      for (int d = begin; d < end; ++d)
      {
        VecX rhs = this->arap.PinnedRightSide(d, x);
        for (int t = 0; t < p.numberOfTets; ++t)
        {
          const Eigen::Matrix<double, 1, 4> row = p.weights[t] * this->rotations[t].row(d) * p.gradients[t];
          const Tet& tet = mesh.tets[t];
          for (int k = 0; k < 4; ++k)
          {
            const int r = this->arap.Reduced(d, p.index[tet[k]][d]);
            if (r >= 0)
            {
              rhs[r] += row[k];
            }
          }
        }
        this->arap.Solve(d, rhs, x);
      }
    }, 1);
    ++this->result.arapIterations;
    if (!this->Report(progressBegin + (progressEnd - progressBegin) * (iteration + 1) / std::max(1, maxIterations)))
    {
      break;
    }
  }
}

std::array<bool, 3> PolycubeMapSolver::MarkNonMonotoneChains(double tolerance)
{
  const MapProblem& p = this->problem;
  std::array<bool, 3> changed{};
  for (size_t c = 0; c < this->chains.size(); ++c)
  {
    if (this->straightened[c] || this->chains[c].axis < 0)
    {
      continue;
    }
    const ChartBoundaryChain& chain = this->chains[c];
    const int d = chain.axis;
    const double net = this->x[p.index[chain.vertices.back()][d]] - this->x[p.index[chain.vertices.front()][d]];
    if (std::abs(net) <= tolerance)
    {
      continue; // a collapsed edge: straightening would crush it to a point
    }
    double backward = 0.0;
    for (size_t i = 1; i < chain.vertices.size(); ++i)
    {
      const double step = this->x[p.index[chain.vertices[i]][d]] - this->x[p.index[chain.vertices[i - 1]][d]];
      backward += std::max(0.0, net > 0.0 ? -step : step);
    }
    if (backward > tolerance)
    {
      this->straightened[c] = 1;
      changed[d] = true;
      ++this->result.straightenedEdges;
    }
  }
  return changed;
}

bool PolycubeMapSolver::StraightenEdges()
{
  // A polycube edge that ARAP leaves non-monotone along its axis (a chart boundary that turns
  // back, e.g. a hairpin beside a corner) folds the charts next to it, and the refinement rarely
  // unfolds that.
  const double monotonicityTolerance = 1e-9 * this->surface.BoundingBoxDiagonal();
  for (int round = 0; round < 3 && !this->aborted; ++round)
  {
    const std::array<bool, 3> changed = this->MarkNonMonotoneChains(monotonicityTolerance);
    if (!changed[0] && !changed[1] && !changed[2])
    {
      break;
    }
    for (int d = 0; d < 3; ++d)
    {
      if (changed[d])
      {
        this->arap.Assemble(d, this->chains, this->straightened);
      }
    }
    if (const int failedAxis = this->arap.Factorise(changed); failedAxis >= 0)
    {
      return this->Finish(false, "PolycubeDeformation: the Laplacian of axis " + std::to_string(failedAxis) +
          " could not be factorised after straightening its edges.");
    }
    this->RunArap(this->settings.GetMaxArapIterations(), 0.2 + 0.03 * round, 0.23 + 0.03 * round);
  }
  return true;
}

void PolycubeMapSolver::RefineProblem(const MapProblem& active, const std::function<void(VecX&)>& precondition,
  int maxOuter, double progressBegin, double progressEnd)
{
  const double theta = this->settings.GetVolumeWeight();
  const double target = this->settings.GetMinDeterminantTarget();
  // With a free boundary a large eps makes shrinking everything towards a point cheap (chi
  // stays ~eps/2 while tr(J^T J) -> 0), so eps is capped well below the reference det of 1.
  const double maxEps = 0.1;
  std::vector<VecX> scratch;
  double eps = std::min(maxEps, std::sqrt(1e-10 + 0.04 * std::pow(std::min(this->minDet, 0.0), 2)));
  for (int outer = 0; outer < maxOuter && !this->aborted; ++outer)
  {
    const double before = active.Energy(this->x, eps, theta, nullptr, scratch);
    this->result.lbfgsIterations += MinimizeLbfgs(active, this->x, eps, theta, this->settings.GetMaxLbfgsIterations(),
      eps > 1e-10, [this]() { return !this->aborted; }, precondition);
    const double after = active.Energy(this->x, eps, theta, nullptr, scratch);
    this->minDet = active.MinDeterminant(this->x, &this->inverted);
    ++this->result.untangleIterations;
    this->Report(progressBegin + (progressEnd - progressBegin) * (outer + 1) / maxOuter);
    if (this->StuckAtSplittableFlips())
    {
      this->result.stoppedAtSplittableFlips = true;
      break;
    }
    if (&active == &this->problem && outer + 1 == PolycubeDeformation::HopelessCheckIterations &&
      this->inverted > this->settings.GetHopelessInvertedFraction() * active.numberOfTets &&
      this->settings.GetHopelessInvertedFraction() > 0.0)
    {
      this->result.stoppedAsHopeless = true;
      break;
    }
    const double sigma = std::max(1.0 - after / before, 0.1);
    const double mu = (1.0 - sigma) * Chi(this->minDet, eps);
    const bool stalled = std::abs(before - after) <= 1e-4 * std::abs(after);
    if (this->minDet > std::max(0.0, target) && stalled)
    {
      break;
    }
    eps = this->minDet < mu ? std::min(maxEps, 2.0 * std::sqrt(mu * (mu - this->minDet))) : 1e-10;
  }
}

void PolycubeMapSolver::Refine()
{
  const double target = this->settings.GetMinDeterminantTarget();
  const int maxOuter = this->settings.GetMaxUntangleIterations();
  this->minDet = this->problem.MinDeterminant(this->x, &this->inverted);
  if (this->aborted || !(this->inverted > 0 || this->minDet < target))
  {
    return;
  }
  // The global refinement's L-BFGS starts from the inverse of ARAP's matrices (Laplacian plus
  // straightening penalties): the energy's Hessian near a rotation is about twice it, so the
  // steps follow the mesh's stiffness instead of the raw gradient. Axes solved by conjugate
  // gradients use the matrix diagonal instead of a solve.
  this->arap.PrepareInverse();
  const std::function<void(VecX&)> laplacianInverse = [this](VecX& q) { this->arap.ApplyInverse(q); };
  const std::function<void(VecX&)> noPreconditioner;
  // First locally: only the vertices within a few tet rings of the bad tets and faces move,
  // chart planes fixed, and only the tets touching them are evaluated; a handful of bad tets in
  // a large mesh then cost a fraction of a global refinement, which continues from the result
  // when something is left inverted.
  const MapProblem local = LocalProblem(this->problem, this->x, this->planeVariable, target, 3);
  if (local.numberOfTets > 0 && local.numberOfTets * 4 < this->problem.numberOfTets)
  {
    this->RefineProblem(local, noPreconditioner, std::min(10, maxOuter), 0.3, 0.5);
    this->minDet = this->problem.MinDeterminant(this->x, &this->inverted);
    this->result.localRefinementTets = local.numberOfTets;
  }
  if (!this->aborted && !this->result.stoppedAtSplittableFlips && (this->inverted > 0 || this->minDet < target))
  {
    // (The local problem's frozen variables have no matching factorisation: plain start there.)
    this->RefineProblem(this->problem, this->settings.GetPreconditionedRefinement() ? laplacianInverse : noPreconditioner,
      maxOuter, 0.5, 1.0);
  }
}

void PolycubeMapSolver::StoreMap()
{
  const MapProblem& p = this->problem;
  PolycubeMapResult& r = this->result;
  r.points.resize(p.numberOfPoints);
  for (int v = 0; v < p.numberOfPoints; ++v)
  {
    const auto& id = p.index[v];
    r.points[v] = Eigen::Vector3d(this->x[id[0]], this->x[id[1]], this->x[id[2]]);
  }
  const int ntet = p.numberOfTets;
  r.tetDeterminant.resize(ntet);
  r.tetConformal.resize(ntet);
  r.tetStretch.resize(ntet);
  const double inf = std::numeric_limits<double>::infinity();
  ParallelFor(ntet, p.threads, [&](int begin, int end, int) {
    for (int t = begin; t < end; ++t)
    {
      const Mat3 J = p.Jacobian(this->x, t);
      const double det = J.determinant();
      r.tetDeterminant[t] = det;
      if (det > 0.0)
      {
        r.tetConformal[t] = J.squaredNorm() / (3.0 * std::cbrt(det * det));
        const Eigen::Vector3d s = Eigen::JacobiSVD<Mat3>(J).singularValues();
        r.tetStretch[t] = s[0] / s[2];
      }
      else
      {
        r.tetConformal[t] = inf;
        r.tetStretch[t] = inf;
      }
    }
  });
  r.invertedTets = 0;
  r.minDeterminant = inf;
  r.maxDeterminant = -inf;
  for (int t = 0; t < ntet; ++t)
  {
    const double det = r.tetDeterminant[t];
    r.invertedTets += det <= 0.0 ? 1 : 0;
    r.minDeterminant = std::min(r.minDeterminant, det);
    r.maxDeterminant = std::max(r.maxDeterminant, det);
    r.meanConformal += p.weights[t] * r.tetConformal[t];
    r.meanStretch += p.weights[t] * r.tetStretch[t];
    r.maxConformal = std::max(r.maxConformal, r.tetConformal[t]);
    r.maxStretch = std::max(r.maxStretch, r.tetStretch[t]);
  }
}

std::vector<int> PolycubeMapSolver::MeasureCharts()
{
  PolycubeMapResult& r = this->result;
  const ChartSet& charts = r.charts;
  const int nc = charts.NumberOfCharts();
  const double inf = std::numeric_limits<double>::infinity();
  const double diagonal = this->surface.BoundingBoxDiagonal();
  r.chartPlane.assign(nc, 0.0);
  std::vector<double> low(nc, inf), high(nc, -inf), area(nc, 0.0), mappedArea(nc, 0.0);
  r.flippedBoundaryTriangles = 0;
  for (int t = 0; t < this->surface.NumberOfTriangles(); ++t)
  {
    const int c = charts.triangleChart[t];
    const int axis = LabelAxis(this->labels[t]);
    const Triangle& tri = this->surface.Tri(t);
    for (int k = 0; k < 3; ++k)
    {
      low[c] = std::min(low[c], r.points[tri[k]][axis]);
      high[c] = std::max(high[c], r.points[tri[k]][axis]);
    }
    const Eigen::Vector3d n = 0.5 * (r.points[tri[1]] - r.points[tri[0]]).cross(r.points[tri[2]] - r.points[tri[0]]);
    area[c] += this->surface.TriangleArea(t);
    mappedArea[c] += n.norm();
    if (n[axis] * LabelSign(this->labels[t]) <= 0.0)
    {
      ++r.flippedBoundaryTriangles;
    }
  }
  r.chartAreaRatio.assign(nc, 0.0);
  r.planarityError = 0.0;
  std::vector<int> collapsed;
  for (int c = 0; c < nc; ++c)
  {
    r.chartPlane[c] = 0.5 * (low[c] + high[c]);
    r.planarityError = std::max(r.planarityError, (high[c] - low[c]) / diagonal);
    r.chartAreaRatio[c] = area[c] > 0.0 ? mappedArea[c] / area[c] : 0.0;
    if (r.chartAreaRatio[c] < 1e-4)
    {
      collapsed.push_back(c);
    }
  }
  if (r.invertedTets > 0)
  {
    const std::vector<int> near = this->ChartsNearInvertedTets(collapsed);
    collapsed.insert(collapsed.end(), near.begin(), near.end());
  }
  r.collapsedCharts = collapsed;
  return collapsed;
}

bool PolycubeMapSolver::StuckAtSplittableFlips()
{
  const std::vector<int>& candidates = this->settings.GetSplittableTriangles();
  if (candidates.empty())
  {
    return false;
  }
  const int nt = this->surface.NumberOfTriangles();
  if (this->nearSplittable.empty())
  {
    this->nearSplittable.assign(this->surface.NumberOfPoints(), 0);
    for (int t : candidates)
    {
      if (t >= 0 && t < nt)
      {
        for (int v : this->surface.Tri(t))
        {
          this->nearSplittable[v] = 1;
        }
      }
    }
  }
  int flipped = 0;
  bool allNear = true;
  for (int t = 0; t < nt && allNear; ++t)
  {
    const Triangle& tri = this->surface.Tri(t);
    std::array<Eigen::Vector3d, 3> q;
    for (int k = 0; k < 3; ++k)
    {
      const auto& id = this->problem.index[tri[k]];
      q[k] = Eigen::Vector3d(this->x[id[0]], this->x[id[1]], this->x[id[2]]);
    }
    const int label = this->labels[t];
    if ((q[1] - q[0]).cross(q[2] - q[0])[LabelAxis(label)] * LabelSign(label) <= 0.0)
    {
      ++flipped;
      allNear = this->nearSplittable[tri[0]] || this->nearSplittable[tri[1]] || this->nearSplittable[tri[2]];
    }
  }
  this->stuckIterations = flipped > 0 && allNear ? this->stuckIterations + 1 : 0;
  return this->stuckIterations >= PolycubeDeformation::StuckOuterIterations;
}

std::vector<int> PolycubeMapSolver::ChartsNearInvertedTets(const std::vector<int>& collapsed) const
{
  const ChartSet& charts = this->result.charts;
  const int nc = charts.NumberOfCharts();
  const int nsv = this->surface.NumberOfPoints();
  std::vector<int> touches(nc, 0);
  std::vector<int> lastTet(nc, -1);
  for (int t = 0; t < this->problem.numberOfTets; ++t)
  {
    if (this->result.tetDeterminant[t] > 0.0)
    {
      continue;
    }
    for (int v : this->result.mesh.tets[t])
    {
      if (v >= nsv)
      {
        continue;
      }
      for (const int* f = this->surface.VertexTrianglesBegin(v); f != this->surface.VertexTrianglesEnd(v); ++f)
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
  return near;
}

std::string PolycubeMapSolver::TurningBoundaryHint()
{
  this->checker.SetReportTurningBoundaries(true);
  const RealisabilityReport& realisability = this->checker.Evaluate(this->surface, this->labels, this->result.charts);
  std::ostringstream hint;
  for (int i = 0; i < realisability.turningBoundaries && i < 4; ++i)
  {
    hint << (i == 0 ? "; the edge between charts " : ", between charts ") << realisability.turningCharts[i][0]
         << " and " << realisability.turningCharts[i][1] << " turns back by " << realisability.turningRetreat[i]
         << " at surface vertex " << realisability.turningVertexIds[i];
    if (i + 1 == realisability.turningBoundaries || i == 3)
    {
      hint << " (relabel there so that the boundary runs one way along its axis)";
    }
  }
  return hint.str();
}

bool PolycubeMapSolver::Summarise(const std::vector<int>& collapsed)
{
  const PolycubeMapResult& r = this->result;
  std::ostringstream summary;
  if (r.aborted)
  {
    return this->Finish(false, "PolycubeDeformation: aborted.");
  }
  if (r.invertedTets > 0 || r.flippedBoundaryTriangles > 0 || !collapsed.empty())
  {
    summary << "PolycubeDeformation: no valid map found: " << r.invertedTets << " inverted or flat tets, "
            << r.flippedBoundaryTriangles << " boundary triangles facing against their label";
    if (!collapsed.empty())
    {
      summary << "; collapsed or affected charts: " << JoinIds(collapsed);
    }
    if (r.stoppedAsHopeless)
    {
      summary << " (the refinement stopped after " << PolycubeDeformation::HopelessCheckIterations
              << " iterations with more than " << 100.0 * this->settings.GetHopelessInvertedFraction()
              << " % of the tets inverted)";
    }
    // Name the likely cause when the labeling has it: a polycube edge that turns back.
    summary << this->TurningBoundaryHint() << ".";
    return this->Finish(false, summary.str());
  }
  summary << "PolycubeDeformation: valid map, " << this->problem.numberOfTets << " tets, min det J " << r.minDeterminant
          << ", mean/max stretch " << r.meanStretch << "/" << r.maxStretch << ".";
  return this->Finish(true, summary.str());
}

bool PolycubeMapSolver::Report(double fraction)
{
  if (!this->aborted && this->progress && !this->progress(std::min(1.0, std::max(0.0, fraction))))
  {
    this->aborted = true;
  }
  return !this->aborted;
}

bool PolycubeMapSolver::Finish(bool ok, const std::string& message)
{
  this->result.ok = ok;
  this->result.message = message;
  this->result.seconds = this->Elapsed();
  return ok;
}

double PolycubeMapSolver::Elapsed() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->start).count();
}

} // namespace polycube
