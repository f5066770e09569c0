#include "PolycubeDeformation.h"
#include "UnionFind.h"

#include "Tetrahedralizer.h"

#include "Labels.h"
#include "RealisabilityChecker.h"
#include "ValidityChecker.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <unordered_set>

namespace polycube
{

namespace
{
using Mat3 = Eigen::Matrix3d;
using Mat34 = Eigen::Matrix<double, 3, 4>;
using VecX = Eigen::VectorXd;

// Runs work(begin, end, thread) on `threads` contiguous slices of [0, n).
template <typename Work>
void ParallelFor(int n, int threads, Work&& work, int minimumSize = 2000)
{
  if (threads <= 1 || n < minimumSize)
  {
    work(0, n, 0);
    return;
  }
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i)
  {
    pool.emplace_back([&, i]() { work(static_cast<long long>(n) * i / threads, static_cast<long long>(n) * (i + 1) / threads, i); });
  }
  work(0, n / threads, 0);
  for (std::thread& t : pool)
  {
    t.join();
  }
}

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

double Chi(double d, double eps) { return 0.5 * (d + std::sqrt(eps * eps + d * d)); }
double ChiDerivative(double d, double eps) { return 0.5 * (1.0 + d / std::sqrt(eps * eps + d * d)); }

// Everything the solver needs about the tet mesh and the variable sharing, flat.
struct Problem
{
  int numberOfTets = 0;
  int numberOfPoints = 0;
  std::vector<Tet> tets;
  std::vector<Mat34> gradients;          // columns: gradient of each barycentric coordinate
  std::vector<double> weights;           // tet volume / total volume
  std::vector<std::array<int, 3>> index; // per vertex, index of its coordinate d in X
  // Per tet, index[tet[k]][d] at 3 k + d: one indirection less in the per-tet loops, which
  // dominate the refinement (call IndexTets after setting tets and index).
  std::vector<std::array<int, 12>> tetVariables;
  std::array<int, 3> offset{};           // start of axis d in X
  std::array<int, 3> count{};            // variables of axis d
  std::array<int, 3> pinned{};           // index in X of the pinned variable of each axis
  int threads = 1;
  // Boundary faces: in-plane (2D) Jacobians of the chart map, so that a chart cannot fold within
  // its plane (tets alone allow it: they wrap around the fold with positive volume).
  std::vector<std::array<int, 3>> faces;
  std::vector<std::array<int, 2>> faceAxes;  // the two in-plane axes, ordered so that det > 0 is right
  std::vector<Eigen::Matrix2d> faceInverse;  // inverse of the reference 2D edge matrix
  std::vector<double> faceWeights;           // area / total area x boundary weight
  // Quadratic penalties weight * (sum_k coefficient[k] x[variable[k]])^2 that keep straightened
  // polycube edges straight (see ChartBoundaryChain).
  struct LinearPenalty
  {
    std::array<int, 3> variable{};
    std::array<double, 3> coefficient{};
    double weight = 0.0;
  };
  std::vector<LinearPenalty> penalties;
  // Variables held fixed besides the pinned ones (empty: none); set for a local refinement.
  std::vector<char> frozen;

  Eigen::Matrix2d FaceJacobian(const VecX& x, int f) const
  {
    const std::array<int, 3>& tri = this->faces[f];
    const std::array<int, 2>& ax = this->faceAxes[f];
    Eigen::Matrix2d ds;
    for (int r = 0; r < 2; ++r)
    {
      const double u0 = x[this->index[tri[0]][ax[r]]];
      ds(r, 0) = x[this->index[tri[1]][ax[r]]] - u0;
      ds(r, 1) = x[this->index[tri[2]][ax[r]]] - u0;
    }
    return ds * this->faceInverse[f];
  }

  void IndexTets()
  {
    this->tetVariables.resize(this->tets.size());
    for (size_t t = 0; t < this->tets.size(); ++t)
    {
      for (int k = 0; k < 4; ++k)
      {
        for (int d = 0; d < 3; ++d)
        {
          this->tetVariables[t][3 * k + d] = this->index[this->tets[t][k]][d];
        }
      }
    }
  }

  Mat34 Corners(const VecX& x, int t) const
  {
    const std::array<int, 12>& id = this->tetVariables[t];
    Mat34 u;
    for (int k = 0; k < 4; ++k)
    {
      u.col(k) = Eigen::Vector3d(x[id[3 * k]], x[id[3 * k + 1]], x[id[3 * k + 2]]);
    }
    return u;
  }

