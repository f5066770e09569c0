// Validity theorem on small hand-built meshes whose answers are known by hand.
#include "Labels.h"
#include "ValidityChecker.h"
#include "ValidityTestUtilities.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>

using namespace polycube;

namespace
{
// Surface of the box [0,sx]x[0,sy]x[0,sz], every unit square split into two triangles,
// welded, outward oriented, adjacency built.
TriangleMesh MakeBox(int sx, int sy, int sz)
{
  const std::array<int, 3> size = { sx, sy, sz };
  std::map<std::array<int, 3>, int> index;
  std::vector<Vec3> points;
  std::vector<Triangle> tris;
  auto vertex = [&](const std::array<int, 3>& p) {
    auto it = index.find(p);
    if (it != index.end())
    {
      return it->second;
    }
    index[p] = static_cast<int>(points.size());
    points.emplace_back(p[0], p[1], p[2]);
    return static_cast<int>(points.size()) - 1;
  };
  for (int d = 0; d < 3; ++d)
  {
    for (int side = 0; side < 2; ++side)
    {
      // u x v = +e_d; swap them on the negative side so that triangles face outward.
      int u = (d + 1) % 3, w = (d + 2) % 3;
      if (side == 0)
      {
        std::swap(u, w);
      }
      for (int i = 0; i < size[u]; ++i)
      {
        for (int j = 0; j < size[w]; ++j)
        {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[d] = side * size[d];
            p[u] = i + di;
            p[w] = j + dj;
            return vertex(p);
          };
          const int a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), e = corner(0, 1);
          tris.push_back({ a, b, c });
          tris.push_back({ a, c, e });
        }
      }
    }
  }
  TriangleMesh mesh(points, tris);
  mesh.BuildAdjacency();
  return mesh;
}

// Orients every triangle of a convex polyhedron away from the centroid of its vertices.
TriangleMesh MakeConvex(const std::vector<Vec3>& points, std::vector<Triangle> tris)
{
  Vec3 center = Vec3::Zero();
  for (const Vec3& p : points)
  {
    center += p;
  }
  center /= static_cast<double>(points.size());
  for (Triangle& t : tris)
  {
    const Vec3 n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    if (n.dot(points[t[0]] - center) < 0)
    {
      std::swap(t[1], t[2]);
    }
  }
  TriangleMesh mesh(points, tris);
  mesh.BuildAdjacency();
  return mesh;
}

std::vector<int> NormalLabels(const TriangleMesh& mesh)
{
  std::vector<int> labels(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    labels[t] = ClosestLabel(mesh.TriangleNormal(t));
  }
  return labels;
}

int FindPoint(const TriangleMesh& mesh, const Vec3& p)
{
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if ((mesh.Point(v) - p).norm() < 1e-12)
    {
      return v;
    }
  }
  return -1;
}

// The triangles around v counter-clockwise seen from outside.
std::vector<int> OrderedFan(const TriangleMesh& mesh, int v)
{
  std::vector<int> fan;
  int t = *mesh.VertexTrianglesBegin(v);
  do
  {
    fan.push_back(t);
    t = mesh.TriangleNeighbor(t, (mesh.LocalIndex(t, v) + 2) % 3);
  } while (t != fan[0]);
  return fan;
}
} // namespace

