#include "HexLayerCollapse.h"

#include "HexBoundaryStructure.h"
#include "HexQuality.h"
#include "UnionFind.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace polycube
{
namespace
{

struct BoundaryTopology
{
  bool manifold = false;
  long long eulerCharacteristic = 0;
  int components = 0;
};

std::array<int, 3> GridPoint(const HexMesh& mesh, int v)
{
  const Eigen::Vector3d& g = mesh.polycubePoints[v];
  return { static_cast<int>(std::lround(g.x())), static_cast<int>(std::lround(g.y())),
    static_cast<int>(std::lround(g.z())) };
}

long long Pack(int i, int j, int k)
{
  constexpr long long offset = 1 << 20;
  return ((i + offset) << 42) | ((j + offset) << 21) | (k + offset);
}

/// Lowest grid coordinate of hex h along each axis (its cell).
std::array<int, 3> CellOf(const HexMesh& mesh, const Hex& h)
{
  std::array<int, 3> low = GridPoint(mesh, h[0]);
  for (int c = 1; c < 8; ++c)
  {
    const std::array<int, 3> g = GridPoint(mesh, h[c]);
    for (int d = 0; d < 3; ++d) low[d] = std::min(low[d], g[d]);
  }
  return low;
}

/// Whether the boundary is a closed 2-manifold (every boundary edge on exactly two boundary
/// quads, no face on three hexes, no hex with a repeated vertex), with its Euler characteristic
/// and number of components.
BoundaryTopology Topology(const HexMesh& mesh)
{
  BoundaryTopology out;
  for (const Hex& h : mesh.hexes)
  {
    std::array<int, 8> sorted = h;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return out;
  }
  int overused = 0;
  const std::vector<Quad> quads = mesh.BoundaryQuads(nullptr, nullptr, &overused);
  if (overused > 0) return out;
  std::vector<std::pair<int, int>> edges;
  edges.reserve(4 * quads.size());
  std::vector<int> parent(mesh.NumberOfPoints());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> onBoundary(mesh.NumberOfPoints(), 0);
  for (const Quad& q : quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int a = q[i], b = q[(i + 1) % 4];
      edges.emplace_back(std::min(a, b), std::max(a, b));
      onBoundary[a] = 1;
      parent[FindRoot(parent, a)] = FindRoot(parent, b);
    }
  }
  std::sort(edges.begin(), edges.end());
  long long edgeCount = 0;
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return out;
    ++edgeCount;
    i = j;
  }
  long long vertexCount = 0;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (!onBoundary[v]) continue;
    ++vertexCount;
    out.components += FindRoot(parent, v) == v;
  }
  out.manifold = true;
  out.eulerCharacteristic = vertexCount - edgeCount + static_cast<long long>(quads.size());
  return out;
}

/// Per vertex, the polycube labels of its boundary quads as bits.
std::vector<unsigned> BoundaryLabelBits(const HexMesh& mesh)
{
  const std::vector<Quad> quads = mesh.BoundaryQuads();
  const std::vector<int> labels = BoundaryQuadLabels(mesh, quads);
  std::vector<unsigned> bits(mesh.NumberOfPoints(), 0u);
  for (size_t i = 0; i < quads.size(); ++i)
  {
    for (int v : quads[i]) bits[v] |= 1u << labels[i];
  }
  return bits;
}

/// `mesh` with the layer of cells between levels k and k+1 of axis d removed, or false when that
/// would change a column's runs of cells (a one-cell plate or gap). `labelBits`: BoundaryLabelBits
/// of `mesh`.
bool RemoveLayer(const HexMesh& mesh, const std::vector<unsigned>& labelBits, int d, int k, HexMesh& out)
{
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  std::unordered_set<long long> cells;
  std::unordered_set<long long> columns;
  for (const Hex& h : mesh.hexes)
  {
    const std::array<int, 3> c = CellOf(mesh, h);
    if (c[d] < k - 1 || c[d] > k + 1) continue;
    cells.insert(Pack(c[a], c[b], c[d]));
    columns.insert(Pack(c[a], c[b], 0));
  }
  constexpr long long offset = 1 << 20;
  for (long long column : columns)
  {
    const int i = static_cast<int>((column >> 42) - offset), j = static_cast<int>(((column >> 21) & ((1 << 21) - 1)) - offset);
    const bool below = cells.count(Pack(i, j, k - 1)) > 0, in = cells.count(Pack(i, j, k)) > 0,
               above = cells.count(Pack(i, j, k + 1)) > 0;
    if (below == above && in != below) return false;
  }

  const int n = mesh.NumberOfPoints();
  std::unordered_map<long long, int> lowerLevel;
  for (int v = 0; v < n; ++v)
  {
    const std::array<int, 3> g = GridPoint(mesh, v);
    if (g[d] == k) lowerLevel.emplace(Pack(g[a], g[b], 0), v);
  }
  std::vector<int> target(n);
  std::iota(target.begin(), target.end(), 0);
  std::vector<Eigen::Vector3d> points = mesh.points;
  for (int v = 0; v < n; ++v)
  {
    const std::array<int, 3> g = GridPoint(mesh, v);
    if (g[d] != k + 1) continue;
    const auto lower = lowerLevel.find(Pack(g[a], g[b], 0));
    if (lower == lowerLevel.end()) continue;
    const int l = lower->second;
    target[v] = l;
    const size_t upperLabels = std::bitset<32>(labelBits[v]).count(), lowerLabels = std::bitset<32>(labelBits[l]).count();
    if (upperLabels > lowerLabels) points[l] = mesh.points[v];
    else if (upperLabels == lowerLabels) points[l] = 0.5 * (mesh.points[l] + mesh.points[v]);
  }
  std::vector<int> newIndex(n, -1);
  out = HexMesh();
  for (int v = 0; v < n; ++v)
  {
    if (target[v] != v) continue;
    newIndex[v] = out.NumberOfPoints();
    out.points.push_back(points[v]);
    Eigen::Vector3d g = mesh.polycubePoints[v];
    if (GridPoint(mesh, v)[d] > k) g[d] -= 1.0;
    out.polycubePoints.push_back(g);
  }
  for (const Hex& h : mesh.hexes)
  {
    if (CellOf(mesh, h)[d] == k) continue;
    Hex mapped;
    for (int c = 0; c < 8; ++c) mapped[c] = newIndex[target[h[c]]];
    out.hexes.push_back(mapped);
  }
  return true;
}

} // namespace