  Mat3 Jacobian(const VecX& x, int t) const { return this->Corners(x, t) * this->gradients[t].transpose(); }

  // Foldover-free energy and its gradient (when grad != nullptr). Returns +inf on NaN.
  double Energy(const VecX& x, double eps, double theta, VecX* grad, std::vector<VecX>& scratch, int* inverted = nullptr) const
  {
    const int nt = this->numberOfTets;
    std::vector<double> partial(this->threads, 0.0);
    std::vector<int> negative(this->threads, 0);
    if (grad)
    {
      scratch.resize(this->threads);
      for (VecX& s : scratch)
      {
        s.setZero(x.size());
      }
    }
    ParallelFor(nt, this->threads, [&](int begin, int end, int thread) {
      double e = 0.0;
      VecX* g = grad ? &scratch[thread] : nullptr;
      for (int t = begin; t < end; ++t)
      {
        const Mat3 J = this->Jacobian(x, t);
        Mat3 C;
        C.row(0) = J.row(1).cross(J.row(2));
        C.row(1) = J.row(2).cross(J.row(0));
        C.row(2) = J.row(0).cross(J.row(1));
        const double det = J.row(0).dot(C.row(0));
        negative[thread] += det <= 0.0 ? 1 : 0;
        // Chi and its derivative share the square root (same values as Chi / ChiDerivative).
        const double root = std::sqrt(eps * eps + det * det);
        const double c = 0.5 * (det + root);
        const double tr = J.squaredNorm();
        const double c23 = std::cbrt(c * c);
        const double f = tr / c23;
        const double gv = (det * det + 1.0) / c;
        const double w = this->weights[t];
        e += w * ((1.0 - theta) * f + theta * gv);
        if (g)
        {
          const double cp = 0.5 * (1.0 + det / root);
          const Mat3 P = w * ((1.0 - theta) * (2.0 / c23 * J - (2.0 / 3.0) * f / c * cp * C) +
                                 theta * (2.0 * det / c - gv / c * cp) * C);
          const Mat34 dU = P * this->gradients[t];
          const std::array<int, 12>& id = this->tetVariables[t];
          for (int k = 0; k < 4; ++k)
          {
            (*g)[id[3 * k]] += dU(0, k);
            (*g)[id[3 * k + 1]] += dU(1, k);
            (*g)[id[3 * k + 2]] += dU(2, k);
          }
        }
      }
      partial[thread] = e;
    });
    double e = 0.0;
    for (double p : partial)
    {
      e += p;
    }
    int negativeFaces = 0;
    VecX* g0 = grad ? &scratch[0] : nullptr;
    for (int f = 0; f < static_cast<int>(this->faces.size()); ++f)
    {
      const Eigen::Matrix2d J = this->FaceJacobian(x, f);
      const double det = J.determinant();
      negativeFaces += det <= 0.0 ? 1 : 0;
      Eigen::Matrix2d C;
      C << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
      const double c = Chi(det, eps);
      const double cp = ChiDerivative(det, eps);
      const double fs = J.squaredNorm() / c;
      const double gv = (det * det + 1.0) / c;
      const double w = this->faceWeights[f];
      e += w * ((1.0 - theta) * fs + theta * gv);
      if (g0)
      {
        const Eigen::Matrix2d P = w * ((1.0 - theta) * (2.0 / c * J - fs / c * cp * C) + theta * (2.0 * det / c - gv / c * cp) * C);
        const Eigen::Matrix2d dS = P * this->faceInverse[f].transpose();
        const std::array<int, 3>& tri = this->faces[f];
        const std::array<int, 2>& ax = this->faceAxes[f];
        for (int r = 0; r < 2; ++r)
        {
          (*g0)[this->index[tri[0]][ax[r]]] -= dS(r, 0) + dS(r, 1);
          (*g0)[this->index[tri[1]][ax[r]]] += dS(r, 0);
          (*g0)[this->index[tri[2]][ax[r]]] += dS(r, 1);
        }
      }
    }
    for (const LinearPenalty& penalty : this->penalties)
    {
      double r = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        r += penalty.coefficient[k] * x[penalty.variable[k]];
      }
      e += penalty.weight * r * r;
      if (g0)
      {
        for (int k = 0; k < 3; ++k)
        {
          (*g0)[penalty.variable[k]] += 2.0 * penalty.weight * r * penalty.coefficient[k];
        }
      }
    }
    if (inverted)
    {
      *inverted = std::accumulate(negative.begin(), negative.end(), 0) + negativeFaces;
    }
    if (grad)
    {
      *grad = scratch[0];
      for (int i = 1; i < this->threads; ++i)
      {
        *grad += scratch[i];
      }
      for (int d = 0; d < 3; ++d)
      {
        (*grad)[this->pinned[d]] = 0.0;
      }
      for (size_t i = 0; i < this->frozen.size(); ++i)
      {
        if (this->frozen[i])
        {
          (*grad)[i] = 0.0;
        }
      }
    }
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  }