TEST(ValidityHandBuilt, SubdividedCubeIsValid)
{
  for (int n = 1; n <= 3; ++n)
  {
    TriangleMesh mesh = MakeBox(n, n, n);
    ValidityChecker checker;
    const ValidityReport& r = checker.Evaluate(mesh, NormalLabels(mesh));
    EXPECT_EQ(r.numberOfCharts, 6);
    EXPECT_EQ(r.genus, 0);
    EXPECT_EQ(r.nV3, 8);
    EXPECT_EQ(r.nV5, 0);
    EXPECT_EQ(r.nV6, 0);
    EXPECT_EQ(r.nErrorVertices, 0);
    EXPECT_EQ(r.numberOfCorners, 8);
    EXPECT_EQ(r.numberOfPolycubeEdges, 12);
    EXPECT_EQ(r.nTurningPoints, 0);
    ASSERT_EQ(r.loops.size(), 6u);
    for (const BoundaryLoop& loop : r.loops)
    {
      EXPECT_EQ(loop.delta, 1);
      EXPECT_EQ(loop.nT[1], 4);
      EXPECT_EQ(loop.nT[2] + loop.nT[3] + loop.nT[4], 0);
      EXPECT_EQ(loop.residual, 0);
      EXPECT_EQ(static_cast<int>(loop.vertices.size()), 4 * n);
      EXPECT_NEAR(loop.projectedArea, n * n, 1e-12);
    }
    for (int c = 0; c < 6; ++c)
    {
      EXPECT_EQ(r.chartNeighbors[c].size(), 4u);
      EXPECT_EQ(r.chartGenus[c], 0);
    }
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      const Vec3& p = mesh.Point(v);
      const bool corner = (p.x() == 0 || p.x() == n) && (p.y() == 0 || p.y() == n) && (p.z() == 0 || p.z() == n);
      EXPECT_EQ(r.cornerType[v], corner ? 3 : 0);
      EXPECT_EQ(r.cornerConnectivity[v], corner ? 3 : 0);
    }
    EXPECT_TRUE(r.condition1);
    EXPECT_TRUE(r.condition2);
    EXPECT_TRUE(r.condition3);
    EXPECT_TRUE(r.enhancedValid);
    EXPECT_EQ(r.globalResidual, 0);
    EXPECT_EQ(r.validityEnergy, 0);
    EXPECT_TRUE(r.traditionalValid);
    EXPECT_EQ(r.invalidityScore, 0);
    EXPECT_TRUE(r.failures.empty());
    polycube::testing::ExpectConsistentReport(mesh, r);
  }
}

TEST(ValidityHandBuilt, BoxReusesTheChecker)
{
  // The same checker on meshes of different sizes, back and forth: buffers must be resized.
  ValidityChecker checker;
  TriangleMesh big = MakeBox(4, 3, 2);
  TriangleMesh small = MakeBox(1, 1, 1);
  for (int round = 0; round < 2; ++round)
  {
    const ValidityReport& a = checker.Evaluate(big, NormalLabels(big));
    EXPECT_TRUE(a.enhancedValid);
    EXPECT_EQ(a.loops.size(), 6u);
    const ValidityReport& b = checker.Evaluate(small, NormalLabels(small));
    EXPECT_TRUE(b.enhancedValid);
    EXPECT_EQ(b.cornerType.size(), 8u);
  }
}

