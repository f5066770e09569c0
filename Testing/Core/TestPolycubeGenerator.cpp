// Tests of the exact-polycube generator: the meshes are closed, manifold, outward and exactly
// labelled; the hand-computed truths of the named shapes hold; and the truth satisfies the
// independent identities (Gauss-Bonnet globally, per loop, per corner, and the chart-complex
// Euler formula) on the named shapes and on random voxel unions.
#include "PolycubeGenerator.h"

#include "Charts.h"
#include "Labels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <utility>

using polycube::ClosestLabel;
using polycube::TriangleMesh;
using polycube::Vec3;
using polycube::testing::ExactPolycube;
using polycube::testing::LoopTruth;
using polycube::testing::MakeVoxelPolycube;
using polycube::testing::PolycubeTruth;
using polycube::testing::Voxel;
namespace shapes = polycube::testing::shapes;

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct NamedShape
{
  std::string name;
  std::vector<Voxel> voxels;
};

std::vector<NamedShape> NamedShapes()
{
  return {
    { "Cube", shapes::Cube() },
    { "Cube3", shapes::Cube(3) },
    { "LShape", shapes::LShape() },
    { "Plus", shapes::Plus() },
    { "Staircase", shapes::Staircase() },
    { "Ring", shapes::Ring() },
    { "DoubleRing", shapes::DoubleRing() },
    { "CubeWithTunnel", shapes::CubeWithTunnel() },
    { "SixConnectedV6", shapes::SixConnectedV6() },
    { "FourConnectedV6", shapes::FourConnectedV6() },
  };
}

ExactPolycube Build(const std::vector<Voxel>& voxels, int subdivisions = 1)
{
  ExactPolycube pc;
  std::string reason;
  EXPECT_TRUE(MakeVoxelPolycube(voxels, subdivisions, pc, &reason)) << reason;
  return pc;
}

size_t UniqueVoxelCount(const std::vector<Voxel>& voxels)
{
  return std::set<Voxel>(voxels.begin(), voxels.end()).size();
}

/// Geometry checks of the triangle mesh, independent of the truth builder.
::testing::AssertionResult MeshIsExact(const ExactPolycube& pc, size_t voxelCount, int subdivisions)
{
  const TriangleMesh& mesh = pc.mesh;
  if (!mesh.HasAdjacency())
  {
    return ::testing::AssertionFailure() << "adjacency not built";
  }
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (mesh.EdgeValence(e) != 2)
    {
      return ::testing::AssertionFailure() << "edge " << e << " has valence " << mesh.EdgeValence(e);
    }
  }
  std::set<std::array<long long, 3>> positions;
  for (const Vec3& p : mesh.Points())
  {
    positions.insert({ std::llround(p.x() * subdivisions), std::llround(p.y() * subdivisions),
      std::llround(p.z() * subdivisions) });
  }
  if (static_cast<int>(positions.size()) != mesh.NumberOfPoints())
  {
    return ::testing::AssertionFailure() << "duplicate vertices";
  }
  if (std::abs(mesh.SignedVolume() - static_cast<double>(voxelCount)) > 1e-9)
  {
    return ::testing::AssertionFailure() << "signed volume " << mesh.SignedVolume() << " for " << voxelCount
                                         << " voxels";
  }
  if (static_cast<int>(pc.labels.size()) != mesh.NumberOfTriangles() ||
    static_cast<int>(pc.truth.triangleChart.size()) != mesh.NumberOfTriangles())
  {
    return ::testing::AssertionFailure() << "per-triangle arrays have the wrong size";
  }
  const double smallArea = 0.5 / (subdivisions * subdivisions);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (pc.labels[t] != ClosestLabel(mesh.TriangleNormal(t)))
    {
      return ::testing::AssertionFailure() << "triangle " << t << " label " << pc.labels[t];
    }
    if (std::abs(mesh.TriangleArea(t) - smallArea) > 1e-12)
    {
      return ::testing::AssertionFailure() << "triangle " << t << " area " << mesh.TriangleArea(t);
    }
  }
  // Euler characteristic of the triangle mesh agrees with the quad-mesh genus.
  const int euler = mesh.NumberOfPoints() - mesh.NumberOfEdges() + mesh.NumberOfTriangles();
  if (euler != 2 - 2 * pc.truth.genus)
  {
    return ::testing::AssertionFailure() << "triangle-mesh Euler characteristic " << euler << " for genus "
                                         << pc.truth.genus;
  }
  // Vertex valence from triangle angles (a cross-check only): corners carry their V index,
  // every other vertex is flat.
  std::vector<double> angle(mesh.NumberOfPoints(), 0.0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      angle[mesh.Tri(t)[k]] += mesh.CornerAngle(t, k);
    }
  }
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const int squares = static_cast<int>(std::lround(angle[v] / (Pi / 2)));
    const int expected = pc.truth.cornerType[v] ? pc.truth.cornerType[v] : 4;
    if (squares != expected)
    {
      return ::testing::AssertionFailure() << "vertex " << v << " has angle sum " << angle[v] << ", cornerType "
                                           << pc.truth.cornerType[v];
    }
  }
  // The triangle charts of the exact labels are the truth charts (an independent flood fill).
  const polycube::ChartSet charts = polycube::ComputeCharts(mesh, pc.labels);
  if (charts.NumberOfCharts() != pc.truth.numberOfCharts)
  {
    return ::testing::AssertionFailure() << charts.NumberOfCharts() << " triangle charts, truth "
                                         << pc.truth.numberOfCharts;
  }
  std::map<int, int> truthOf;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    auto [it, inserted] = truthOf.emplace(charts.triangleChart[t], pc.truth.triangleChart[t]);
    if (it->second != pc.truth.triangleChart[t] ||
      pc.truth.chartLabel[pc.truth.triangleChart[t]] != pc.labels[t])
    {
      return ::testing::AssertionFailure() << "triangle " << t << " is in another truth chart";
    }
  }
  return ::testing::AssertionSuccess();
}