namespace
{
struct Candidate
{
  double thickness;
  int axis;
  int gap; // between planes[axis][gap] and planes[axis][gap + 1]
};

/// The layers one integer apart whose planes lie closer than `maximumThickness` cells.
std::vector<Candidate> Candidates(const QuantizedPolycube& quantized, double maximumThickness)
{
  std::vector<Candidate> candidates;
  for (int d = 0; d < 3; ++d)
  {
    const std::vector<double>& planes = quantized.planes[d];
    const std::vector<int>& integers = quantized.integers[d];
    for (size_t i = 0; i + 1 < planes.size() && i + 1 < integers.size(); ++i)
    {
      const double thickness = quantized.polycubeScale * (planes[i + 1] - planes[i]);
      if (integers[i + 1] - integers[i] == 1 && thickness < maximumThickness)
      {
        candidates.push_back({ thickness, d, static_cast<int>(i) });
      }
    }
  }
  return candidates;
}
} // namespace

int HexLayerCollapse::CountCandidates(const QuantizedPolycube& quantized) const
{
  return quantized.polycubeScale > 0.0 ? static_cast<int>(Candidates(quantized, this->maximumThickness).size()) : 0;
}

void HexLayerCollapse::Collapse(HexMesh& mesh, const QuantizedPolycube& quantized, HexLayerCollapseResult& out) const
{
  out = HexLayerCollapseResult();
  if (mesh.hexes.empty() || mesh.polycubePoints.size() != mesh.points.size() || quantized.polycubeScale <= 0.0)
  {
    return;
  }
  std::vector<Candidate> candidates = Candidates(quantized, this->maximumThickness);
  out.candidates = static_cast<int>(candidates.size());
  if (candidates.empty()) return;
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Candidate& x, const Candidate& y) { return x.thickness < y.thickness; });

  const BoundaryTopology topology = Topology(mesh);
  if (!topology.manifold) return;
  int inverted = ComputeHexQuality(mesh).inverted;
  std::vector<unsigned> labelBits = BoundaryLabelBits(mesh);
  std::array<std::vector<int>, 3> collapsedGaps;
  auto collapsedIn = [&](int d, int first, int last) { // collapsed gaps with first <= gap < last
    return static_cast<int>(std::count_if(
      collapsedGaps[d].begin(), collapsedGaps[d].end(), [&](int g) { return g >= first && g < last; }));
  };
  for (const Candidate& candidate : candidates)
  {
    const int d = candidate.axis, gap = candidate.gap;
    const std::vector<int>& integers = quantized.integers[d];
    // Every chart across the gap keeps at least one cell along d.
    const bool chartsKeepACell = std::all_of(quantized.chartSpans[d].begin(), quantized.chartSpans[d].end(),
      [&](const std::array<int, 2>& span) {
        return span[0] > gap || span[1] <= gap ||
          integers[span[1]] - integers[span[0]] - collapsedIn(d, span[0], span[1]) - 1 >= 1;
      });
    if (!chartsKeepACell) continue;
    // Levels above earlier collapses of the same axis moved down by one each.
    const int level = integers[gap] - collapsedIn(d, 0, gap);
    HexMesh collapsed;
    if (!RemoveLayer(mesh, labelBits, d, level, collapsed)) continue;
    const BoundaryTopology after = Topology(collapsed);
    if (!after.manifold || after.eulerCharacteristic != topology.eulerCharacteristic ||
      after.components != topology.components)
    {
      continue;
    }
    const int invertedAfter = ComputeHexQuality(collapsed).inverted;
    if (invertedAfter > inverted) continue;
    out.removedHexes += mesh.NumberOfHexes() - collapsed.NumberOfHexes();
    mesh = std::move(collapsed);
    labelBits = BoundaryLabelBits(mesh);
    inverted = invertedAfter;
    collapsedGaps[d].push_back(gap);
    ++out.collapsed;
    ++out.collapsedPerAxis[d];
  }
}

} // namespace polycube