TEST(ValidityHandBuilt, TriangularPrismFailsCondition3)
{
  // Side normals -Y, -X and (1,2,0)/sqrt5 (labelled +Y): five charts, caps with three corners.
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 2, 0, 1 }, { 0, 1, 1 } };
  const std::vector<Triangle> tris = { { 0, 1, 2 }, { 3, 4, 5 }, { 0, 1, 4 }, { 0, 4, 3 }, { 0, 2, 5 },
    { 0, 5, 3 }, { 1, 2, 5 }, { 1, 5, 4 } };
  TriangleMesh mesh = MakeConvex(points, tris);
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, NormalLabels(mesh));
  EXPECT_EQ(r.numberOfCharts, 5);
  EXPECT_EQ(r.numberOfCorners, 6);
  ASSERT_EQ(r.loops.size(), 5u);
  int caps = 0;
  for (const BoundaryLoop& loop : r.loops)
  {
    if (loop.label == 4 || loop.label == 5)
    {
      ++caps;
      EXPECT_EQ(loop.nT[1], 3);
      EXPECT_EQ(loop.residual, -1);
    }
  }
  EXPECT_EQ(caps, 2);
  EXPECT_FALSE(r.condition3);
  EXPECT_FALSE(r.enhancedValid);
  EXPECT_GT(r.validityEnergy, 0);
  // The -Y / +Y sides meet along the edge at x = 2: folds, so the traditional test fails too.
  EXPECT_EQ(r.nOppositeLabelBoundaries, 1);
  EXPECT_FALSE(r.traditionalValid);
  bool named = false;
  for (const std::string& f : r.failures)
  {
    named = named || f.find("condition 3: outer loop of chart") != std::string::npos;
  }
  EXPECT_TRUE(named);
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityHandBuilt, TetrahedronFailsCondition1)
{
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  TriangleMesh mesh = MakeConvex(points, { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } });
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, NormalLabels(mesh));
  EXPECT_EQ(r.numberOfCharts, 4);
  EXPECT_EQ(r.numberOfCorners, 4);
  EXPECT_LT(r.nV3, 8);
  EXPECT_FALSE(r.condition1);
  EXPECT_GE(r.validityEnergy, 1000);
  EXPECT_FALSE(r.enhancedValid);
  EXPECT_FALSE(r.traditionalValid); // every chart has only three neighbours
  EXPECT_EQ(r.chartNeighborDeficit, 4);
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityHandBuilt, CornerRegionWithFourthLabelFailsCondition3)
{
  TriangleMesh mesh = MakeBox(3, 3, 3);
  std::vector<int> labels = NormalLabels(mesh);
  const int corner = FindPoint(mesh, Vec3(3, 3, 3));
  ASSERT_GE(corner, 0);
  for (const int* t = mesh.VertexTrianglesBegin(corner); t != mesh.VertexTrianglesEnd(corner); ++t)
  {
    labels[*t] = 1; // -X: a label none of the three faces at this corner carries
  }
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labels);
  EXPECT_EQ(r.numberOfCharts, 7);
  const int region = r.charts.triangleChart[*mesh.VertexTrianglesBegin(corner)];
  EXPECT_EQ(r.chartNeighbors[region].size(), 3u);
  EXPECT_EQ(r.cornerType[corner], 0); // now inside the region
  int regionLoops = 0;
  for (const BoundaryLoop& loop : r.loops)
  {
    if (loop.chart == region)
    {
      ++regionLoops;
      EXPECT_NE(loop.residual, 0);
    }
  }
  EXPECT_EQ(regionLoops, 1);
  EXPECT_FALSE(r.condition3);
  EXPECT_FALSE(r.enhancedValid);
  EXPECT_GT(r.validityEnergy, 0);
  EXPECT_FALSE(r.traditionalValid);
  EXPECT_GE(r.chartNeighborDeficit, 1);
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityHandBuilt, FourSectorsAgreeingIsAnErrorVertex)
{
  // +X +Y -X -Y around a vertex of the flat +Z face: all consecutive cross products are +Z.
  TriangleMesh mesh = MakeBox(2, 2, 2);
  std::vector<int> labels = NormalLabels(mesh);
  const int center = FindPoint(mesh, Vec3(1, 1, 2));
  ASSERT_GE(center, 0);
  const std::vector<int> fan = OrderedFan(mesh, center);
  ASSERT_EQ(fan.size(), 6u);
  const int groups[6] = { 0, 1, 1, 2, 3, 3 };
  const int groupLabel[4] = { 0, 2, 1, 3 };
  for (int i = 0; i < 6; ++i)
  {
    labels[fan[i]] = groupLabel[groups[i]];
  }
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labels);
  EXPECT_EQ(r.cornerConnectivity[center], 4);
  EXPECT_EQ(r.cornerType[center], -1);
  EXPECT_GE(r.nErrorVertices, 1);
  EXPECT_FALSE(r.condition2);
  EXPECT_GT(r.validityEnergy, 0);
  bool named = false;
  for (const std::string& f : r.failures)
  {
    named = named || f.find("vertex " + std::to_string(center) + " is an error vertex (4 sectors") != std::string::npos;
  }
  EXPECT_TRUE(named);
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityHandBuilt, ThreeConnectedV6WithT4)
{
  // On the flat +Z face, two thin wedges +X and -X side by side at vertex v: the +Z sector
  // around them exceeds 3pi/2, the two axes are parallel: a 3-connected V6 with a T4.
  TriangleMesh mesh = MakeBox(4, 4, 4);
  std::vector<int> labels = NormalLabels(mesh);
  const int v = FindPoint(mesh, Vec3(2, 2, 4));
  ASSERT_GE(v, 0);
  const std::vector<int> fan = OrderedFan(mesh, v);
  // Two consecutive 45-degree triangles; m is their shared far vertex.
  int w = -1;
  for (size_t i = 0; i < fan.size() && w < 0; ++i)
  {
    const int a = fan[i], b = fan[(i + 1) % fan.size()];
    if (std::abs(mesh.CornerAngle(a, mesh.LocalIndex(a, v)) - 0.25 * M_PI) < 1e-9 &&
      std::abs(mesh.CornerAngle(b, mesh.LocalIndex(b, v)) - 0.25 * M_PI) < 1e-9)
    {
      w = static_cast<int>(i);
    }
  }
  ASSERT_GE(w, 0);
  const int a = fan[w], b = fan[(w + 1) % fan.size()];
  const int m = mesh.Tri(b)[(mesh.LocalIndex(b, v) + 1) % 3]; // shared edge (v, m)
  ASSERT_GE(mesh.LocalIndex(a, m), 0);
  // Narrow both wedges: move v away from m within the face.
  Vec3& p = mesh.MutablePoints()[v];
  p += 0.3 * (p - mesh.Point(m)).normalized();
  labels[a] = 0;
  labels[b] = 1;
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labels);
  EXPECT_EQ(r.cornerType[v], 6);
  EXPECT_EQ(r.cornerConnectivity[v], 3);
  EXPECT_EQ(r.nV6ByConnectivity[3], 1);
  int t4 = 0;
  for (const BoundaryLoop& loop : r.loops)
  {
    for (size_t i = 0; i < loop.vertices.size(); ++i)
    {
      if (loop.vertices[i] == v && loop.label == 4)
      {
        EXPECT_EQ(loop.cornerT[i], 4);
        ++t4;
      }
    }
  }
  EXPECT_EQ(t4, 1);
  EXPECT_EQ(r.nOppositeLabelBoundaries, 1); // the +X / -X wedges share an edge
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityHandBuilt, FiveSectorsNeedTheGeneralOption)
{
  TriangleMesh mesh = MakeBox(2, 2, 2);
  std::vector<int> labels = NormalLabels(mesh);
  const int center = FindPoint(mesh, Vec3(1, 1, 2));
  ASSERT_GE(center, 0);
  const std::vector<int> fan = OrderedFan(mesh, center);
  ASSERT_EQ(fan.size(), 6u);
  const int fanLabel[6] = { 0, 2, 0, 2, 1, 1 }; // five sectors +X +Y +X +Y -X
  for (int i = 0; i < 6; ++i)
  {
    labels[fan[i]] = fanLabel[i];
  }
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labels);
  EXPECT_EQ(r.cornerConnectivity[center], 5);
  EXPECT_EQ(r.cornerType[center], -1);
  EXPECT_FALSE(r.condition2);
  EXPECT_GT(r.validityEnergy, 0);
  polycube::testing::ExpectConsistentReport(mesh, r);

  ValidityChecker::Options options;
  options.generalValence = true;
  ValidityChecker general(options);
  const ValidityReport& g = general.Evaluate(mesh, labels);
  EXPECT_EQ(g.cornerConnectivity[center], 5);
  EXPECT_GE(g.cornerType[center], 5); // five sectors, each at least T1
  polycube::testing::ExpectConsistentReport(mesh, g);
}