/// Identities that the truth must satisfy; each is computed from different parts of the truth.
::testing::AssertionResult TruthIsConsistent(const ExactPolycube& pc)
{
  const PolycubeTruth& truth = pc.truth;
  // Global Gauss-Bonnet, general valence, and the paper's form when no V7+ corner occurs.
  int curvature = 0;
  int corners = 0;
  for (int k = 0; k < static_cast<int>(truth.nVByValence.size()); ++k)
  {
    curvature += (4 - k) * truth.nVByValence[k];
    corners += truth.nVByValence[k];
  }
  const int expected = 8 - 8 * truth.genus;
  if (curvature != expected)
  {
    return ::testing::AssertionFailure() << "sum (4-k) n(V_k) = " << curvature << ", 8-8g = " << expected;
  }
  bool highValence = false;
  for (int k = 7; k < static_cast<int>(truth.nVByValence.size()); ++k)
  {
    highValence = highValence || truth.nVByValence[k] > 0;
  }
  if (!highValence && truth.nV3 - truth.nV5 - 2 * truth.nV6 != expected)
  {
    return ::testing::AssertionFailure() << "n(V3)-n(V5)-2n(V6) = " << truth.nV3 - truth.nV5 - 2 * truth.nV6;
  }
  if (truth.nVByValence[4] != 0)
  {
    return ::testing::AssertionFailure() << "a flat vertex was classified as a corner";
  }
  if (truth.nV3 != truth.nVByValence[3] || truth.nV5 != truth.nVByValence[5] || truth.nV6 != truth.nVByValence[6] ||
    static_cast<int>(truth.cornerVertices.size()) != corners)
  {
    return ::testing::AssertionFailure() << "corner counts disagree";
  }
  int v6 = 0;
  for (int c : truth.nV6ByConnectivity)
  {
    v6 += c;
  }
  if (v6 != truth.nV6)
  {
    return ::testing::AssertionFailure() << "V6 by connectivity does not add up";
  }
  // Per loop Gauss-Bonnet of the planar chart, and exactly one outer loop per chart.
  std::vector<int> outer(truth.numberOfCharts, 0), loopsOfChart(truth.numberOfCharts, 0);
  int tCorners = 0;
  for (const LoopTruth& loop : truth.loops)
  {
    if (loop.nT[1] - loop.nT[3] - 2 * loop.nT[4] != 4 * loop.delta)
    {
      return ::testing::AssertionFailure() << "loop of chart " << loop.chart << ": nT1-nT3-2nT4 = "
                                           << loop.nT[1] - loop.nT[3] - 2 * loop.nT[4] << ", delta " << loop.delta;
    }
    if (loop.label != truth.chartLabel[loop.chart])
    {
      return ::testing::AssertionFailure() << "loop label differs from its chart's";
    }
    outer[loop.chart] += loop.delta > 0;
    ++loopsOfChart[loop.chart];
    tCorners += loop.nT[1] + loop.nT[2] + loop.nT[3] + loop.nT[4];
  }
  for (int c = 0; c < truth.numberOfCharts; ++c)
  {
    if (outer[c] != 1)
    {
      return ::testing::AssertionFailure() << "chart " << c << " has " << outer[c] << " outer loops";
    }
  }
  if (tCorners != static_cast<int>(truth.passages.size()))
  {
    return ::testing::AssertionFailure() << "loop T counts and passages disagree";
  }
  // Per corner: the T indices of its sectors add up to its V index, and there are as many
  // sectors as crease edges.
  std::vector<int> tSum(truth.cornerType.size(), 0), sectors(truth.cornerType.size(), 0);
  for (const auto& p : truth.passages)
  {
    if (truth.cornerType[p.vertex] == 0 || truth.loops[p.loop].chart != p.chart)
    {
      return ::testing::AssertionFailure() << "passage through a non-corner or of another chart";
    }
    tSum[p.vertex] += p.t;
    ++sectors[p.vertex];
  }
  int connectivitySum = 0;
  for (int v : truth.cornerVertices)
  {
    if (tSum[v] != truth.cornerType[v] || sectors[v] != truth.cornerConnectivity[v])
    {
      return ::testing::AssertionFailure() << "corner " << v << ": V" << truth.cornerType[v] << " with T sum "
                                           << tSum[v] << ", " << sectors[v] << " sectors, connectivity "
                                           << truth.cornerConnectivity[v];
    }
    connectivitySum += truth.cornerConnectivity[v];
  }
  // Euler characteristic of the chart complex: corners - polycube edges + sum over charts of
  // (2 - loops) = 2 - 2g (each polycube edge has two corner ends).
  if (connectivitySum % 2 != 0)
  {
    return ::testing::AssertionFailure() << "odd number of polycube edge ends";
  }
  int chartEuler = corners - connectivitySum / 2;
  for (int c = 0; c < truth.numberOfCharts; ++c)
  {
    chartEuler += 2 - loopsOfChart[c];
  }
  if (chartEuler != 2 - 2 * truth.genus)
  {
    return ::testing::AssertionFailure() << "chart complex Euler characteristic " << chartEuler;
  }
  return ::testing::AssertionSuccess();
}

