#include "MovingVertexQuality.h"

#include "HexCornerJacobian.h"

#include <algorithm>

namespace polycube
{

void MovingVertexQuality::Prepare(const HexMesh& mesh, int vertex, const int* hexes, int count)
{
  this->prepared.resize(std::max(0, count));
  for (int i = 0; i < count; ++i)
  {
    PreparedHex& h = this->prepared[i];
    const Hex& hex = mesh.hexes[hexes[i]];
    h.corner = 0;
    for (int k = 0; k < 8; ++k)
    {
      h.corners[k] = mesh.points[hex[k]];
      if (hex[k] == vertex) h.corner = k;
    }
    for (int k = 0; k < 12; ++k)
    {
      hexcorner::ComputeEdge(h.corners, k, h.edge, h.length);
    }
    // The corners that are neither the vertex nor one of its neighbours.
    const int* near = HexCornerNeighbors[h.corner];
    h.fixedWorst = 1.0;
    h.fixedCollapsed = false;
    double value = 0.0;
    for (int c = 0; c < 8 && !h.fixedCollapsed; ++c)
    {
      if (c == h.corner || c == near[0] || c == near[1] || c == near[2]) continue;
      if (hexcorner::CornerValue(h.edge, h.length, c, value))
        h.fixedWorst = std::min(h.fixedWorst, value);
      else
        h.fixedCollapsed = true;
    }
  }
}

double MovingVertexQuality::Evaluate(int i, const Eigen::Vector3d& position) const
{
  const PreparedHex& h = this->prepared[i];
  if (h.fixedCollapsed)
  {
    return 0.0;
  }
  std::array<Eigen::Vector3d, 8> corners = h.corners;
  corners[h.corner] = position;
  hexcorner::EdgeVectors edge = h.edge;
  hexcorner::EdgeLengths length = h.length;
  for (int m = 0; m < 3; ++m)
  {
    hexcorner::ComputeEdge(corners, hexcorner::edges.edge[h.corner][m], edge, length);
  }
  // The same minimum as HexScaledJacobian's (a minimum does not depend on the order).
  double worst = h.fixedWorst, value = 0.0;
  if (!hexcorner::CornerValue(edge, length, h.corner, value))
  {
    return 0.0;
  }
  worst = std::min(worst, value);
  for (int m = 0; m < 3; ++m)
  {
    if (!hexcorner::CornerValue(edge, length, HexCornerNeighbors[h.corner][m], value))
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

} // namespace polycube
