#include "HexQuality.h"

#include "HexCornerJacobian.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace polycube
{

double HexScaledJacobian(const std::array<Eigen::Vector3d, 8>& corners)
{
  hexcorner::EdgeVectors edge;
  hexcorner::EdgeLengths length;
  for (int k = 0; k < 12; ++k)
  {
    hexcorner::ComputeEdge(corners, k, edge, length);
  }
  double worst = 1.0, value = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    if (!hexcorner::CornerValue(edge, length, c, value))
    {
      return 0.0;
    }
    worst = std::min(worst, value);
  }
  if (!hexcorner::CentreValue(corners, value))
  {
    return 0.0;
  }
  return std::min(worst, value);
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
    s.degenerate += q > 0.0 && q < DegenerateScaledJacobian ? 1 : 0;
  }
  s.mean = sum / mesh.NumberOfHexes();
  return s;
}

} // namespace polycube