TEST(ValidityHandBuilt, OutOfRangeLabelsAreReported)
{
  TriangleMesh mesh = MakeBox(2, 2, 2);
  std::vector<int> labels = NormalLabels(mesh);
  labels[0] = 7;
  labels[5] = -3;
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labels);
  EXPECT_EQ(r.nInvalidLabels, 2);
  EXPECT_FALSE(r.labelsValid);
  EXPECT_FALSE(r.enhancedValid);
  EXPECT_FALSE(r.traditionalValid);
  EXPECT_GT(r.validityEnergy, 0);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures[0].find("triangle 0 has label 7"), std::string::npos);
  polycube::testing::ExpectConsistentReport(mesh, r);

  // Too few labels: the missing ones count as invalid.
  std::vector<int> shortLabels(labels.begin() + 6, labels.end());
  const ValidityReport& s = checker.Evaluate(mesh, shortLabels);
  EXPECT_EQ(s.nInvalidLabels, 6);
  EXPECT_FALSE(s.enhancedValid);
  // All labels garbage.
  const ValidityReport& z = checker.Evaluate(mesh, std::vector<int>(mesh.NumberOfTriangles(), 42));
  EXPECT_EQ(z.nInvalidLabels, mesh.NumberOfTriangles());
  EXPECT_EQ(z.numberOfCharts, 1);
  EXPECT_EQ(z.nIsolatedSingularities, 1);
  EXPECT_FALSE(z.enhancedValid);
  // And a valid labeling afterwards is fine again.
  EXPECT_TRUE(checker.Evaluate(mesh, NormalLabels(mesh)).enhancedValid);
}

