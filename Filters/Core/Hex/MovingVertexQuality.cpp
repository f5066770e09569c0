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
      h.movingSlot[k] = -1;
    }
    for (int m = 0; m < 3; ++m) h.movingSlot[hexcorner::edges.edge[h.corner][m]] = static_cast<signed char>(m);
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
  const int c = h.corner;
  const int* own = hexcorner::edges.edge[c];
  // The vertex's three edges, re-measured (the others are the prepared ones).
  Eigen::Vector3d moved[3];
  double movedLength[3];
  for (int m = 0; m < 3; ++m)
  {
    const int a = HexMesh::EdgeCorners[own[m]][0], b = HexMesh::EdgeCorners[own[m]][1];
    moved[m] = (b == c ? position : h.corners[b]) - (a == c ? position : h.corners[a]);
    movedLength[m] = moved[m].norm();
  }
  auto edge = [&](int k) -> const Eigen::Vector3d& { return h.movingSlot[k] < 0 ? h.edge[k] : moved[h.movingSlot[k]]; };
  auto length = [&](int k) { return h.movingSlot[k] < 0 ? h.length[k] : movedLength[h.movingSlot[k]]; };
  // The same minimum as HexScaledJacobian's (a minimum does not depend on the order).
  double worst = h.fixedWorst, value = 0.0;
  const double* ownSign = hexcorner::edges.sign[c];
  if (!hexcorner::CornerValue(moved[0], moved[1], moved[2], movedLength[0], movedLength[1], movedLength[2],
        ownSign[0] * ownSign[1] * ownSign[2], value))
  {
    return 0.0;
  }
  worst = std::min(worst, value);
  for (int m = 0; m < 3; ++m)
  {
    const int n = HexCornerNeighbors[c][m];
    const int* e = hexcorner::edges.edge[n];
    const double* s = hexcorner::edges.sign[n];
    if (!hexcorner::CornerValue(edge(e[0]), edge(e[1]), edge(e[2]), length(e[0]), length(e[1]), length(e[2]),
          s[0] * s[1] * s[2], value))
    {
      return 0.0;
    }
    worst = std::min(worst, value);
  }
  const Eigen::Vector3d* x[8];
  for (int k = 0; k < 8; ++k) x[k] = &h.corners[k];
  x[c] = &position;
  if (!hexcorner::CentreValue(x, value))
  {
    return 0.0;
  }
  return std::min(worst, value);
}

} // namespace polycube