int CountLoops(const PolycubeTruth& truth, const std::function<bool(const LoopTruth&)>& predicate)
{
  int n = 0;
  for (const LoopTruth& loop : truth.loops)
  {
    n += predicate(loop) ? 1 : 0;
  }
  return n;
}

int MeshVertexAt(const ExactPolycube& pc, const Vec3& p)
{
  for (int v = 0; v < pc.mesh.NumberOfPoints(); ++v)
  {
    if ((pc.mesh.Point(v) - p).norm() < 1e-12)
    {
      return v;
    }
  }
  return -1;
}

} // namespace

TEST(PolycubeGenerator, NamedShapesAreExactClosedManifolds)
{
  for (const NamedShape& shape : NamedShapes())
  {
    SCOPED_TRACE(shape.name);
    for (int sub = 1; sub <= 3; ++sub)
    {
      const ExactPolycube pc = Build(shape.voxels, sub);
      EXPECT_TRUE(MeshIsExact(pc, UniqueVoxelCount(shape.voxels), sub)) << "subdivisions " << sub;
      EXPECT_TRUE(TruthIsConsistent(pc)) << "subdivisions " << sub;
      EXPECT_EQ(pc.mesh.NumberOfTriangles(), 2 * sub * sub * pc.truth.numberOfSquares);
    }
  }
}

