#include "MapProblem.h"

#include <Eigen/Dense>

#include <algorithm>
#include <deque>
#include <limits>
#include <numeric>

namespace polycube
{

namespace
{
using Mat3 = MapProblem::Mat3;
using Mat34 = MapProblem::Mat34;
using VecX = MapProblem::VecX;
} // namespace

void MapProblem::IndexTets()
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

double MapProblem::Energy(const VecX& x, double eps, double theta, VecX* grad, std::vector<VecX>& scratch, int* inverted) const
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

double MapProblem::MinDeterminant(const VecX& x, int* inverted) const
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

MapProblem LocalProblem(const MapProblem& problem, const VecX& x, const std::vector<char>& planeVariable, double target, int rings)
{
  MapProblem local;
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
  for (const MapProblem::LinearPenalty& penalty : problem.penalties)
  {
    if (!local.frozen[penalty.variable[0]] || !local.frozen[penalty.variable[1]] || !local.frozen[penalty.variable[2]])
    {
      local.penalties.push_back(penalty);
    }
  }
  return local;
}

namespace
{
// The curvature pairs (s, y) of L-BFGS, the newest last, with H0 y per pair when preconditioned,
// and the scale of H0.
struct LbfgsMemory
{
  std::deque<VecX> sList, yList, hyList; // hyList: H0 y (preconditioned only)
  std::deque<double> rhoList;
  double scale = 0.5; // H0's scale: s.y / y.H0 y of the newest pair; 0.5 before any (Hessian ~ 2 L)

  // dir <- -H g by the two-loop recursion; hg = H0 g and hq (scratch) only when preconditioned.
  // Unpreconditioned, H0 is the s.y / y.y multiple of the identity, or before any pair a step
  // of 1e-2 along the gradient's largest component.
  void Direction(const VecX& g, const VecX& hg, double gNorm, bool preconditioned, VecX& dir, VecX& hq) const
  {
    dir = -g;
    if (preconditioned)
    {
      hq = -hg;
    }
    std::vector<double> alpha(this->sList.size());
    for (int i = static_cast<int>(this->sList.size()) - 1; i >= 0; --i)
    {
      alpha[i] = this->rhoList[i] * this->sList[i].dot(dir);
      dir -= alpha[i] * this->yList[i];
      if (preconditioned)
      {
        hq -= alpha[i] * this->hyList[i];
      }
    }
    if (preconditioned)
    {
      dir = this->scale * hq;
    }
    else if (!this->sList.empty())
    {
      dir *= this->sList.back().dot(this->yList.back()) / this->yList.back().squaredNorm();
    }
    else
    {
      dir *= 1e-2 / std::max(gNorm, 1e-30);
    }
    for (size_t i = 0; i < this->sList.size(); ++i)
    {
      const double beta = this->rhoList[i] * this->yList[i].dot(dir);
      dir += (alpha[i] - beta) * this->sList[i];
    }
  }

  // Keeps the pair of an accepted step when its curvature s.y is positive, dropping the oldest
  // beyond `memory` pairs; hgNew and hg are H0 of the new and old gradients (preconditioned).
  void Add(VecX s, VecX y, const VecX& hgNew, const VecX& hg, bool preconditioned, int memory)
  {
    const double sy = s.dot(y);
    if (!(sy > 1e-16 * y.squaredNorm() && sy > 0.0))
    {
      return;
    }
    if (preconditioned)
    {
      VecX hy = hgNew - hg;
      const double yhy = y.dot(hy);
      if (yhy > 0.0)
      {
        this->scale = sy / yhy;
      }
      this->hyList.push_back(std::move(hy));
    }
    this->sList.push_back(std::move(s));
    this->yList.push_back(std::move(y));
    this->rhoList.push_back(1.0 / sy);
    if (static_cast<int>(this->sList.size()) > memory)
    {
      this->sList.pop_front();
      this->yList.pop_front();
      this->rhoList.pop_front();
      if (preconditioned)
      {
        this->hyList.pop_front();
      }
    }
  }

  void Clear()
  {
    this->sList.clear();
    this->yList.clear();
    this->hyList.clear();
    this->rhoList.clear();
    this->scale = 0.5;
  }
};
} // namespace

int MinimizeLbfgs(const MapProblem& problem, VecX& x, double eps, double theta, int maxIterations,
  bool stopWhenUntangled, const std::function<bool()>& keepGoing, const std::function<void(VecX&)>& precondition)
{
  std::deque<double> history;
  int inverted = 1;
  const int memory = 8;
  const bool preconditioned = static_cast<bool>(precondition);
  LbfgsMemory pairs;
  std::vector<VecX> scratch;
  VecX g, hg; // hg: H0 g (preconditioned only)
  double e = problem.Energy(x, eps, theta, &g, scratch);
  if (preconditioned)
  {
    hg = g;
    precondition(hg);
  }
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
    pairs.Direction(g, hg, gNorm, preconditioned, dir, hq);
    double slope = g.dot(dir);
    if (!(slope < 0.0))
    {
      // Not a descent direction (bad curvature pairs): restart with steepest descent.
      pairs.Clear();
      dir = preconditioned ? VecX(-0.5 * hg) : VecX(-g * (1e-2 / std::max(gNorm, 1e-30)));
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
    if (preconditioned)
    {
      hgNew = gNew;
      precondition(hgNew);
    }
    pairs.Add(xNew - x, gNew - g, hgNew, hg, preconditioned, memory);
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

} // namespace polycube
