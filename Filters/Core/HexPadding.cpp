#include "HexPadding.h"

#include "HexQuality.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace polycube
{

bool HexPadding::Pad(HexMesh& mesh, HexPaddingResult* result) const
{
  const std::vector<Quad> quads = mesh.BoundaryQuads();
  if (quads.empty())
  {
    return false;
  }
  const int n = mesh.NumberOfPoints();
  const bool hasPolycube = static_cast<int>(mesh.polycubePoints.size()) == n;
  std::vector<Eigen::Vector3d> normal(n, Eigen::Vector3d::Zero()), polycubeNormal(n, Eigen::Vector3d::Zero());
  std::vector<int> copy(n, -1);
  for (const Quad& q : quads)
  {
    // Twice the area vector of the (possibly non-planar) quad.
    const Eigen::Vector3d a = (mesh.points[q[2]] - mesh.points[q[0]]).cross(mesh.points[q[3]] - mesh.points[q[1]]);
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    if (hasPolycube)
    {
      b = (mesh.polycubePoints[q[2]] - mesh.polycubePoints[q[0]]).cross(mesh.polycubePoints[q[3]] - mesh.polycubePoints[q[1]]);
    }
    for (int v : q)
    {
      normal[v] += a.normalized();
      polycubeNormal[v] += b.normalized();
      copy[v] = 0;
    }
  }
  // Mean incident hex edge length.
  std::vector<double> edgeSum(n, 0.0);
  std::vector<int> edgeCount(n, 0);
  for (const Hex& h : mesh.hexes)
  {
    for (const auto& e : HexMesh::EdgeCorners)
    {
      const double l = (mesh.points[h[e[0]]] - mesh.points[h[e[1]]]).norm();
      for (int k = 0; k < 2; ++k)
      {
        edgeSum[h[e[k]]] += l;
        ++edgeCount[h[e[k]]];
      }
    }
  }
  // Vertex -> hexes, to find hexes a push inverts.
  std::vector<int> offsets(n + 1, 0), incident;
  for (const Hex& h : mesh.hexes)
    for (int v : h) ++offsets[v + 1];
  for (int v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
  incident.resize(offsets[n]);
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
      for (int v : mesh.hexes[h]) incident[fill[v]++] = h;
  }
  HexPaddingResult info;
  std::vector<int> boundary;
  std::vector<double> push(n, 0.0);
  const std::vector<Eigen::Vector3d> original = mesh.points;
  for (int v = 0; v < n; ++v)
  {
    if (copy[v] < 0) continue;
    boundary.push_back(v);
    normal[v].normalize();
    push[v] = this->thickness * edgeSum[v] / std::max(1, edgeCount[v]);
  }
  std::vector<char> reduced(n, 0);
  for (int attempt = 0; attempt <= 6; ++attempt)
  {
    for (int v : boundary)
    {
      mesh.points[v] = original[v] - push[v] * normal[v];
    }
    // Halve the pushes around hexes the push made worse than valid.
    std::vector<int> bad;
    for (int v : boundary)
    {
      for (int i = offsets[v]; i < offsets[v + 1]; ++i)
      {
        if (HexScaledJacobian(mesh, incident[i]) <= 0.0)
        {
          bad.push_back(incident[i]);
        }
      }
    }
    if (bad.empty()) break;
    for (int h : bad)
    {
      for (int v : mesh.hexes[h])
      {
        push[v] = attempt == 6 ? 0.0 : 0.5 * push[v];
        reduced[v] = 1;
      }
    }
    if (attempt == 6)
    {
      for (int v : boundary) mesh.points[v] = original[v] - push[v] * normal[v];
    }
  }
  // Copies on the surface, then one hex per boundary quad: the pushed quad is the bottom (its
  // outward orientation is counterclockwise seen from the copy), the copies the top.
  for (int v : boundary)
  {
    copy[v] = static_cast<int>(mesh.points.size());
    mesh.points.push_back(original[v]);
    if (hasPolycube)
    {
      const Eigen::Vector3d p = mesh.polycubePoints[v];
      mesh.polycubePoints.push_back(p);
      mesh.polycubePoints[v] -= this->thickness * polycubeNormal[v].normalized();
    }
    info.reducedPushes += reduced[v];
  }
  for (const Quad& q : quads)
  {
    mesh.hexes.push_back({ q[0], q[1], q[2], q[3], copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]] });
  }
  info.boundaryVertices = static_cast<int>(boundary.size());
  info.addedHexes = static_cast<int>(quads.size());
  if (result) *result = info;
  return true;
}

} // namespace polycube