TEST(PolycubeGenerator, CubeTruth)
{
  for (int n : { 1, 2 })
  {
    const ExactPolycube pc = Build(shapes::Cube(n));
    const PolycubeTruth& t = pc.truth;
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.nV3, 8);
    EXPECT_EQ(t.nV5, 0);
    EXPECT_EQ(t.nV6, 0);
    EXPECT_EQ(t.numberOfCharts, 6);
    ASSERT_EQ(t.loops.size(), 6u);
    for (const LoopTruth& loop : t.loops)
    {
      EXPECT_EQ(loop.delta, 1);
      EXPECT_EQ(loop.nT[1], 4);
      EXPECT_EQ(loop.nT[2] + loop.nT[3] + loop.nT[4], 0);
      EXPECT_EQ(loop.length, 4 * n);
    }
    EXPECT_EQ(t.numberOfSquares, 6 * n * n);
    EXPECT_EQ(t.numberOfCreaseEdges, 12 * n);
    for (int v : t.cornerVertices)
    {
      EXPECT_EQ(t.cornerConnectivity[v], 3);
    }
  }
}

TEST(PolycubeGenerator, LShapeTruth)
{
  // The L outline has 5 convex and 1 concave corner; extruded: 10 V3 and 2 V5. Charts: two
  // L-shaped caps (5 T1 + 1 T3) and six rectangular walls (4 T1).
  const ExactPolycube pc = Build(shapes::LShape());
  const PolycubeTruth& t = pc.truth;
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.nV3, 10);
  EXPECT_EQ(t.nV5, 2);
  EXPECT_EQ(t.nV6, 0);
  EXPECT_EQ(t.numberOfCharts, 8);
  EXPECT_EQ(t.loops.size(), 8u);
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.nT[1] == 5 && l.nT[3] == 1; }), 2);
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.nT[1] == 4 && l.nT[3] == 0; }), 6);
  // The concave vertical edge runs from (1,1,0) to (1,1,1): both ends are V5.
  for (const Vec3& p : { Vec3(1, 1, 0), Vec3(1, 1, 1) })
  {
    const int v = MeshVertexAt(pc, p);
    ASSERT_GE(v, 0);
    EXPECT_EQ(t.cornerType[v], 5);
    EXPECT_EQ(t.cornerConnectivity[v], 3);
  }
}

TEST(PolycubeGenerator, PlusAndStaircaseTruth)
{
  {
    const PolycubeTruth t = Build(shapes::Plus()).truth;
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.nV3, 16);
    EXPECT_EQ(t.nV5, 8);
    EXPECT_EQ(t.numberOfCharts, 14);
    EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.nT[1] == 8 && l.nT[3] == 4; }), 2);
  }
  {
    const PolycubeTruth t = Build(shapes::Staircase()).truth;
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.nV3, 12);
    EXPECT_EQ(t.nV5, 4);
    EXPECT_EQ(t.numberOfCharts, 10);
    // The two side caps are the staircase outline: 6 T1 and 2 T3.
    EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.nT[1] == 6 && l.nT[3] == 2; }), 2);
  }
}

TEST(PolycubeGenerator, RingTruth)
{
  const PolycubeTruth t = Build(shapes::Ring()).truth;
  EXPECT_EQ(t.genus, 1);
  EXPECT_EQ(t.nV3, 8);
  EXPECT_EQ(t.nV5, 8);
  EXPECT_EQ(t.nV3 - t.nV5 - 2 * t.nV6, 0);
  EXPECT_EQ(t.numberOfCharts, 10);
  EXPECT_EQ(t.loops.size(), 12u);
  // Each annular cap has an inner loop with four T3 corners.
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.delta == -1 && l.nT[3] == 4 && l.nT[1] == 0; }), 2);
}

TEST(PolycubeGenerator, DoubleRingTruth)
{
  const PolycubeTruth t = Build(shapes::DoubleRing()).truth;
  EXPECT_EQ(t.genus, 2);
  EXPECT_EQ(t.nV3, 8);
  EXPECT_EQ(t.nV5, 16);
  EXPECT_EQ(t.nV3 - t.nV5 - 2 * t.nV6, -8);
  EXPECT_EQ(t.numberOfCharts, 14);
  EXPECT_EQ(t.loops.size(), 18u);
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.delta == -1; }), 4);
}

