// ArapSystem: the three per-axis linear systems of the polycube map's ARAP global step.
//
// Axis d's system is the tet Laplacian sum_t w_t G_t^T G_t (G_t: the barycentric gradients) on
// the axis' variables with the pinned one moved to the right side, plus the penalties that tie
// the vertices of straightened polycube edges to their arc-length positions. Axes with at most
// the direct-solver limit of unknowns are factorised once (sparse LDLT), larger ones are solved
// by conjugate gradients warm-started from the current iterate, where the fill of a 3D
// Laplacian's factorisation would dominate. The same systems precondition the global
// foldover-free refinement (ApplyInverse).
#pragma once

#include "Charts.h"
#include "MapProblem.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <array>
#include <vector>

namespace polycube
{

class ArapSystem
{
public:
  using VecX = MapProblem::VecX;

  /// Systems for the variables of `problem` (which must outlive them), with the per-axis work
  /// on axisThreads threads and a direct solver for axes of at most directSolverLimit unknowns.
  ArapSystem(const MapProblem& problem, int axisThreads, int directSolverLimit);

  /// Assembles axis d's matrix and pinned column: the Laplacian, plus the penalties of the
  /// chains marked in `straightened` whose axis is d (weighted by the Laplacian's diagonal).
  void Assemble(int d, const std::vector<ChartBoundaryChain>& chains, const std::vector<char>& straightened);

  /// Factorises the axes marked in `axes`; returns the first that failed, -1 when none did.
  int Factorise(std::array<bool, 3> axes);

  /// Index of variable xi of axis d in the axis' reduced system (-1 for the pinned variable).
  /// Inline: ARAP's right sides call it for every tet corner.
  int Reduced(int d, int xi) const
  {
    const int local = xi - this->problem.offset[d];
    const int pin = this->problem.pinned[d] - this->problem.offset[d];
    return local == pin ? -1 : (local > pin ? local - 1 : local);
  }

  /// The right side's part due to the pinned variable of axis d at its value in x.
  VecX PinnedRightSide(int d, const VecX& x) const { return -x[this->problem.pinned[d]] * this->pinnedColumn[d]; }

  /// Solves axis d's system with right side `rhs` (reduced indices) into x's axis d (the pinned
  /// variable unchanged); conjugate gradients start from x.
  void Solve(int d, const VecX& rhs, VecX& x) const;

  /// q <- the systems' inverse applied per axis (their diagonal's for the axes solved by
  /// conjugate gradients), pinned entries zero. Call PrepareInverse after the last Factorise.
  void ApplyInverse(VecX& q) const;
  void PrepareInverse();

  /// The straightening penalties of axis d as last assembled.
  const std::vector<MapProblem::LinearPenalty>& Penalties(int d) const { return this->penalties[d]; }

private:
  /// One axis' system and its solver.
  struct AxisSolver
  {
    bool direct = true;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    Eigen::SparseMatrix<double> matrix;
    bool failed = false;
  };

  /// Axis d's part of a vector over X in reduced indices, and back (the pinned entry of `full`
  /// left as it is).
  VecX GatherAxis(int d, const VecX& full) const;
  void ScatterAxis(int d, const VecX& part, VecX& full) const;

  const MapProblem& problem;
  int axisThreads = 1;
  int directSolverLimit = 0;
  std::array<AxisSolver, 3> solvers;
  /// Per axis: the column of the pinned variable in the full system.
  std::array<VecX, 3> pinnedColumn;
  std::array<std::vector<MapProblem::LinearPenalty>, 3> penalties;
  /// Per axis solved by conjugate gradients: the matrix diagonal (ApplyInverse).
  std::array<VecX, 3> cgDiagonal;
};

} // namespace polycube
