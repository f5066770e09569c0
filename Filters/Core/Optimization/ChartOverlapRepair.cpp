#include "ChartOverlapRepair.h"

#include "Charts.h"
#include "Labels.h"
#include "RealisabilityChecker.h"
#include "ValidityChecker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace polycube
{
namespace
{

// Triangles more nearly perpendicular to their label than this are left out of the overlap
// test: their projections are slivers, and a triangle facing away folds over its neighbours.
constexpr double MinimumFacing = 0.05;
// A grid of at most this many cells per side over a chart's projection.
constexpr double MaximumCellsPerSide = 512.0;

using Triangle2 = std::array<Eigen::Vector2d, 3>;

// Whether the interiors of two triangles overlap (separating axis test; touching counts as not).
bool InteriorsOverlap(const Triangle2& a, const Triangle2& b)
{
  for (const Triangle2* p : { &a, &b })
  {
    const Triangle2& x = *p;
    const Triangle2& y = p == &a ? b : a;
    for (int i = 0; i < 3; ++i)
    {
      const Eigen::Vector2d e = x[(i + 1) % 3] - x[i];
      const Eigen::Vector2d axis(-e.y(), e.x());
      double xMin = 1e300, xMax = -1e300, yMin = 1e300, yMax = -1e300;
      for (int k = 0; k < 3; ++k)
      {
        xMin = std::min(xMin, x[k].dot(axis));
        xMax = std::max(xMax, x[k].dot(axis));
        yMin = std::min(yMin, y[k].dot(axis));
        yMax = std::max(yMax, y[k].dot(axis));
      }
      const double tolerance = 1e-9 * std::max({ std::abs(xMin), std::abs(xMax), e.squaredNorm() });
      if (xMax <= yMin + tolerance || yMax <= xMin + tolerance)
      {
        return false;
      }
    }
  }
  return true;
}

bool ShareVertex(const Triangle& a, const Triangle& b)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (a[i] == b[j])
      {
        return true;
      }
    }
  }
  return false;
}

// Triangles projected along one axis onto the plane of the other two, in a grid of cells.
struct Projection
{
  std::vector<int> triangles;
  std::vector<Triangle2> projected;
  std::vector<double> height; ///< the centroid's coordinate along the axis
  std::unordered_map<std::int64_t, std::vector<int>> grid; ///< cell -> indices into `triangles`
};

Projection Project(const TriangleMesh& mesh, std::vector<int> triangles, int axis)
{
  Projection p;
  p.triangles = std::move(triangles);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const std::size_t n = p.triangles.size();
  p.projected.resize(n);
  p.height.resize(n);
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Triangle& tri = mesh.Tri(p.triangles[i]);
    p.height[i] = mesh.TriangleCentroid(p.triangles[i])[axis];
    area += mesh.TriangleArea(p.triangles[i]);
    for (int k = 0; k < 3; ++k)
    {
      const Vec3& x = mesh.Point(tri[k]);
      p.projected[i][k] = Eigen::Vector2d(x[u], x[v]);
      lo = lo.cwiseMin(p.projected[i][k]);
      hi = hi.cwiseMax(p.projected[i][k]);
    }
  }
  if (n == 0)
  {
    return p;
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double cell = std::max(2.0 * std::sqrt(area / n), extent / MaximumCellsPerSide);
  for (std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector2d a = p.projected[i][0], b = p.projected[i][0];
    for (int k = 1; k < 3; ++k)
    {
      a = a.cwiseMin(p.projected[i][k]);
      b = b.cwiseMax(p.projected[i][k]);
    }
    const int i0 = static_cast<int>(std::floor((a.x() - lo.x()) / cell));
    const int i1 = static_cast<int>(std::floor((b.x() - lo.x()) / cell));
    const int j0 = static_cast<int>(std::floor((a.y() - lo.y()) / cell));
    const int j1 = static_cast<int>(std::floor((b.y() - lo.y()) / cell));
    for (int x = i0; x <= i1; ++x)
    {
      for (int y = j0; y <= j1; ++y)
      {
        p.grid[(static_cast<std::int64_t>(x) << 32) | static_cast<std::uint32_t>(y)].push_back(static_cast<int>(i));
      }
    }
  }
  return p;
}