TEST(PolycubeGenerator, CubeWithTunnelTruth)
{
  const PolycubeTruth t = Build(shapes::CubeWithTunnel()).truth;
  EXPECT_EQ(t.genus, 1);
  EXPECT_EQ(t.nV3, 8);
  EXPECT_EQ(t.nV5, 8);
  EXPECT_EQ(t.numberOfCharts, 10);
  EXPECT_EQ(t.loops.size(), 12u);
  // The +Z and -Z faces are pierced by the tunnel: one inner loop each.
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.delta == -1; }), 2);
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.delta == -1 && l.label == 4; }), 1);
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.delta == -1 && l.label == 5; }), 1);
  EXPECT_EQ(CountLoops(t, [](const LoopTruth& l) { return l.delta == -1 && l.length == 4 && l.nT[3] == 4; }), 2);
}

TEST(PolycubeGenerator, SixConnectedV6)
{
  for (int sub : { 1, 2 })
  {
    const ExactPolycube pc = Build(shapes::SixConnectedV6(), sub);
    const PolycubeTruth& t = pc.truth;
    const int v = MeshVertexAt(pc, Vec3(1, 1, 1));
    ASSERT_GE(v, 0);
    EXPECT_EQ(t.cornerType[v], 6);
    EXPECT_EQ(t.cornerConnectivity[v], 6);
    EXPECT_EQ(t.nV6, 1);
    EXPECT_EQ(t.nV6ByConnectivity[6], 1);
    // Six sectors, each one square: six T1.
    int passages = 0;
    for (const auto& p : t.passages)
    {
      if (p.vertex == v)
      {
        EXPECT_EQ(p.t, 1);
        ++passages;
      }
    }
    EXPECT_EQ(passages, 6);
    EXPECT_EQ(t.genus, 0);
    // 13 V3 (four at each arm's tip, and the corner at the origin), three V5 at the inner ends
    // of the re-entrant edges (1,1,0), (1,0,1), (0,1,1): 13 - 3 - 2 = 8. Charts: three L-shaped
    // back faces, three tips, two sides per arm.
    EXPECT_EQ(t.nV3, 13);
    EXPECT_EQ(t.nV5, 3);
    EXPECT_EQ(t.numberOfCharts, 12);
    for (const Vec3& p : { Vec3(1, 1, 0), Vec3(1, 0, 1), Vec3(0, 1, 1) })
    {
      const int w = MeshVertexAt(pc, p);
      ASSERT_GE(w, 0);
      EXPECT_EQ(t.cornerType[w], 5);
    }
  }
}

TEST(PolycubeGenerator, FourConnectedV6)
{
  const ExactPolycube pc = Build(shapes::FourConnectedV6());
  const PolycubeTruth& t = pc.truth;
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.nV6, 1);
  EXPECT_EQ(t.nV6ByConnectivity[4], 1);
  const int v = MeshVertexAt(pc, Vec3(1, 1, 1));
  ASSERT_GE(v, 0);
  EXPECT_EQ(t.cornerType[v], 6);
  EXPECT_EQ(t.cornerConnectivity[v], 4);
  // Two T1 and two T2 sectors.
  std::multiset<int> ts;
  for (const auto& p : t.passages)
  {
    if (p.vertex == v)
    {
      ts.insert(p.t);
    }
  }
  EXPECT_EQ(ts, std::multiset<int>({ 1, 1, 2, 2 }));
  // Regression values (they satisfy 12 - 2 - 2 = 8).
  EXPECT_EQ(t.nV3, 12);
  EXPECT_EQ(t.nV5, 2);
  EXPECT_EQ(t.numberOfCharts, 10);
}

