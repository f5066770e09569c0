#include "TriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>

using polycube::TriangleMesh;
using polycube::Vec3;

namespace
{
// Unit tetrahedron oriented outward.
TriangleMesh MakeTetrahedron()
{
  std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  std::vector<polycube::Triangle> tris = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  TriangleMesh mesh(points, tris);
  mesh.BuildAdjacency();
  return mesh;
}
} // namespace

TEST(TriangleMesh, TetrahedronAdjacency)
{
  TriangleMesh mesh = MakeTetrahedron();
  EXPECT_EQ(mesh.NumberOfEdges(), 6);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    EXPECT_EQ(mesh.EdgeValence(e), 2);
  }
  for (int t = 0; t < 4; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int n = mesh.TriangleNeighbor(t, k);
      ASSERT_GE(n, 0);
      EXPECT_NE(n, t);
      // The neighbour shares the edge's two vertices.
      const int a = mesh.Tri(t)[k], b = mesh.Tri(t)[(k + 1) % 3];
      EXPECT_GE(mesh.LocalIndex(n, a), 0);
      EXPECT_GE(mesh.LocalIndex(n, b), 0);
    }
  }
  for (int v = 0; v < 4; ++v)
  {
    EXPECT_EQ(mesh.VertexValence(v), 3);
  }
  EXPECT_NEAR(mesh.SignedVolume(), 1.0 / 6.0, 1e-15);
}

TEST(TriangleMesh, ShellsAndTheirEulerCharacteristics)
{
  // An unused point first, then a tetrahedron, then a second one sharing no vertex with it.
  std::vector<Vec3> points = { { 9, 9, 9 } };
  std::vector<polycube::Triangle> tris;
  const TriangleMesh tetrahedron = MakeTetrahedron();
  for (int copy = 0; copy < 2; ++copy)
  {
    const int b = static_cast<int>(points.size());
    for (const Vec3& p : tetrahedron.Points())
    {
      points.push_back(p * (copy + 1.0));
    }
    for (const polycube::Triangle& t : tetrahedron.Triangles())
    {
      tris.push_back({ t[0] + b, t[1] + b, t[2] + b });
    }
  }
  TriangleMesh mesh(points, tris);
  mesh.BuildAdjacency();
  ASSERT_EQ(mesh.NumberOfShells(), 2);
  EXPECT_EQ(mesh.VertexShell(0), -1);
  for (int v = 1; v < 9; ++v)
  {
    EXPECT_EQ(mesh.VertexShell(v), v < 5 ? 0 : 1);
  }
  EXPECT_EQ(mesh.ShellEulerCharacteristic(0), 2);
  EXPECT_EQ(mesh.ShellEulerCharacteristic(1), 2);
  // Joining them at one vertex makes one (pinched) shell of V - E + F = 7 - 12 + 8.
  for (polycube::Triangle& t : tris)
  {
    for (int& v : t)
    {
      v = v == 5 ? 1 : v;
    }
  }
  mesh.SetGeometry(points, tris);
  EXPECT_EQ(mesh.NumberOfShells(), 0);
  mesh.BuildAdjacency();
  ASSERT_EQ(mesh.NumberOfShells(), 1);
  EXPECT_EQ(mesh.VertexShell(5), -1);
  EXPECT_EQ(mesh.ShellEulerCharacteristic(0), 3);
}

TEST(TriangleMesh, OrderedFanIsCounterClockwiseFromOutside)
{
  const TriangleMesh mesh = MakeTetrahedron();
  std::vector<int> fan, local;
  for (int v = 0; v < 4; ++v)
  {
    ASSERT_TRUE(mesh.OrderedFan(v, fan, local));
    ASSERT_EQ(fan.size(), 3u);
    for (size_t i = 0; i < fan.size(); ++i)
    {
      ASSERT_EQ(mesh.Tri(fan[i])[local[i]], v);
      // Triangle (v, a, b) is followed by the one that has (b, v): counter-clockwise around v
      // seen from outside.
      const int b = mesh.Tri(fan[i])[(local[i] + 2) % 3];
      const int next = fan[(i + 1) % fan.size()];
      const int k = mesh.LocalIndex(next, v);
      EXPECT_EQ(mesh.Tri(next)[(k + 1) % 3], b);
    }
  }
  // Open: one face removed, the fan of its vertices ends at the hole.
  std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  TriangleMesh open(points, { { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } });
  open.BuildAdjacency();
  EXPECT_FALSE(open.OrderedFan(0, fan, local));
  EXPECT_LE(fan.size(), 2u);
  EXPECT_TRUE(open.OrderedFan(3, fan, local));
  EXPECT_EQ(fan.size(), 3u);
}

TEST(TriangleMesh, FlipKeepsAdjacencyConsistent)
{
  TriangleMesh mesh = MakeTetrahedron();
  mesh.FlipOrientation();
  EXPECT_NEAR(mesh.SignedVolume(), -1.0 / 6.0, 1e-15);
  TriangleMesh rebuilt(mesh.Points(), mesh.Triangles());
  rebuilt.BuildAdjacency();
  for (int t = 0; t < 4; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(mesh.TriangleNeighbor(t, k), rebuilt.TriangleNeighbor(t, k));
      EXPECT_EQ(mesh.TriangleEdge(t, k) >= 0, true);
      const auto& ev = mesh.EdgeVertices(mesh.TriangleEdge(t, k));
      const int a = mesh.Tri(t)[k], b = mesh.Tri(t)[(k + 1) % 3];
      EXPECT_EQ(std::min(a, b), ev[0]);
      EXPECT_EQ(std::max(a, b), ev[1]);
    }
  }
}

TEST(TriangleMesh, GeometryHelpers)
{
  TriangleMesh mesh = MakeTetrahedron();
  EXPECT_NEAR(mesh.TriangleArea(0), 0.5, 1e-15);
  EXPECT_NEAR(mesh.TriangleNormal(0).z(), -1.0, 1e-15);
  double angleSum = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    angleSum += mesh.CornerAngle(3, k);
  }
  EXPECT_NEAR(angleSum, M_PI, 1e-12);
  EXPECT_NEAR(mesh.BoundingBoxDiagonal(), std::sqrt(3.0), 1e-15);
}

TEST(TriangleMesh, NonManifoldEdgeHasNoNeighbour)
{
  // Three triangles on one edge (0,1).
  std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } };
  TriangleMesh mesh(points, { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  mesh.BuildAdjacency();
  int valence3 = 0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    valence3 += mesh.EdgeValence(e) == 3;
  }
  EXPECT_EQ(valence3, 1);
  EXPECT_EQ(mesh.TriangleNeighbor(0, 0), -1);
}

#include "Charts.h"
#include "TestMeshIO.h"

TEST(TriangleMesh, ReadsSharedModelsClosed)
{
  for (const char* name : { "fandisk.obj", "spot.obj", "coarse_bracket.stl" })
  {
    TriangleMesh mesh;
    ASSERT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh)) << name;
    int open = 0;
    for (int e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      open += mesh.EdgeValence(e) != 2;
    }
    EXPECT_EQ(open, 0) << name;
  }
}

TEST(Charts, TetrahedronWithTwoLabels)
{
  TriangleMesh mesh = MakeTetrahedron();
  polycube::ChartSet charts = polycube::ComputeCharts(mesh, { 0, 0, 1, 0 });
  EXPECT_EQ(charts.NumberOfCharts(), 2);
  EXPECT_EQ(charts.triangleChart[0], charts.triangleChart[1]);
  EXPECT_EQ(charts.chartSize[charts.triangleChart[0]], 3);
}
