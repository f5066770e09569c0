#include "HexPadding.h"

#include "HexBoundaryStructure.h"
#include "HexQuality.h"
#include "Labels.h"

#include <Eigen/Geometry>

#include "UnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace polycube
{

namespace
{

Eigen::Vector3d QuadNormal(const HexMesh& mesh, const Quad& q)
{
  return (mesh.points[q[2]] - mesh.points[q[0]]).cross(mesh.points[q[3]] - mesh.points[q[1]]);
}

std::uint64_t EdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

} // namespace

HexPaddingSelection SelectPaddedQuads(const HexMesh& mesh, double smoothEdgeAngle)
{
  HexPaddingSelection selection;
  const std::vector<Quad> quads = mesh.BoundaryQuads();
  const std::vector<int> labels = BoundaryQuadLabels(mesh, quads);
  const int nq = static_cast<int>(quads.size());
  const int n = mesh.NumberOfPoints();
  selection.selected.assign(nq, 0);
  if (nq == 0) return selection;

  // The two quads of each boundary edge (a closed boundary has exactly two).
  std::unordered_map<std::uint64_t, std::array<int, 2>> edgeQuads;
  edgeQuads.reserve(2 * static_cast<size_t>(nq));
  for (int i = 0; i < nq; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      auto& pair = edgeQuads.try_emplace(EdgeKey(quads[i][k], quads[i][(k + 1) % 4]), std::array<int, 2>{ -1, -1 }).first->second;
      pair[pair[0] < 0 ? 0 : 1] = i;
    }
  }
  // Charts: quads joined across edges whose two quads share a label.
  std::vector<int> parent(nq);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [key, pair] : edgeQuads)
  {
    if (pair[1] >= 0 && labels[pair[0]] == labels[pair[1]]) parent[FindRoot(parent, pair[0])] = FindRoot(parent, pair[1]);
  }
  std::vector<int> chartOf(nq, -1), chartIndex(nq, -1);
  for (int i = 0; i < nq; ++i)
  {
    const int root = FindRoot(parent, i);
    if (chartIndex[root] < 0) chartIndex[root] = selection.charts++;
    chartOf[i] = chartIndex[root];
  }
  std::vector<char> chartSelected(selection.charts, 0);

  // The hexes around each boundary vertex, to tell a concave polycube edge (three hexes around
  // it) from a convex one (one).
  std::vector<char> onBoundary(n, 0);
  for (const Quad& q : quads)
  {
    for (int v : q) onBoundary[v] = 1;
  }
  std::vector<std::vector<int>> hexesAt(n);
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    for (int v : mesh.hexes[h])
    {
      if (onBoundary[v]) hexesAt[v].push_back(h);
    }
  }
  auto hexesAround = [&](int a, int b) {
    int count = 0;
    for (int h : hexesAt[a])
    {
      for (const auto& e : HexMesh::EdgeCorners)
      {
        const int u = mesh.hexes[h][e[0]], w = mesh.hexes[h][e[1]];
        if ((u == a && w == b) || (u == b && w == a))
        {
          ++count;
          break;
        }
      }
    }
    return count;
  };

  const double smoothCosine = std::cos(smoothEdgeAngle * 3.14159265358979323846 / 180.0);
  std::vector<std::array<int, 2>> concave; // chart pairs across concave polycube edges
  for (const auto& [key, pair] : edgeQuads)
  {
    if (pair[1] < 0 || labels[pair[0]] == labels[pair[1]]) continue;
    const Eigen::Vector3d a = QuadNormal(mesh, quads[pair[0]]), b = QuadNormal(mesh, quads[pair[1]]);
    const double lengths = a.norm() * b.norm();
    if (lengths > 0.0 && a.dot(b) > smoothCosine * lengths)
    {
      ++selection.smoothEdgeSegments;
      chartSelected[chartOf[pair[0]]] = chartSelected[chartOf[pair[1]]] = 1;
    }
    const int from = static_cast<int>(key >> 32), to = static_cast<int>(key & 0xffffffffu);
    if (hexesAround(from, to) >= 3) concave.push_back({ chartOf[pair[0]], chartOf[pair[1]] });
  }
  for (char c : chartSelected) selection.smoothCharts += c;

  // Quads around each boundary vertex, for the axis closure.
  std::vector<std::vector<int>> quadsAt(n);
  for (int i = 0; i < nq; ++i)
  {
    for (int v : quads[i]) quadsAt[v].push_back(i);
  }
  for (bool changed = true; changed;)
  {
    changed = false;
    for (const auto& [c0, c1] : concave)
    {
      if (chartSelected[c0] != chartSelected[c1]) chartSelected[c0] = chartSelected[c1] = changed = true;
    }
    for (int v = 0; v < n; ++v)
    {
      unsigned axes = 0;
      for (int i : quadsAt[v])
      {
        if (chartSelected[chartOf[i]]) axes |= 1u << (labels[i] / 2);
      }
      if (axes == 0) continue;
      for (int i : quadsAt[v])
      {
        if (!chartSelected[chartOf[i]] && (axes & (1u << (labels[i] / 2))))
        {
          chartSelected[chartOf[i]] = 1;
          changed = true;
        }
      }
    }
  }
  for (int i = 0; i < nq; ++i) selection.selected[i] = chartSelected[chartOf[i]];
  for (char c : chartSelected) selection.selectedCharts += c;
  return selection;
}

bool HexPadding::Pad(HexMesh& mesh, HexPaddingResult& out) const
{
  return this->Pad(mesh, out, std::vector<char>(mesh.BoundaryQuads().size(), 1));
}

bool HexPadding::Pad(HexMesh& mesh, HexPaddingResult& out, const std::vector<char>& selected) const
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
  if (selected.size() != quads.size())
  {
    out.message = "HexPadding: the selection has " + std::to_string(selected.size()) + " flags for " +
      std::to_string(quads.size()) + " boundary quads";
    return false;
  }
  if (std::none_of(selected.begin(), selected.end(), [](char s) { return s != 0; }))
  {
    out.message = "HexPadding: no boundary quad selected";
    return false;
  }
  const bool hasPolycube = static_cast<int>(mesh.polycubePoints.size()) == n;
  const std::vector<int> quadLabels = BoundaryQuadLabels(mesh, quads);
  // Per vertex of a padded quad and label: the sum of its padded quads' (area-weighted) normals.
  std::vector<int> directions(n, 0);
  std::vector<std::array<Eigen::Vector3d, 6>> normals(n);
  for (size_t i = 0; i < quads.size(); ++i)
  {
    if (!selected[i]) continue;
    const Quad& q = quads[i];
    const int label = quadLabels[i];
    const Eigen::Vector3d normal = QuadNormal(mesh, q);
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
  for (size_t i = 0; i < quads.size(); ++i)
  {
    if (!selected[i]) continue;
    const Quad& q = quads[i];
    mesh.hexes.push_back({ copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]], q[0], q[1], q[2], q[3] });
  }
  out.paddingHexes = mesh.NumberOfHexes() - originalHexes;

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