TEST(PolycubeGenerator, ChartTouchingAVertexTwice)
{
  // A 4x4x2 slab with a bump on top at cell (1,2) and a pit at cell (2,1): at (2,2,2) the top
  // chart owns the two diagonal quadrants (2,2) and (1,1), two sectors of one chart.
  std::vector<Voxel> voxels;
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 4; ++y)
    {
      for (int x = 0; x < 4; ++x)
      {
        if (!(x == 2 && y == 1 && z == 1))
        {
          voxels.push_back({ x, y, z });
        }
      }
    }
  }
  voxels.push_back({ 1, 2, 2 });
  for (int sub : { 1, 2 })
  {
    const ExactPolycube pc = Build(voxels, sub);
    EXPECT_TRUE(MeshIsExact(pc, voxels.size(), sub));
    EXPECT_TRUE(TruthIsConsistent(pc));
    const PolycubeTruth& t = pc.truth;
    const int v = MeshVertexAt(pc, Vec3(2, 2, 2));
    ASSERT_GE(v, 0);
    EXPECT_EQ(t.cornerType[v], 6);
    // The bump's hole and the pit's hole touch at v. Walking with the chart on the left, each
    // sector leads from one hole's edge to the other's, so the two holes form ONE inner loop of
    // length 8 through v twice (T1 at both passages, T3 at the six other corners: 2 - 6 = -4).
    // Splitting it into two square holes would break per-loop Gauss-Bonnet (1 - 3 = -2).
    std::set<int> topLoops;
    int topPassages = 0;
    for (const auto& p : t.passages)
    {
      if (p.vertex == v && t.chartLabel[p.chart] == 4)
      {
        ++topPassages;
        topLoops.insert(p.loop);
        EXPECT_EQ(p.t, 1);
      }
    }
    EXPECT_EQ(topPassages, 2);
    ASSERT_EQ(topLoops.size(), 1u);
    const LoopTruth& loop = t.loops[*topLoops.begin()];
    EXPECT_EQ(loop.delta, -1);
    EXPECT_EQ(loop.length, 8);
    EXPECT_EQ(loop.nT[1], 2);
    EXPECT_EQ(loop.nT[3], 6);
    // The top chart: an outer loop and the merged inner loop.
    EXPECT_EQ(CountLoops(t, [&](const LoopTruth& l) { return l.chart == loop.chart; }), 2);
    EXPECT_EQ(t.genus, 0);
  }
}

TEST(PolycubeGenerator, SubdivisionKeepsTruth)
{
  for (const NamedShape& shape : NamedShapes())
  {
    SCOPED_TRACE(shape.name);
    const ExactPolycube base = Build(shape.voxels, 1);
    for (int sub : { 2, 3 })
    {
      const ExactPolycube pc = Build(shape.voxels, sub);
      const PolycubeTruth& a = base.truth;
      const PolycubeTruth& b = pc.truth;
      EXPECT_EQ(a.genus, b.genus);
      EXPECT_EQ(a.numberOfCharts, b.numberOfCharts);
      EXPECT_EQ(a.nV3, b.nV3);
      EXPECT_EQ(a.nV5, b.nV5);
      EXPECT_EQ(a.nV6, b.nV6);
      EXPECT_EQ(a.nV6ByConnectivity, b.nV6ByConnectivity);
      ASSERT_EQ(a.loops.size(), b.loops.size());
      for (size_t i = 0; i < a.loops.size(); ++i)
      {
        EXPECT_EQ(a.loops[i].nT, b.loops[i].nT);
        EXPECT_EQ(a.loops[i].delta, b.loops[i].delta);
        EXPECT_EQ(a.loops[i].label, b.loops[i].label);
      }
      // Corners are at the same places; subdivision points are never corners.
      ASSERT_EQ(a.cornerVertices, b.cornerVertices);
      for (int v : a.cornerVertices)
      {
        EXPECT_EQ((base.mesh.Point(v) - pc.mesh.Point(v)).norm(), 0.0);
        EXPECT_EQ(a.cornerType[v], b.cornerType[v]);
        EXPECT_EQ(a.cornerConnectivity[v], b.cornerConnectivity[v]);
      }
      for (int v = b.numberOfGridVertices; v < pc.mesh.NumberOfPoints(); ++v)
      {
        EXPECT_EQ(b.cornerType[v], 0);
      }
      EXPECT_EQ(static_cast<int>(b.cornerType.size()), pc.mesh.NumberOfPoints());
    }
  }
}