TEST(ValidityHandBuilt, SingleChartHasIsolatedSingularities)
{
  TriangleMesh mesh = MakeBox(2, 2, 2);
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, std::vector<int>(mesh.NumberOfTriangles(), 4));
  EXPECT_EQ(r.numberOfCharts, 1);
  EXPECT_TRUE(r.loops.empty());
  EXPECT_EQ(r.nIsolatedSingularities, 1);
  EXPECT_FALSE(r.condition2);
  EXPECT_GE(r.validityEnergy, 1000);
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityHandBuilt, TurningPointsWhereTheBoundaryDoublesBack)
{
  // The +Z chart of a 4x4x4 cube takes squares of the +Y face (x, z ranges) [2,3]x[3,4]: the
  // +Y/+Z boundary gets a notch but stays monotone in x (its axis): no turning point.
  TriangleMesh mesh = MakeBox(4, 4, 4);
  std::vector<int> labels = NormalLabels(mesh);
  auto take = [&](double x0, double z0) {
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const Vec3 c = mesh.TriangleCentroid(t);
      if (labels[t] == 2 && c.x() > x0 && c.x() < x0 + 1 && c.z() > z0 && c.z() < z0 + 1)
      {
        labels[t] = 4;
      }
    }
  };
  take(2, 3);
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labels);
  EXPECT_EQ(r.numberOfCharts, 6);
  EXPECT_EQ(r.numberOfCorners, 8);
  EXPECT_EQ(r.nTurningPoints, 0);
  EXPECT_TRUE(r.enhancedValid);

  // A hook: also [2,3]x[2,3] and [1,2]x[2,3]. The boundary runs in x 0 -> 2, back to 1, then
  // on to 4: it turns at (2,4,3) and again at (1,4,2).
  take(2, 2);
  take(1, 2);
  const ValidityReport& z = checker.Evaluate(mesh, labels);
  EXPECT_EQ(z.numberOfCorners, 8);
  EXPECT_EQ(z.nTurningPoints, 2);
  EXPECT_EQ(z.turningPoint[FindPoint(mesh, Vec3(2, 4, 3))], 1);
  EXPECT_EQ(z.turningPoint[FindPoint(mesh, Vec3(1, 4, 2))], 1);
  EXPECT_TRUE(z.enhancedValid); // turning points do not violate the theorem
  polycube::testing::ExpectConsistentReport(mesh, z);
}