// Calls found(i, j) once for each pair of projected triangles that `wanted(i, j)` accepts, that
// share no vertex and whose projections' interiors overlap (i < j, indices into p.triangles).
template <class Wanted, class Found>
void ForEachOverlap(const TriangleMesh& mesh, const Projection& p, Wanted wanted, Found found)
{
  std::unordered_set<std::uint64_t> tested;
  for (const auto& entry : p.grid)
  {
    const std::vector<int>& in = entry.second;
    for (std::size_t a = 0; a < in.size(); ++a)
    {
      for (std::size_t b = a + 1; b < in.size(); ++b)
      {
        const int i = std::min(in[a], in[b]), j = std::max(in[a], in[b]);
        if (!wanted(i, j) || ShareVertex(mesh.Tri(p.triangles[i]), mesh.Tri(p.triangles[j])))
        {
          continue;
        }
        if (!tested.insert((static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint32_t>(j)).second)
        {
          continue;
        }
        if (InteriorsOverlap(p.projected[i], p.projected[j]))
        {
          found(i, j);
        }
      }
    }
  }
}

// The levels a step may cut at: quantiles of the overlapping pairs' middle heights.
std::vector<double> CutLevels(std::vector<double> middles)
{
  std::vector<double> levels;
  if (middles.empty())
  {
    return levels;
  }
  std::sort(middles.begin(), middles.end());
  for (double q : { 0.5, 0.35, 0.65, 0.2, 0.8, 0.1, 0.9 })
  {
    levels.push_back(middles[static_cast<std::size_t>(q * (middles.size() - 1) + 0.5)]);
  }
  return levels;
}

// The triangles of every chart.
std::vector<std::vector<int>> ChartMembers(const TriangleMesh& mesh, const ChartSet& charts)
{
  std::vector<std::vector<int>> members(charts.NumberOfCharts());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    members[charts.triangleChart[t]].push_back(t);
  }
  return members;
}

// The triangles of `members` that face their chart's label enough to be tested.
std::vector<int> FacingTriangles(const TriangleMesh& mesh, const std::vector<int>& members, int label)
{
  std::vector<int> facing;
  for (int t : members)
  {
    if (LabelAlignment(mesh.TriangleNormal(t), label) > MinimumFacing)
    {
      facing.push_back(t);
    }
  }
  return facing;
}

// The overlap of one chart with itself, or overlappingPairs = 0.
ChartOverlap SelfOverlapOf(const TriangleMesh& mesh, const std::vector<int>& members, int label, double minimumGap)
{
  ChartOverlap overlap;
  overlap.label = label;
  overlap.triangles = static_cast<int>(members.size());
  const Projection p = Project(mesh, FacingTriangles(mesh, members, label), LabelAxis(label));
  std::vector<double> middles;
  ForEachOverlap(
    mesh, p, [&](int i, int j) { return std::abs(p.height[i] - p.height[j]) >= minimumGap; },
    [&](int i, int j) {
      ++overlap.overlappingPairs;
      middles.push_back(0.5 * (p.height[i] + p.height[j]));
      const double gap = std::abs(p.height[i] - p.height[j]);
      if (gap > overlap.largestGap)
      {
        overlap.largestGap = gap;
        overlap.where = mesh.TriangleCentroid(p.triangles[p.height[i] > p.height[j] ? i : j]);
      }
    });
  overlap.levels = CutLevels(std::move(middles));
  overlap.level = overlap.levels.empty() ? 0.0 : overlap.levels[0];
  return overlap;
}