TEST(PolycubeGenerator, RandomUnionsSatisfyIdentities)
{
  int manifold = 0;
  int withV6 = 0, withHoles = 0, withGenus = 0;
  for (unsigned seed = 0; seed < 200; ++seed)
  {
    const int count = 3 + static_cast<int>(seed % 14);
    const std::vector<Voxel> voxels = polycube::testing::RandomVoxelUnion(seed, count, 4);
    ASSERT_EQ(voxels.size(), static_cast<size_t>(count));
    ExactPolycube pc;
    std::string reason;
    if (!MakeVoxelPolycube(voxels, 1, pc, &reason))
    {
      EXPECT_EQ(reason.find("internal"), std::string::npos) << "seed " << seed << ": " << reason;
      continue;
    }
    ++manifold;
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_TRUE(MeshIsExact(pc, voxels.size(), 1));
    EXPECT_TRUE(TruthIsConsistent(pc));
    withV6 += pc.truth.nV6 > 0;
    withGenus += pc.truth.genus > 0;
    withHoles += CountLoops(pc.truth, [](const LoopTruth& l) { return l.delta < 0; }) > 0;
  }
  RecordProperty("manifold", manifold);
  EXPECT_GE(manifold, 60);
  // The random set exercises the unusual cases too.
  EXPECT_GE(withV6, 5);
  std::cout << "random unions: " << manifold << " of 200 manifold, " << withV6 << " with V6, " << withGenus
            << " with genus > 0, " << withHoles << " with inner loops\n";
}

TEST(PolycubeGenerator, TunnelledBlocksSatisfyIdentities)
{
  int manifold = 0, withGenus = 0, withHoles = 0, withV6 = 0, maxGenus = 0;
  for (unsigned seed = 0; seed < 200; ++seed)
  {
    const std::vector<Voxel> voxels =
      polycube::testing::RandomTunnelledBlock(seed, 6, 1 + static_cast<int>(seed % 4), static_cast<int>(seed % 5));
    ExactPolycube pc;
    std::string reason;
    if (!MakeVoxelPolycube(voxels, 1, pc, &reason))
    {
      EXPECT_EQ(reason.find("internal"), std::string::npos) << "seed " << seed << ": " << reason;
      continue;
    }
    ++manifold;
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_TRUE(MeshIsExact(pc, voxels.size(), 1));
    EXPECT_TRUE(TruthIsConsistent(pc));
    withGenus += pc.truth.genus > 0;
    maxGenus = std::max(maxGenus, pc.truth.genus);
    withV6 += pc.truth.nV6 > 0;
    withHoles += CountLoops(pc.truth, [](const LoopTruth& l) { return l.delta < 0; }) > 0;
  }
  EXPECT_GE(manifold, 100);
  EXPECT_GE(withGenus, 50);
  EXPECT_GE(maxGenus, 3);
  EXPECT_GE(withHoles, 50);
  EXPECT_GE(withV6, 20);
  std::cout << "tunnelled blocks: " << manifold << " of 200 manifold, " << withGenus << " with genus > 0 (max "
            << maxGenus << "), " << withHoles << " with inner loops, " << withV6 << " with V6\n";
  EXPECT_EQ(polycube::testing::RandomTunnelledBlock(3, 5, 2, 2), polycube::testing::RandomTunnelledBlock(3, 5, 2, 2));
}

TEST(PolycubeGenerator, RandomVoxelUnionIsDeterministicAndFaceConnected)
{
  const std::vector<Voxel> a = polycube::testing::RandomVoxelUnion(7, 20, 4);
  EXPECT_EQ(a, polycube::testing::RandomVoxelUnion(7, 20, 4));
  EXPECT_NE(a, polycube::testing::RandomVoxelUnion(8, 20, 4));
  EXPECT_EQ(UniqueVoxelCount(a), 20u);
  const std::set<Voxel> set(a.begin(), a.end());
  // Every voxel after the first touches an earlier one by a face (grown from the seed).
  for (size_t i = 0; i < a.size(); ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      EXPECT_GE(a[i][d], 0);
      EXPECT_LT(a[i][d], 4);
    }
    if (i == 0)
    {
      continue;
    }
    bool touches = false;
    for (size_t j = 0; j < i && !touches; ++j)
    {
      int manhattan = 0;
      for (int d = 0; d < 3; ++d)
      {
        manhattan += std::abs(a[i][d] - a[j][d]);
      }
      touches = manhattan == 1;
    }
    EXPECT_TRUE(touches) << "voxel " << i;
  }
  EXPECT_EQ(polycube::testing::RandomVoxelUnion(1, 100, 2).size(), 8u);
}

