#include "HexQuality.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace polycube
{

namespace
{
// Per corner and neighbour slot of HexCornerNeighbors: the HexMesh::EdgeCorners edge and the
// sign that turns its vector x[b] - x[a] into x[neighbour] - x[corner]. Each edge vector and
// length is computed once instead of once per end; negation is exact, so the result is bit for
// bit that of the per-corner formula.
struct CornerEdges
{
  int edge[8][3] = {};
  double sign[8][3] = {};
  CornerEdges()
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
const CornerEdges cornerEdges;
}

double HexScaledJacobian(const std::array<Eigen::Vector3d, 8>& corners)
{
  std::array<Eigen::Vector3d, 12> edge;
  std::array<double, 12> length;
  for (int k = 0; k < 12; ++k)
  {
    edge[k] = corners[HexMesh::EdgeCorners[k][1]] - corners[HexMesh::EdgeCorners[k][0]];
    length[k] = edge[k].norm();
  }
  double worst = 1.0;
  for (int c = 0; c < 8; ++c)
  {
    const int* e = cornerEdges.edge[c];
    const double la = length[e[0]], lb = length[e[1]], le = length[e[2]];
    // Collapsed edge: Verdict's limit (squared length 1e-30), and one relative to the corner's
    // longest edge, since two vertices projected onto the same surface point can end a few ulps
    // apart and give a meaningless direction.
    const double longest = std::max({ la, lb, le });
    if (!(std::min({ la, lb, le }) > std::max(1e-15, 1e-9 * longest)))
    {
      return 0.0;
    }
    const double* s = cornerEdges.sign[c];
    const double triple = s[0] * s[1] * s[2] * edge[e[0]].dot(edge[e[1]].cross(edge[e[2]]));
    worst = std::min(worst, triple / (la * lb * le));
  }
  // The centre, from the principal axes (sums of the four parallel edges), as Verdict does.
  const auto& x = corners;
  const Eigen::Vector3d xi = (x[1] - x[0]) + (x[2] - x[3]) + (x[5] - x[4]) + (x[6] - x[7]);
  const Eigen::Vector3d eta = (x[3] - x[0]) + (x[2] - x[1]) + (x[7] - x[4]) + (x[6] - x[5]);
  const Eigen::Vector3d zeta = (x[4] - x[0]) + (x[5] - x[1]) + (x[6] - x[2]) + (x[7] - x[3]);
  const double lengths = xi.norm() * eta.norm() * zeta.norm();
  if (!(lengths > 0.0))
  {
    return 0.0;
  }
  return std::min(worst, xi.dot(eta.cross(zeta)) / lengths);
}

double HexScaledJacobian(const HexMesh& mesh, int h)
{
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k)
  {
    corners[k] = mesh.points[mesh.hexes[h][k]];
  }
  return HexScaledJacobian(corners);
}

HexQualityStatistics ComputeHexQuality(const HexMesh& mesh, std::vector<double>* perHex)
{
  HexQualityStatistics s;
  if (perHex)
  {
    perHex->resize(mesh.hexes.size());
  }
  if (mesh.hexes.empty())
  {
    return s;
  }
  s.minimum = 1e300;
  double sum = 0.0;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    const double q = HexScaledJacobian(mesh, h);
    if (perHex)
    {
      (*perHex)[h] = q;
    }
    s.minimum = std::min(s.minimum, q);
    sum += q;
    s.inverted += q <= 0.0 ? 1 : 0;
  }
  s.mean = sum / mesh.NumberOfHexes();
  return s;
}

} // namespace polycube