// Pairs of charts of opposite labels of one axis that cross: where one facing +axis lies above
// one facing -axis (the solid between them), the upper reaches at least `minimumGap` below the
// lower one's top, so that their planes may swap when each is flattened.
std::vector<ChartOverlap> CrossingsOf(const TriangleMesh& mesh, const ChartSet& charts,
  const std::vector<std::vector<int>>& members, int axis, double minimumGap)
{
  const int upLabel = MakeLabel(axis, 1), downLabel = MakeLabel(axis, -1);
  std::vector<double> lowest(charts.NumberOfCharts(), 1e300), highest(charts.NumberOfCharts(), -1e300);
  std::vector<int> triangles;
  for (int c = 0; c < charts.NumberOfCharts(); ++c)
  {
    if (charts.chartLabel[c] != upLabel && charts.chartLabel[c] != downLabel)
    {
      continue;
    }
    for (int t : members[c])
    {
      const double h = mesh.TriangleCentroid(t)[axis];
      lowest[c] = std::min(lowest[c], h);
      highest[c] = std::max(highest[c], h);
    }
    const std::vector<int> facing = FacingTriangles(mesh, members[c], charts.chartLabel[c]);
    triangles.insert(triangles.end(), facing.begin(), facing.end());
  }
  const Projection p = Project(mesh, std::move(triangles), axis);
  auto chartOf = [&](int i) { return charts.triangleChart[p.triangles[i]]; };
  // For a pair (i, j): which of them is the upper (+axis) one, or -1.
  auto upper = [&](int i, int j) {
    const int ci = chartOf(i), cj = chartOf(j);
    if (charts.chartLabel[ci] == charts.chartLabel[cj])
    {
      return -1;
    }
    const int up = charts.chartLabel[ci] == upLabel ? i : j;
    const int down = up == i ? j : i;
    const bool crossing = p.height[up] > p.height[down] && highest[chartOf(down)] - lowest[chartOf(up)] >= minimumGap;
    return crossing ? up : -1;
  };
  std::map<std::pair<int, int>, ChartOverlap> found;
  std::map<std::pair<int, int>, std::vector<double>> middles;
  ForEachOverlap(
    mesh, p, [&](int i, int j) { return upper(i, j) >= 0; },
    [&](int i, int j) {
      const int up = upper(i, j), down = up == i ? j : i;
      const std::pair<int, int> key(chartOf(up), chartOf(down));
      ChartOverlap& o = found[key];
      o.chart = key.first;
      o.otherChart = key.second;
      o.label = upLabel;
      o.otherLabel = downLabel;
      o.triangles = charts.chartSize[key.first];
      o.otherTriangles = charts.chartSize[key.second];
      ++o.overlappingPairs;
      o.largestGap = highest[key.second] - lowest[key.first];
      o.where = mesh.TriangleCentroid(p.triangles[up]);
      middles[key].push_back(0.5 * (p.height[up] + p.height[down]));
    });
  std::vector<ChartOverlap> crossings;
  for (auto& entry : found)
  {
    entry.second.levels = CutLevels(std::move(middles[entry.first]));
    entry.second.level = entry.second.levels[0];
    crossings.push_back(entry.second);
  }
  return crossings;
}

// Relabels the triangles of `members` (a chart of `label`) that `level` crosses, one label per
// edge-connected band: the direction its normals descend in, without the chart's axis. Returns
// the bands relabelled.
int Step(const TriangleMesh& mesh, const std::vector<int>& members, int label, double level, std::vector<int>& labels)
{
  const int axis = LabelAxis(label);
  std::unordered_set<int> band;
  for (int t : members)
  {
    const Triangle& tri = mesh.Tri(t);
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < 3; ++k)
    {
      lo = std::min(lo, mesh.Point(tri[k])[axis]);
      hi = std::max(hi, mesh.Point(tri[k])[axis]);
    }
    if (lo < level && level < hi)
    {
      band.insert(t);
    }
  }
  int steps = 0;
  std::unordered_set<int> done;
  for (int seed : members)
  {
    if (!band.count(seed) || done.count(seed))
    {
      continue;
    }
    std::vector<int> component{ seed };
    done.insert(seed);
    Vec3 normal = Vec3::Zero();
    for (std::size_t i = 0; i < component.size(); ++i)
    {
      normal += mesh.TriangleAreaVector(component[i]);
      for (int n : mesh.TriangleNeighbors(component[i]))
      {
        if (n >= 0 && band.count(n) && done.insert(n).second)
        {
          component.push_back(n);
        }
      }
    }
    normal[axis] = 0.0;
    int k = 0;
    normal.cwiseAbs().maxCoeff(&k);
    if (normal.norm() <= 0.0)
    {
      continue;
    }
    const int riser = MakeLabel(k, normal[k] > 0.0 ? 1 : -1);
    for (int t : component)
    {
      labels[t] = riser;
    }
    ++steps;
  }
  return steps;
}

