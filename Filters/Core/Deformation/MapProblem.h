// MapProblem: the unknowns of the volumetric polycube map and its foldover-free energy, in flat
// arrays for the per-tet loops.
//
// The unknowns X are the polycube coordinates, axis by axis: axis d's variables are
// X[offset[d] .. offset[d] + count[d]); vertex v's d-coordinate is X[index[v][d]], and the
// vertices of one chart plane share that variable. Per tet, the Jacobian of the map is the
// tet's corners in X times the gradients of its barycentric coordinates. The energy is the
// foldover-free energy of Garanzha et al. 2021 on the tets and on the in-plane Jacobians of the
// boundary triangles, plus quadratic penalties that keep straightened polycube edges straight.
// MinimizeLbfgs minimises it at a fixed eps; LocalProblem cuts out the part around the inverted
// elements.
#pragma once

#include "TetMesh.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace polycube
{

/// Runs work(begin, end, thread) on `threads` contiguous slices of [0, n); on the calling thread
/// alone when threads <= 1 or n < minimumSize. An exception of a slice (out of memory in a
/// solve, say) is rethrown here once every slice has ended: leaving a thread it would end the
/// process.
template <typename Work>
void ParallelFor(int n, int threads, Work&& work, int minimumSize = 2000)
{
  if (threads <= 1 || n < minimumSize)
  {
    work(0, n, 0);
    return;
  }
  std::vector<std::exception_ptr> failures(threads);
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i)
  {
    pool.emplace_back([&, i]() {
      try
      {
        work(static_cast<long long>(n) * i / threads, static_cast<long long>(n) * (i + 1) / threads, i);
      }
      catch (...)
      {
        failures[i] = std::current_exception();
      }
    });
  }
  try
  {
    work(0, n / threads, 0);
  }
  catch (...)
  {
    failures[0] = std::current_exception();
  }
  for (std::thread& t : pool)
  {
    t.join();
  }
  for (const std::exception_ptr& failure : failures)
  {
    if (failure)
    {
      std::rethrow_exception(failure);
    }
  }
}

/// chi(D) = (D + sqrt(eps^2 + D^2)) / 2, the regularised determinant of the energy, and its
/// derivative.
inline double Chi(double d, double eps) { return 0.5 * (d + std::sqrt(eps * eps + d * d)); }
inline double ChiDerivative(double d, double eps) { return 0.5 * (1.0 + d / std::sqrt(eps * eps + d * d)); }

/// Everything the solver needs about the tet mesh and the variable sharing, flat.
struct MapProblem
{
  using Mat3 = Eigen::Matrix3d;
  using Mat34 = Eigen::Matrix<double, 3, 4>;
  using VecX = Eigen::VectorXd;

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

  /// The in-plane Jacobian of boundary face f.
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

  /// Fills tetVariables from tets and index.
  void IndexTets();

  /// The polycube positions of tet t's corners (columns).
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

  /// The Jacobian of the map on tet t.
  Mat3 Jacobian(const VecX& x, int t) const { return this->Corners(x, t) * this->gradients[t].transpose(); }

  /// Foldover-free energy and its gradient (when grad != nullptr; pinned and frozen entries
  /// zero); `inverted`, when given, counts the tets and faces with det <= 0. Returns +inf on NaN.
  double Energy(const VecX& x, double eps, double theta, VecX* grad, std::vector<VecX>& scratch, int* inverted = nullptr) const;

  /// The smallest det J over the tets and boundary faces; `inverted`, when given, counts those
  /// with det <= 0.
  double MinDeterminant(const VecX& x, int* inverted) const;
};

/// The part of `problem` around its bad elements: the vertices of tets with det J <= max(target,
/// 0) and of boundary faces with a non-positive in-plane det, grown by `rings` tet rings, keep
/// their free variables (chart plane variables stay fixed: moving one would change tets far
/// away); only the tets, faces and penalties touching them are kept. Empty when nothing is bad.
MapProblem LocalProblem(const MapProblem& problem, const Eigen::VectorXd& x, const std::vector<char>& planeVariable,
  double target, int rings);

/// L-BFGS on a fixed eps with Armijo backtracking; returns the iterations used. Stops when the
/// energy decreased by less than 1e-5 (relative) over the last 10 iterations, or, with
/// stopWhenUntangled, as soon as no tet is inverted (after a few iterations).
///
/// `precondition` (may be empty) applies the initial inverse Hessian H0 of the two-loop recursion
/// in place, scaled by s.y / y.H0 y of the newest pair. It is applied once per accepted step, to
/// the gradient: H0 q in the recursion is H0 g minus the alphas times the stored H0 y = H0 g_new -
/// H0 g_old (H0 is linear), so no second application is needed.
int MinimizeLbfgs(const MapProblem& problem, Eigen::VectorXd& x, double eps, double theta, int maxIterations,
  bool stopWhenUntangled, const std::function<bool()>& keepGoing,
  const std::function<void(Eigen::VectorXd&)>& precondition);

} // namespace polycube
