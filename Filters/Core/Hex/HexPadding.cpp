#include "HexPadding.h"

#include "HexBoundaryStructure.h"
#include "HexQuality.h"
#include "Labels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>

namespace polycube
{

bool HexPadding::Pad(HexMesh& mesh, HexPaddingResult& out) const
{
  out = HexPaddingResult();
  const std::vector<Quad> quads = mesh.BoundaryQuads();
  const int n = mesh.NumberOfPoints();
  const int originalHexes = mesh.NumberOfHexes();
  if (quads.empty())
  {
    out.message = "HexPadding: the mesh has no boundary";
    return false;
  }
  const bool hasPolycube = static_cast<int>(mesh.polycubePoints.size()) == n;
  const std::vector<int> quadLabels = BoundaryQuadLabels(mesh, quads);
  // Per boundary vertex and label: the sum of its quads' (area-weighted) normals.
  std::vector<int> directions(n, 0);
  std::vector<std::array<Eigen::Vector3d, 6>> normals(n);
  for (size_t i = 0; i < quads.size(); ++i)
  {
    const Quad& q = quads[i];
    const int label = quadLabels[i];
    const Eigen::Vector3d normal = (mesh.points[q[2]] - mesh.points[q[0]]).cross(mesh.points[q[3]] - mesh.points[q[1]]);
    for (int v : q)
    {
      if (!(directions[v] & (1 << label))) normals[v][label] = Eigen::Vector3d::Zero();
      directions[v] |= 1 << label;
      normals[v][label] += normal;
    }
  }
  int opposite = 0;
  for (int v = 0; v < n; ++v) opposite += (directions[v] & (directions[v] >> 1) & 0b010101) != 0;
  if (opposite > 0)
  {
    out.message = "HexPadding: " + std::to_string(opposite) +
      " boundary vertices where the polycube is thinner than one cell (opposite faces meet); no padding layer "
      "is possible there: use a finer scale or no padding";
    return false;
  }
  // Mean hex edge length at each vertex.
  std::vector<double> edgeSum(n, 0.0);
  std::vector<int> edgeCount(n, 0);
  for (const Hex& h : mesh.hexes)
  {
    for (const auto& e : HexMesh::EdgeCorners)
    {
      const double length = (mesh.points[h[e[0]]] - mesh.points[h[e[1]]]).norm();
      for (int end : { h[e[0]], h[e[1]] })
      {
        edgeSum[end] += length;
        ++edgeCount[end];
      }
    }
  }
  std::vector<double> before;
  ComputeHexQuality(mesh, &before);

  std::vector<int> copy(n, -1);
  std::vector<Eigen::Vector3d> offset(n, Eigen::Vector3d::Zero());
  for (int v = 0; v < n; ++v)
  {
    if (directions[v] == 0) continue;
    Eigen::Vector3d inward = Eigen::Vector3d::Zero(), polycubeInward = Eigen::Vector3d::Zero();
    for (int label = 0; label < 6; ++label)
    {
      if (!(directions[v] & (1 << label))) continue;
      const double length = normals[v][label].norm();
      inward += length > 0.0 ? Eigen::Vector3d(normals[v][label] / length) : LabelDirection(label);
      polycubeInward += LabelDirection(label);
    }
    offset[v] = this->thickness * edgeSum[v] / std::max(1, edgeCount[v]) * inward;
    copy[v] = static_cast<int>(mesh.points.size());
    mesh.points.push_back(mesh.points[v] - offset[v]);
    if (hasPolycube) mesh.polycubePoints.push_back(mesh.polycubePoints[v] - this->thickness * polycubeInward);
  }
  // The hexes keep the copies; each boundary quad (outward) spans a hex to them.
  for (Hex& h : mesh.hexes)
  {
    for (int& v : h)
    {
      if (copy[v] >= 0) v = copy[v];
    }
  }
  for (const Quad& q : quads)
  {
    mesh.hexes.push_back({ copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]], q[0], q[1], q[2], q[3] });
  }
  out.paddingHexes = static_cast<int>(quads.size());

  // The hexes that touch a copy, and whether each must come out valid (the new ones, and the old
  // ones that were).
  std::vector<int> touched;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    const bool touches = h >= originalHexes ||
      std::any_of(mesh.hexes[h].begin(), mesh.hexes[h].end(), [&](int v) { return v >= n; });
    if (touches && (h >= originalHexes || before[h] > 0.0)) touched.push_back(h);
  }
  std::vector<double> scale(mesh.NumberOfPoints(), 1.0);
  std::vector<char> shortened(mesh.NumberOfPoints(), 0);
  for (int round = 0;; ++round)
  {
    std::vector<char> bad(mesh.NumberOfPoints(), 0);
    int inverted = 0;
    for (int h : touched)
    {
      if (HexScaledJacobian(mesh, h) > 0.0) continue;
      ++inverted;
      for (int v : mesh.hexes[h])
      {
        if (v >= n) bad[v] = 1;
      }
    }
    out.invertedAfter = inverted;
    if (inverted == 0 || round == maximumHalvings) break;
    for (int v = 0; v < n; ++v)
    {
      if (copy[v] < 0 || !bad[copy[v]]) continue;
      scale[copy[v]] *= 0.5;
      shortened[copy[v]] = 1;
      mesh.points[copy[v]] = mesh.points[v] - scale[copy[v]] * offset[v];
    }
  }
  for (char s : shortened) out.shortenedCopies += s;
  out.ok = true;
  out.message = "HexPadding: " + std::to_string(out.paddingHexes) + " hexes added";
  return true;
}

} // namespace polycube