// FindChartOverlaps on charts computed already.
std::vector<ChartOverlap> OverlapsOf(const TriangleMesh& mesh, const ChartSet& charts,
  const std::vector<std::vector<int>>& members, double minimumGap)
{
  std::vector<ChartOverlap> overlaps;
  for (int c = 0; c < charts.NumberOfCharts(); ++c)
  {
    if (!IsValidLabel(charts.chartLabel[c]))
    {
      continue;
    }
    ChartOverlap overlap = SelfOverlapOf(mesh, members[c], charts.chartLabel[c], minimumGap);
    if (overlap.overlappingPairs > 0)
    {
      overlap.chart = c;
      overlaps.push_back(overlap);
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const std::vector<ChartOverlap> crossings = CrossingsOf(mesh, charts, members, axis, minimumGap);
    overlaps.insert(overlaps.end(), crossings.begin(), crossings.end());
  }
  std::stable_sort(overlaps.begin(), overlaps.end(),
    [](const ChartOverlap& a, const ChartOverlap& b) { return a.largestGap > b.largestGap; });
  return overlaps;
}

} // namespace

std::vector<ChartOverlap> FindChartOverlaps(const TriangleMesh& mesh, const std::vector<int>& labels, double minimumGap)
{
  const ChartSet charts = ComputeCharts(mesh, labels);
  return OverlapsOf(mesh, charts, ChartMembers(mesh, charts), minimumGap);
}

std::string DescribeChartOverlaps(const std::vector<ChartOverlap>& overlaps, double diagonal)
{
  std::ostringstream out;
  out.precision(3);
  for (std::size_t i = 0; i < overlaps.size(); ++i)
  {
    const ChartOverlap& o = overlaps[i];
    out << (i > 0 ? "; " : "") << "chart " << o.chart << " (" << LabelName(o.label) << ", " << o.triangles
        << " triangles) ";
    if (o.otherChart < 0)
    {
      out << "overlaps itself " << o.largestGap << " apart";
    }
    else
    {
      out << "lies above chart " << o.otherChart << " (" << LabelName(o.otherLabel) << ", " << o.otherTriangles
          << " triangles) and reaches " << o.largestGap << " below its top";
    }
    out << " (" << o.largestGap / std::max(diagonal, 1e-300) << " of the diagonal) near (" << o.where.x() << ", "
        << o.where.y() << ", " << o.where.z() << ")";
  }
  return out.str();
}

int ChartOverlapRepair::Repair(const TriangleMesh& mesh, std::vector<int>& labels, ChartOverlapRepairResult* result) const
{
  ChartOverlapRepairResult info;
  const double minimumGap = this->minimumGapFraction * mesh.BoundingBoxDiagonal();
  const std::vector<int> original = labels;
  ValidityChecker validity;
  RealisabilityChecker realisability;
  ChartSet charts = ComputeCharts(mesh, labels);
  std::vector<std::vector<int>> members = ChartMembers(mesh, charts);
  std::vector<ChartOverlap> overlaps = OverlapsOf(mesh, charts, members, minimumGap);
  info.overlappingCharts = static_cast<int>(overlaps.size());
  for (int round = 0; round < this->maximumRounds && !overlaps.empty(); ++round)
  {
    // One chart at a time, at the first of its levels that keeps the labeling valid; a step
    // relabels only its own chart's triangles, so the other charts' members stay as they are.
    int roundSteps = 0;
    for (const ChartOverlap& overlap : overlaps)
    {
      bool kept = false;
      for (double level : overlap.levels)
      {
        std::vector<int> trial = labels;
        int steps = Step(mesh, members[overlap.chart], overlap.label, level, trial);
        if (overlap.otherChart >= 0)
        {
          steps += Step(mesh, members[overlap.otherChart], overlap.otherLabel, level, trial);
        }
        if (steps == 0)
        {
          continue;
        }
        const ValidityReport& report = validity.Evaluate(mesh, trial);
        if (!report.enhancedValid || !realisability.Evaluate(mesh, trial).IsRealisable())
        {
          info.rejectedValidityEnergy = report.validityEnergy;
          continue;
        }
        labels = std::move(trial);
        roundSteps += steps;
        kept = true;
        break;
      }
      info.rejected = info.rejected || !kept;
    }
    if (roundSteps == 0)
    {
      break;
    }
    ++info.rounds;
    info.steps += roundSteps;
    charts = ComputeCharts(mesh, labels);
    members = ChartMembers(mesh, charts);
    overlaps = OverlapsOf(mesh, charts, members, minimumGap);
  }
  info.remainingCharts = static_cast<int>(overlaps.size());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    info.changedTriangles += labels[t] != original[t];
  }
  if (result)
  {
    *result = info;
  }
  return info.changedTriangles;
}

} // namespace polycube