TEST(PolycubeGenerator, RejectsNonManifoldAndDisconnected)
{
  ExactPolycube pc;
  std::string reason;
  // Two voxels sharing only an edge.
  EXPECT_FALSE(MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 1, 0 } }, 1, pc, &reason));
  EXPECT_NE(reason.find("edge"), std::string::npos) << reason;
  // Sharing only a vertex.
  EXPECT_FALSE(MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 1, 1 } }, 1, pc, &reason));
  EXPECT_NE(reason.find("vertex"), std::string::npos) << reason;
  // Edge contact inside a larger union: an L of three with a diagonal fourth.
  EXPECT_FALSE(MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 1, 0 } }, 1, pc, &reason));
  // Vertex contact inside a larger union.
  EXPECT_FALSE(MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 1, 1 } }, 1, pc, &reason));
  // Separate pieces.
  EXPECT_FALSE(MakeVoxelPolycube({ { 0, 0, 0 }, { 5, 0, 0 } }, 1, pc, &reason));
  EXPECT_NE(reason.find("not connected"), std::string::npos) << reason;
  // A block with an enclosed cavity has two boundary components.
  std::vector<Voxel> hollow;
  for (const Voxel& v : shapes::Cube(3))
  {
    if (v != Voxel{ 1, 1, 1 })
    {
      hollow.push_back(v);
    }
  }
  EXPECT_FALSE(MakeVoxelPolycube(hollow, 1, pc, &reason));
  EXPECT_FALSE(MakeVoxelPolycube({}, 1, pc, &reason));
  EXPECT_FALSE(MakeVoxelPolycube(shapes::Cube(), 0, pc, &reason));
  // Duplicates and negative coordinates are fine.
  EXPECT_TRUE(MakeVoxelPolycube({ { -3, -2, -1 }, { -3, -2, -1 }, { -2, -2, -1 } }, 2, pc, &reason)) << reason;
  EXPECT_TRUE(MeshIsExact(pc, 2, 2));
  EXPECT_EQ(pc.truth.nV3, 8);
  EXPECT_EQ(pc.truth.numberOfCharts, 6);
}

TEST(PolycubeGenerator, DisplaceSmoothlyIsBoundedAndFlipsNothing)
{
  const double amplitude = 0.15;
  for (const NamedShape& shape : NamedShapes())
  {
    SCOPED_TRACE(shape.name);
    for (int sub : { 1, 3 })
    {
      const ExactPolycube pc = Build(shape.voxels, sub);
      TriangleMesh moved = pc.mesh;
      polycube::testing::DisplaceSmoothly(moved, amplitude, 11);
      double maxMove = 0;
      for (int v = 0; v < moved.NumberOfPoints(); ++v)
      {
        maxMove = std::max(maxMove, (moved.Point(v) - pc.mesh.Point(v)).norm());
      }
      EXPECT_LE(maxMove, amplitude + 1e-12);
      EXPECT_GT(maxMove, 0.2 * amplitude); // it does move
      for (int t = 0; t < moved.NumberOfTriangles(); ++t)
      {
        ASSERT_GT(moved.TriangleNormal(t).dot(pc.mesh.TriangleNormal(t)), 0.0) << "triangle " << t;
        // Gentle enough that every triangle keeps its label.
        ASSERT_EQ(ClosestLabel(moved.TriangleNormal(t)), pc.labels[t]) << "triangle " << t;
      }
      EXPECT_EQ(moved.Triangles(), pc.mesh.Triangles());
      EXPECT_GT(moved.SignedVolume(), 0.0);
    }
  }
  // Deterministic per seed, different across seeds.
  const ExactPolycube pc = Build(shapes::LShape(), 2);
  TriangleMesh a = pc.mesh, b = pc.mesh, c = pc.mesh;
  polycube::testing::DisplaceSmoothly(a, amplitude, 5);
  polycube::testing::DisplaceSmoothly(b, amplitude, 5);
  polycube::testing::DisplaceSmoothly(c, amplitude, 6);
  EXPECT_EQ(a.Points(), b.Points());
  EXPECT_NE(a.Points(), c.Points());
}
