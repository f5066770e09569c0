#include "HexPadding.h"

#include "HexQuality.h"

#include "Labels.h"

#include <Eigen/Dense>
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
  // Per vertex and label of the incident quads: the sum of their unit normals.
  std::vector<std::array<Eigen::Vector3d, 6>> labelNormal(n);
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
    const int label = hasPolycube && b.squaredNorm() > 0.0 ? ClosestLabel(b) : ClosestLabel(a);
    for (int v : q)
    {
      if (copy[v] < 0)
      {
        labelNormal[v].fill(Eigen::Vector3d::Zero());
      }
      labelNormal[v][label] += a.normalized();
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
    // The offset d that moves the vertex by the same depth from every incident face (one
    // normal per label): n_l . d = -1 in the least-squares, minimum-norm sense. On a face it is
    // the inward normal, on a right-angled crease or corner the diagonal that keeps the pushed
    // layer parallel to each face (length sqrt 2, sqrt 3).
    std::vector<Eigen::Vector3d> rows;
    for (const Eigen::Vector3d& m : labelNormal[v])
    {
      if (m.squaredNorm() > 0.0) rows.push_back(m.normalized());
    }
    Eigen::MatrixXd a(rows.size(), 3);
    for (size_t r = 0; r < rows.size(); ++r) a.row(r) = rows[r].transpose();
    normal[v] = -a.completeOrthogonalDecomposition().solve(Eigen::VectorXd::Constant(rows.size(), -1.0));
    if (!(normal[v].norm() < 4.0))
    {
      normal[v] = normal[v].normalized() * 4.0; // nearly parallel faces of opposite labels
    }
    push[v] = this->thickness * edgeSum[v] / std::max(1, edgeCount[v]);
  }
  std::vector<char> reduced(n, 0);
  for (int attempt = 0; attempt <= 6; ++attempt)
  {
    for (int v : boundary)
    {
      mesh.points[v] = original[v] - push[v] * normal[v];
    }
    // Halve the pushes at the vertices of old hexes the push inverted and of new hexes (between
    // the pushed quad and the surface quad) that would be inverted.
    std::vector<int> bad;
    for (int v : boundary)
    {
      for (int i = offsets[v]; i < offsets[v + 1]; ++i)
      {
        if (HexScaledJacobian(mesh, incident[i]) <= 0.0)
        {
          bad.insert(bad.end(), mesh.hexes[incident[i]].begin(), mesh.hexes[incident[i]].end());
        }
      }
    }
    for (const Quad& q : quads)
    {
      std::array<Eigen::Vector3d, 8> corners;
      for (int k = 0; k < 4; ++k)
      {
        corners[k] = mesh.points[q[k]];
        corners[k + 4] = original[q[k]];
      }
      if (HexScaledJacobian(corners) <= 0.0)
      {
        bad.insert(bad.end(), q.begin(), q.end());
      }
    }
    if (bad.empty()) break;
    std::sort(bad.begin(), bad.end());
    bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
    for (int v : bad)
    {
      if (copy[v] < 0) continue; // interior vertices do not move
      push[v] = attempt == 6 ? 0.0 : 0.5 * push[v];
      reduced[v] = 1;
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
