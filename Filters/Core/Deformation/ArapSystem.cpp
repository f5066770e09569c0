#include "ArapSystem.h"

#include <numeric>
#include <utility>

namespace polycube
{

namespace
{
using Mat34 = MapProblem::Mat34;
using VecX = MapProblem::VecX;

// A penalty tying a straightened edge's vertex to its arc-length position weighs this many times
// the vertex's Laplacian diagonal.
constexpr double straighteningWeight = 100.0;
} // namespace

ArapSystem::ArapSystem(const MapProblem& problemIn, int axisThreadsIn, int directSolverLimitIn)
  : problem(problemIn)
  , axisThreads(axisThreadsIn)
  , directSolverLimit(directSolverLimitIn)
{
}

VecX ArapSystem::GatherAxis(int d, const VecX& full) const
{
  const MapProblem& p = this->problem;
  const int pin = p.pinned[d] - p.offset[d];
  const int after = p.count[d] - 1 - pin;
  VecX part(p.count[d] - 1);
  part.head(pin) = full.segment(p.offset[d], pin);
  part.tail(after) = full.segment(p.pinned[d] + 1, after);
  return part;
}

void ArapSystem::ScatterAxis(int d, const VecX& part, VecX& full) const
{
  const MapProblem& p = this->problem;
  const int pin = p.pinned[d] - p.offset[d];
  const int after = p.count[d] - 1 - pin;
  full.segment(p.offset[d], pin) = part.head(pin);
  full.segment(p.pinned[d] + 1, after) = part.tail(after);
}

void ArapSystem::Assemble(int d, const std::vector<ChartBoundaryChain>& chains, const std::vector<char>& straightened)
{
  const MapProblem& p = this->problem;
  const int n = p.count[d] - 1;
  VecX& pinned = this->pinnedColumn[d];
  pinned = VecX::Zero(n);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(16 * p.numberOfTets);
  std::vector<double> diagonal(n, 0.0);
  for (int t = 0; t < p.numberOfTets; ++t)
  {
    const Mat34& g = p.gradients[t];
    const Eigen::Matrix4d local = p.weights[t] * (g.transpose() * g);
    const Tet& tet = p.tets[t];
    for (int a = 0; a < 4; ++a)
    {
      const int ra = this->Reduced(d, p.index[tet[a]][d]);
      if (ra < 0)
      {
        continue;
      }
      for (int b = 0; b < 4; ++b)
      {
        const int rb = this->Reduced(d, p.index[tet[b]][d]);
        if (rb < 0)
        {
          pinned[ra] += local(a, b);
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
  this->penalties[d].clear();
  const double meanDiagonal = n > 0 ? std::accumulate(diagonal.begin(), diagonal.end(), 0.0) / n : 1.0;
  for (size_t c = 0; c < chains.size(); ++c)
  {
    if (!straightened[c] || chains[c].axis != d)
    {
      continue;
    }
    const ChartBoundaryChain& chain = chains[c];
    const int first = p.index[chain.vertices.front()][d];
    const int last = p.index[chain.vertices.back()][d];
    for (size_t i = 1; i + 1 < chain.vertices.size(); ++i)
    {
      // w (u_i - (1 - s) u_first - s u_last)^2, coefficients merged per variable.
      const double s = chain.arcFraction[i];
      const int own = p.index[chain.vertices[i]][d];
      std::array<std::pair<int, double>, 3> terms = { { { own, 1.0 }, { first, -(1.0 - s) }, { last, -s } } };
      const int ro = this->Reduced(d, own);
      const double w = straighteningWeight * (ro >= 0 ? diagonal[ro] : meanDiagonal);
      this->penalties[d].push_back({ { own, first, last }, { 1.0, -(1.0 - s), -s }, w });
      for (const auto& [xj, aj] : terms)
      {
        const int rj = this->Reduced(d, xj);
        if (rj < 0)
        {
          continue;
        }
        for (const auto& [xk, ak] : terms)
        {
          const int rk = this->Reduced(d, xk);
          if (rk < 0)
          {
            pinned[rj] += w * aj * ak;
          }
          else
          {
            triplets.emplace_back(rj, rk, w * aj * ak);
          }
        }
      }
    }
  }
  AxisSolver& solver = this->solvers[d];
  solver.matrix.resize(n, n);
  solver.matrix.setFromTriplets(triplets.begin(), triplets.end());
  solver.direct = n <= this->directSolverLimit;
}

int ArapSystem::Factorise(std::array<bool, 3> axes)
{
  ParallelFor(3, this->axisThreads, [&](int begin, int end, int) {
    for (int d = begin; d < end; ++d)
    {
      if (!axes[d])
      {
        continue;
      }
      AxisSolver& solver = this->solvers[d];
      if (solver.direct)
      {
        solver.ldlt.compute(solver.matrix);
        solver.failed = solver.ldlt.info() != Eigen::Success;
      }
      else
      {
        // ARAP's outer iterations stop at a 1e-5 relative energy decrease, so warm-started inner
        // solves to 1e-6 suffice.
        solver.cg.setTolerance(1e-6);
        solver.cg.setMaxIterations(2000);
        solver.cg.compute(solver.matrix);
        solver.failed = solver.cg.info() != Eigen::Success;
      }
    }
  }, 1);
  for (int d = 0; d < 3; ++d)
  {
    if (axes[d] && this->solvers[d].failed)
    {
      return d;
    }
  }
  return -1;
}

void ArapSystem::Solve(int d, const VecX& rhs, VecX& x) const
{
  const AxisSolver& solver = this->solvers[d];
  const VecX solution = solver.direct ? VecX(solver.ldlt.solve(rhs)) : VecX(solver.cg.solveWithGuess(rhs, this->GatherAxis(d, x)));
  this->ScatterAxis(d, solution, x);
}

void ArapSystem::PrepareInverse()
{
  for (int d = 0; d < 3; ++d)
  {
    this->cgDiagonal[d] = this->solvers[d].direct ? VecX() : VecX(this->solvers[d].matrix.diagonal());
  }
}

void ArapSystem::ApplyInverse(VecX& q) const
{
  ParallelFor(3, this->axisThreads, [&](int begin, int end, int) {
    for (int d = begin; d < end; ++d)
    {
      const AxisSolver& solver = this->solvers[d];
      const VecX b = this->GatherAxis(d, q);
      this->ScatterAxis(d, solver.direct ? VecX(solver.ldlt.solve(b)) : VecX(b.cwiseQuotient(this->cgDiagonal[d])), q);
      q[this->problem.pinned[d]] = 0.0;
    }
  }, 1);
}

} // namespace polycube
