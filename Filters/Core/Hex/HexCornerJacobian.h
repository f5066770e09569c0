// HexCornerJacobian: the pieces of a hex's scaled Jacobian (HexQuality.h), shared by the full
// evaluation and by MovingVertexQuality, which re-evaluates only the pieces a moving vertex
// changes; one definition keeps the two bit for bit equal. Internal to the core.
#pragma once

#include "HexMesh.h"
#include "HexQuality.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>

namespace polycube
{
namespace hexcorner
{

/// Per corner and neighbour slot of HexCornerNeighbors: the HexMesh::EdgeCorners edge and the
/// sign that turns its vector x[b] - x[a] into x[neighbour] - x[corner]. Each edge vector and
/// length is computed once instead of once per end; negation is exact.
struct EdgeTable
{
  int edge[8][3] = {};
  double sign[8][3] = {};
  constexpr EdgeTable()
  {
    for (int c = 0; c < 8; ++c)
    {
      for (int m = 0; m < 3; ++m)
      {
        const int n = HexCornerNeighbors[c][m];
        for (int k = 0; k < 12; ++k)
        {
          const int a = HexMesh::EdgeCorners[k][0], b = HexMesh::EdgeCorners[k][1];
          if ((a == c && b == n) || (a == n && b == c))
          {
            this->edge[c][m] = k;
            this->sign[c][m] = a == c ? 1.0 : -1.0;
          }
        }
      }
    }
  }
};
inline constexpr EdgeTable edges{};

using EdgeVectors = std::array<Eigen::Vector3d, 12>;
using EdgeLengths = std::array<double, 12>;

/// Edge k's vector and length from the corner positions.
inline void ComputeEdge(const std::array<Eigen::Vector3d, 8>& corners, int k, EdgeVectors& edge, EdgeLengths& length)
{
  edge[k] = corners[HexMesh::EdgeCorners[k][1]] - corners[HexMesh::EdgeCorners[k][0]];
  length[k] = edge[k].norm();
}

/// A corner's scaled Jacobian from its three edge vectors (to its HexCornerNeighbors, in order)
/// and their lengths, into `value`; false when one of them is collapsed (Verdict's limit,
/// squared length 1e-30, or relative to the corner's longest edge, since two vertices projected
/// onto the same surface point can end a few ulps apart and give a meaningless direction).
/// `sign`: the product of the three edges' orientation signs (EdgeTable).
inline bool CornerValue(const Eigen::Vector3d& ea, const Eigen::Vector3d& eb, const Eigen::Vector3d& ee, double la,
  double lb, double le, double sign, double& value)
{
  const double longest = std::max({ la, lb, le });
  if (!(std::min({ la, lb, le }) > std::max(1e-15, 1e-9 * longest)))
  {
    return false;
  }
  value = sign * ea.dot(eb.cross(ee)) / (la * lb * le);
  return true;
}

/// Corner c's value from the hex's 12 edges.
inline bool CornerValue(const EdgeVectors& edge, const EdgeLengths& length, int c, double& value)
{
  const int* e = edges.edge[c];
  const double* s = edges.sign[c];
  return CornerValue(edge[e[0]], edge[e[1]], edge[e[2]], length[e[0]], length[e[1]], length[e[2]], s[0] * s[1] * s[2], value);
}

/// The centre's value, from the principal axes (sums of the four parallel edges), as Verdict
/// does; false when an axis has zero length. `x[k]` points to corner k.
inline bool CentreValue(const Eigen::Vector3d* const x[8], double& value)
{
  const Eigen::Vector3d xi = (*x[1] - *x[0]) + (*x[2] - *x[3]) + (*x[5] - *x[4]) + (*x[6] - *x[7]);
  const Eigen::Vector3d eta = (*x[3] - *x[0]) + (*x[2] - *x[1]) + (*x[7] - *x[4]) + (*x[6] - *x[5]);
  const Eigen::Vector3d zeta = (*x[4] - *x[0]) + (*x[5] - *x[1]) + (*x[6] - *x[2]) + (*x[7] - *x[3]);
  const double lengths = xi.norm() * eta.norm() * zeta.norm();
  if (!(lengths > 0.0))
  {
    return false;
  }
  value = xi.dot(eta.cross(zeta)) / lengths;
  return true;
}

inline bool CentreValue(const std::array<Eigen::Vector3d, 8>& corners, double& value)
{
  const Eigen::Vector3d* x[8];
  for (int k = 0; k < 8; ++k) x[k] = &corners[k];
  return CentreValue(x, value);
}

} // namespace hexcorner
} // namespace polycube
