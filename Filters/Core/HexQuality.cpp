#include "HexQuality.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace polycube
{

double HexScaledJacobian(const std::array<Eigen::Vector3d, 8>& corners)
{
  double worst = 1.0;
  for (int c = 0; c < 8; ++c)
  {
    const Eigen::Vector3d a = corners[HexCornerNeighbors[c][0]] - corners[c];
    const Eigen::Vector3d b = corners[HexCornerNeighbors[c][1]] - corners[c];
    const Eigen::Vector3d e = corners[HexCornerNeighbors[c][2]] - corners[c];
    const double la = a.norm(), lb = b.norm(), le = e.norm();
    // Collapsed edge: Verdict's limit (squared length 1e-30), and one relative to the corner's
    // longest edge, since two vertices projected onto the same surface point can end a few ulps
    // apart and give a meaningless direction.
    const double longest = std::max({ la, lb, le });
    if (!(std::min({ la, lb, le }) > std::max(1e-15, 1e-9 * longest)))
    {
      return 0.0;
    }
    worst = std::min(worst, a.dot(b.cross(e)) / (la * lb * le));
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