  double MinDeterminant(const VecX& x, int* inverted) const
  {
    std::vector<double> mins(this->threads, std::numeric_limits<double>::infinity());
    std::vector<int> counts(this->threads, 0);
    ParallelFor(this->numberOfTets, this->threads, [&](int begin, int end, int thread) {
      for (int t = begin; t < end; ++t)
      {
        const double det = this->Jacobian(x, t).determinant();
        mins[thread] = std::min(mins[thread], det);
        counts[thread] += det <= 0.0 ? 1 : 0;
      }
    });
    double minimum = *std::min_element(mins.begin(), mins.end());
    int faceCount = 0;
    for (int f = 0; f < static_cast<int>(this->faces.size()); ++f)
    {
      const double det = this->FaceJacobian(x, f).determinant();
      minimum = std::min(minimum, det);
      faceCount += det <= 0.0 ? 1 : 0;
    }
    if (inverted)
    {
      *inverted = std::accumulate(counts.begin(), counts.end(), 0) + faceCount;
    }
    return minimum;
  }
};

// The part of `problem` around its bad elements: the vertices of tets with det J <= max(target,
// 0) and of boundary faces with a non-positive in-plane det, grown by `rings` tet rings, keep
// their free variables (chart plane variables stay fixed: moving one would change tets far
// away); only the tets, faces and penalties touching them are kept. Empty when nothing is bad.
Problem LocalProblem(const Problem& problem, const VecX& x, const std::vector<char>& planeVariable, double target, int rings)
{
  Problem local;
  const int np = problem.numberOfPoints;
  std::vector<char> inRegion(np, 0);
  std::vector<int> frontier;
  auto mark = [&](int v) {
    if (!inRegion[v])
    {
      inRegion[v] = 1;
      frontier.push_back(v);
    }
  };
  const double threshold = std::max(target, 0.0);
  for (int t = 0; t < problem.numberOfTets; ++t)
  {
    if (problem.Jacobian(x, t).determinant() <= threshold)
    {
      for (int v : problem.tets[t])
      {
        mark(v);
      }
    }
  }
  for (int f = 0; f < static_cast<int>(problem.faces.size()); ++f)
  {
    if (problem.FaceJacobian(x, f).determinant() <= 0.0)
    {
      for (int v : problem.faces[f])
      {
        mark(v);
      }
    }
  }
  if (frontier.empty())
  {
    return local;
  }
  std::vector<int> offsets(np + 1, 0);
  for (const Tet& tet : problem.tets)
  {
    for (int v : tet)
    {
      ++offsets[v + 1];
    }
  }
  for (int v = 0; v < np; ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  std::vector<int> incident(offsets[np]);
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (int t = 0; t < problem.numberOfTets; ++t)
    {
      for (int v : problem.tets[t])
      {
        incident[fill[v]++] = t;
      }
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<int> current;
    current.swap(frontier);
    for (int v : current)
    {
      for (int i = offsets[v]; i < offsets[v + 1]; ++i)
      {
        for (int w : problem.tets[incident[i]])
        {
          mark(w);
        }
      }
    }
  }
  local.numberOfPoints = np;
  local.index = problem.index;
  local.offset = problem.offset;
  local.count = problem.count;
  local.pinned = problem.pinned;
  local.threads = problem.threads;
  const size_t nx = planeVariable.size();
  local.frozen.assign(nx, 1);
  for (int v = 0; v < np; ++v)
  {
    if (inRegion[v])
    {
      for (int d = 0; d < 3; ++d)
      {
        const int xi = problem.index[v][d];
        local.frozen[xi] = planeVariable[xi];
      }
    }
  }
  for (int t = 0; t < problem.numberOfTets; ++t)
  {
    const Tet& tet = problem.tets[t];
    if (inRegion[tet[0]] || inRegion[tet[1]] || inRegion[tet[2]] || inRegion[tet[3]])
    {
      local.tets.push_back(tet);
      local.gradients.push_back(problem.gradients[t]);
      local.weights.push_back(problem.weights[t]);
    }
  }
  local.numberOfTets = static_cast<int>(local.tets.size());
  local.IndexTets();
  for (size_t f = 0; f < problem.faces.size(); ++f)
  {
    const std::array<int, 3>& tri = problem.faces[f];
    if (inRegion[tri[0]] || inRegion[tri[1]] || inRegion[tri[2]])
    {
      local.faces.push_back(tri);
      local.faceAxes.push_back(problem.faceAxes[f]);
      local.faceInverse.push_back(problem.faceInverse[f]);
      local.faceWeights.push_back(problem.faceWeights[f]);
    }
  }
  for (const Problem::LinearPenalty& penalty : problem.penalties)
  {
    if (!local.frozen[penalty.variable[0]] || !local.frozen[penalty.variable[1]] || !local.frozen[penalty.variable[2]])
    {
      local.penalties.push_back(penalty);
    }
  }
  return local;
}

// L-BFGS on a fixed eps with Armijo backtracking; returns the iterations used. Stops when the
// energy decreased by less than 1e-5 (relative) over the last 10 iterations, or, with
// stopWhenUntangled, as soon as no tet is inverted (after a few iterations).
//
// `precondition` (may be empty) applies the initial inverse Hessian H0 of the two-loop recursion
// in place, scaled by s.y / y.H0 y of the newest pair. It is applied once per accepted step, to
// the gradient: H0 q in the recursion is H0 g minus the alphas times the stored H0 y = H0 g_new -
// H0 g_old (H0 is linear), so no second application is needed.
int MinimizeLbfgs(const Problem& problem, VecX& x, double eps, double theta, int maxIterations,
  bool stopWhenUntangled, const std::function<bool()>& keepGoing, const std::function<void(VecX&)>& precondition)
{
  std::deque<double> history;
  int inverted = 1;
  const int memory = 8;
  std::deque<VecX> sList, yList, hyList; // hyList: H0 y (preconditioned only)
  std::deque<double> rhoList;
  std::vector<VecX> scratch;
  VecX g, hg; // hg: H0 g (preconditioned only)
  double e = problem.Energy(x, eps, theta, &g, scratch);
  if (precondition)
  {
    hg = g;
    precondition(hg);
  }
  double scale = 0.5; // H0's scale: s.y / y.H0 y of the newest pair; 0.5 before any (Hessian ~ 2 L)
  VecX xNew, gNew, hgNew, dir, hq;
  int iteration = 0;
  for (; iteration < maxIterations; ++iteration)
  {
    if (!keepGoing())
    {
      break;
    }
    const double gNorm = g.lpNorm<Eigen::Infinity>();
    if (gNorm < 1e-12)
    {
      break;
    }
    // Two-loop recursion.
    dir = -g;
    if (precondition)
    {
      hq = -hg;
    }
    std::vector<double> alpha(sList.size());
    for (int i = static_cast<int>(sList.size()) - 1; i >= 0; --i)
    {
      alpha[i] = rhoList[i] * sList[i].dot(dir);
      dir -= alpha[i] * yList[i];
      if (precondition)
      {
        hq -= alpha[i] * hyList[i];
      }
    }
    if (precondition)
    {
      dir = scale * hq;
    }
    else if (!sList.empty())
    {
      dir *= sList.back().dot(yList.back()) / yList.back().squaredNorm();
    }
    else
    {
      dir *= 1e-2 / std::max(gNorm, 1e-30);
    }
    for (size_t i = 0; i < sList.size(); ++i)
    {
      const double beta = rhoList[i] * yList[i].dot(dir);
      dir += (alpha[i] - beta) * sList[i];
    }
    double slope = g.dot(dir);
    if (!(slope < 0.0))
    {
      // Not a descent direction (bad curvature pairs): restart with steepest descent.
      sList.clear();
      yList.clear();
      hyList.clear();
      rhoList.clear();
      dir = precondition ? VecX(-0.5 * hg) : VecX(-g * (1e-2 / std::max(gNorm, 1e-30)));
      scale = 0.5;
      slope = g.dot(dir);
    }
    double step = 1.0;
    double eNew = 0.0;
    bool accepted = false;
    for (int trial = 0; trial < 40; ++trial)
    {
      xNew = x + step * dir;
      eNew = problem.Energy(xNew, eps, theta, &gNew, scratch, &inverted);
      if (eNew <= e + 1e-4 * step * slope)
      {
        accepted = true;
        break;
      }
      step *= 0.5;
    }
    if (!accepted)
    {
      break;
    }
    if (precondition)
    {
      hgNew = gNew;
      precondition(hgNew);
    }
    VecX s = xNew - x;
    VecX y = gNew - g;
    const double sy = s.dot(y);
    if (sy > 1e-16 * y.squaredNorm() && sy > 0.0)
    {
      if (precondition)
      {
        VecX hy = hgNew - hg;
        const double yhy = y.dot(hy);
        if (yhy > 0.0)
        {
          scale = sy / yhy;
        }
        hyList.push_back(std::move(hy));
      }
      sList.push_back(std::move(s));
      yList.push_back(std::move(y));
      rhoList.push_back(1.0 / sy);
      if (static_cast<int>(sList.size()) > memory)
      {
        sList.pop_front();
        yList.pop_front();
        rhoList.pop_front();
        if (precondition)
        {
          hyList.pop_front();
        }
      }
    }
    x.swap(xNew);
    g.swap(gNew);
    hg.swap(hgNew);
    e = eNew;
    history.push_back(e);
    if (history.size() > 10)
    {
      history.pop_front();
      if (history.front() - e <= 1e-5 * std::abs(e))
      {
        ++iteration;
        break;
      }
    }
    if (stopWhenUntangled && inverted == 0 && iteration >= 5)
    {
      ++iteration;
      break;
    }
  }
  return iteration;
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

uint64_t EdgeKey(int a, int b)
{
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | static_cast<uint64_t>(b);
}

// Vertices must be < 2^21 (only surface vertices get face keys).
uint64_t FaceKey(int a, int b, int c)
{
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 42) | (static_cast<uint64_t>(b) << 21) | static_cast<uint64_t>(c);
}

// Splits every interior edge, interior face and tet whose vertices all share one plane variable
// (they would be flattened onto a chart plane or folded across it) by inserting midpoints,
// face centroids and tet centroids; new points are interior and free. Within a tet the bad edge
// with the smallest key is split first, so both tets of a shared face triangulate it alike and
// the mesh stays conforming. Returns the number of inserted points.
int SplitConstrainedSimplices(TetMesh& mesh, const std::array<std::vector<int>, 3>& setOf,
  const std::unordered_set<uint64_t>& surfaceEdges, const std::unordered_set<uint64_t>& surfaceFaces)
{
  const int nsv = mesh.numberOfSurfacePoints;
  auto shareSet = [&](std::initializer_list<int> vertices) {
    for (int v : vertices)
    {
      if (v >= nsv)
      {
        return false;
      }
    }
    for (int d = 0; d < 3; ++d)
    {
      const int first = setOf[d][*vertices.begin()];
      bool all = first >= 0;
      for (int v : vertices)
      {
        all = all && setOf[d][v] == first;
      }
      if (all)
      {
        return true;
      }
    }
    return false;
  };
  static const int edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  std::unordered_map<uint64_t, int> inserted;
  std::unordered_map<uint64_t, int> insertedFace;
  const int before = mesh.NumberOfPoints();
  std::vector<Tet> work = mesh.tets, next;
  bool changed = true;
  while (changed)
  {
    changed = false;
    next.clear();
    for (const Tet& tet : work)
    {
      int bestEdge = -1;
      uint64_t bestKey = 0;
      for (int e = 0; e < 6; ++e)
      {
        const int a = tet[edges[e][0]], b = tet[edges[e][1]];
        const uint64_t key = EdgeKey(a, b);
        if ((bestEdge < 0 || key < bestKey) && shareSet({ a, b }) && !surfaceEdges.count(key))
        {
          bestEdge = e;
          bestKey = key;
        }
      }
      if (bestEdge >= 0)
      {
        const int a = tet[edges[bestEdge][0]], b = tet[edges[bestEdge][1]];
        auto it = inserted.find(bestKey);
        if (it == inserted.end())
        {
          mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
          it = inserted.emplace(bestKey, mesh.NumberOfPoints() - 1).first;
        }
        Tet t0 = tet, t1 = tet;
        t0[edges[bestEdge][0]] = it->second;
        t1[edges[bestEdge][1]] = it->second;
        next.push_back(t0);
        next.push_back(t1);
        changed = true;
        continue;
      }
      int badFace = -1;
      for (int f = 0; f < 4 && badFace < 0; ++f)
      {
        const int a = tet[faces[f][0]], b = tet[faces[f][1]], c = tet[faces[f][2]];
        if (shareSet({ a, b, c }) && !surfaceFaces.count(FaceKey(a, b, c)))
        {
          badFace = f;
        }
      }
      if (badFace >= 0)
      {
        const int a = tet[faces[badFace][0]], b = tet[faces[badFace][1]], c = tet[faces[badFace][2]];
        const uint64_t key = FaceKey(a, b, c);
        auto it = insertedFace.find(key);
        if (it == insertedFace.end())
        {
          mesh.points.push_back((mesh.points[a] + mesh.points[b] + mesh.points[c]) / 3.0);
          it = insertedFace.emplace(key, mesh.NumberOfPoints() - 1).first;
        }
        for (int k = 0; k < 3; ++k)
        {
          Tet child = tet;
          child[faces[badFace][k]] = it->second;
          next.push_back(child);
        }
        changed = true;
        continue;
      }
      if (shareSet({ tet[0], tet[1], tet[2], tet[3] }))
      {
        mesh.points.push_back(0.25 * (mesh.points[tet[0]] + mesh.points[tet[1]] + mesh.points[tet[2]] + mesh.points[tet[3]]));
        for (int k = 0; k < 4; ++k)
        {
          Tet child = tet;
          child[k] = mesh.NumberOfPoints() - 1;
          next.push_back(child);
        }
        changed = true;
        continue;
      }
      next.push_back(tet);
    }
    work.swap(next);
  }
  mesh.tets = work;
  // Boundary faces keep their vertices; find their new owners.
  std::unordered_map<uint64_t, int> owner;
  owner.reserve(mesh.boundaryFaces.size());
  for (size_t i = 0; i < mesh.boundaryFaces.size(); ++i)
  {
    const auto& f = mesh.boundaryFaces[i];
    owner.emplace(FaceKey(f[0], f[1], f[2]), static_cast<int>(i));
  }
  for (int t = 0; t < mesh.NumberOfTets(); ++t)
  {
    const Tet& tet = mesh.tets[t];
    for (const auto& f : faces)
    {
      if (tet[f[0]] < nsv && tet[f[1]] < nsv && tet[f[2]] < nsv)
      {
        const auto it = owner.find(FaceKey(tet[f[0]], tet[f[1]], tet[f[2]]));
        if (it != owner.end())
        {
          mesh.boundaryFaceTet[it->second] = t;
        }
      }
    }
  }
  return mesh.NumberOfPoints() - before;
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
  {
    std::unordered_set<uint64_t> surfaceEdges, surfaceFaces;
    surfaceEdges.reserve(3 * nt);
    surfaceFaces.reserve(2 * nt);
    for (const Triangle& tri : surface.Triangles())
    {
      surfaceFaces.insert(FaceKey(tri[0], tri[1], tri[2]));
      for (int k = 0; k < 3; ++k)
      {
        surfaceEdges.insert(EdgeKey(tri[k], tri[(k + 1) % 3]));
      }
    }
    result.insertedPoints = SplitConstrainedSimplices(result.mesh, setOf, surfaceEdges, surfaceFaces);
  }
  const TetMesh& mesh = result.mesh;

  // --- Variables: one per plane set and axis, one per free vertex and axis --------------------
  Problem problem;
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
  std::array<std::vector<Problem::LinearPenalty>, 3> axisPenalties;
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
    auto refine = [&](const Problem& active, const std::function<void(VecX&)>& precondition, int maxOuter,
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
    const Problem local = LocalProblem(problem, x, planeVariable, this->minDeterminantTarget, 3);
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
