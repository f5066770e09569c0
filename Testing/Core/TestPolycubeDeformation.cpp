#include "DeformationTestShapes.h"

#include "Charts.h"
#include "Labels.h"
#include "PolycubeDeformation.h"
#include "Tetrahedralizer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>

using namespace polycube;
using polycube::testshapes::LabeledSurface;

namespace
{
TetMesh Tetrahedralize(const TriangleMesh& surface, double edgeFactor = 1.0)
{
  Tetrahedralizer tetrahedralizer;
  tetrahedralizer.SetEdgeLengthFactor(edgeFactor);
  TetMesh tets;
  EXPECT_TRUE(tetrahedralizer.Tetrahedralize(surface, tets)) << tetrahedralizer.GetMessage();
  return tets;
}

// Least-squares similarity fit u ~ s p + t, returns the max residual.
double SimilarityResidual(const std::vector<Vec3>& from, const std::vector<Vec3>& to, double& scale, Vec3& shift)
{
  Vec3 cf = Vec3::Zero(), ct = Vec3::Zero();
  for (size_t i = 0; i < from.size(); ++i)
  {
    cf += from[i];
    ct += to[i];
  }
  cf /= double(from.size());
  ct /= double(from.size());
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < from.size(); ++i)
  {
    num += (from[i] - cf).dot(to[i] - ct);
    den += (from[i] - cf).squaredNorm();
  }
  scale = num / den;
  shift = ct - scale * cf;
  double residual = 0.0;
  for (size_t i = 0; i < from.size(); ++i)
  {
    residual = std::max(residual, (scale * from[i] + shift - to[i]).norm());
  }
  return residual;
}

// Independent check of a polycube map: every chart's vertices share their axis coordinate,
// every tet keeps a positive volume.
void CheckMap(const LabeledSurface& shape, const TetMesh& tets, const PolycubeMapResult& r)
{
  ASSERT_EQ(r.points.size(), tets.points.size());
  const double diagonal = shape.mesh.BoundingBoxDiagonal();
  const ChartSet charts = ComputeCharts(shape.mesh, shape.labels);
  double spread = 0.0;
  for (int c = 0; c < charts.NumberOfCharts(); ++c)
  {
    const int axis = LabelAxis(charts.chartLabel[c]);
    double lo = 1e300, hi = -1e300;
    for (int t = 0; t < shape.mesh.NumberOfTriangles(); ++t)
    {
      if (charts.triangleChart[t] != c) continue;
      for (int v : shape.mesh.Tri(t))
      {
        lo = std::min(lo, r.points[v][axis]);
        hi = std::max(hi, r.points[v][axis]);
      }
    }
    spread = std::max(spread, hi - lo);
  }
  EXPECT_LT(spread, 1e-9 * diagonal);
  int negative = 0;
  for (const Tet& t : tets.tets)
  {
    negative += TetMesh::SignedVolume(r.points, t) <= 0.0 ? 1 : 0;
  }
  EXPECT_EQ(negative, 0);
  EXPECT_EQ(r.invertedTets, negative);
  // Outward polycube normals agree with the labels.
  int against = 0;
  for (int t = 0; t < shape.mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& f = shape.mesh.Tri(t);
    const Vec3 n = (r.points[f[1]] - r.points[f[0]]).cross(r.points[f[2]] - r.points[f[0]]);
    against += n.dot(LabelDirection(shape.labels[t])) <= 0.0 ? 1 : 0;
  }
  EXPECT_EQ(against, 0);
}
} // namespace

TEST(Tetrahedralizer, CubeVolumeBoundaryAndPoints)
{
  LabeledSurface cube = testshapes::VoxelSurface(testshapes::CubeVoxels(), 6);
  ASSERT_EQ(cube.mesh.NumberOfTriangles(), 6 * 6 * 6 * 2);
  Tetrahedralizer tetrahedralizer;
  TetMesh tets;
  ASSERT_TRUE(tetrahedralizer.Tetrahedralize(cube.mesh, tets)) << tetrahedralizer.GetMessage();
  EXPECT_GT(tets.NumberOfPoints(), cube.mesh.NumberOfPoints()); // interior points were added
  EXPECT_GT(tets.NumberOfTets(), 500);
  for (int v = 0; v < cube.mesh.NumberOfPoints(); ++v)
  {
    ASSERT_EQ(tets.points[v], cube.mesh.Point(v));
  }
  double volume = 0.0;
  for (int t = 0; t < tets.NumberOfTets(); ++t)
  {
    const double v = tets.TetVolume(t);
    ASSERT_GT(v, 0.0);
    volume += v;
  }
  EXPECT_NEAR(volume, 1.0, 1e-9);
  // Faces used by one tet, counted independently, are exactly the input triangles.
  std::map<std::array<int, 3>, int> uses;
  for (const Tet& t : tets.tets)
  {
    const int f[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
    for (const auto& c : f)
    {
      std::array<int, 3> key = { t[c[0]], t[c[1]], t[c[2]] };
      std::sort(key.begin(), key.end());
      ++uses[key];
    }
  }
  std::map<std::array<int, 3>, int> boundary;
  for (const auto& [key, n] : uses)
  {
    ASSERT_LE(n, 2);
    if (n == 1) boundary[key] = -1;
  }
  ASSERT_EQ(boundary.size(), size_t(cube.mesh.NumberOfTriangles()));
  ASSERT_EQ(tets.boundaryFaces.size(), boundary.size());
  for (size_t i = 0; i < tets.boundaryFaces.size(); ++i)
  {
    const int t = tets.boundaryFaceTriangle[i];
    std::array<int, 3> key = cube.mesh.Tri(t);
    EXPECT_EQ(tets.boundaryFaces[i], key);
    std::sort(key.begin(), key.end());
    ASSERT_TRUE(boundary.count(key));
    EXPECT_EQ(boundary[key], -1); // each boundary face claimed once
    boundary[key] = t;
    // The owning tet contains the face.
    const Tet& owner = tets.tets[tets.boundaryFaceTet[i]];
    for (int v : key)
    {
      EXPECT_NE(std::find(owner.begin(), owner.end(), v), owner.end());
    }
  }
}

TEST(Tetrahedralizer, FinerVolumeGivesMoreTets)
{
  LabeledSurface cube = testshapes::VoxelSurface(testshapes::CubeVoxels(), 4);
  Tetrahedralizer coarse, fine;
  fine.SetMaxVolume(1e-4);
  TetMesh a, b;
  ASSERT_TRUE(coarse.Tetrahedralize(cube.mesh, a));
  ASSERT_TRUE(fine.Tetrahedralize(cube.mesh, b));
  EXPECT_GT(b.NumberOfTets(), 5000); // 1 / 1e-4 volume bound
  EXPECT_GT(b.NumberOfTets(), 2 * a.NumberOfTets());
  EXPECT_NEAR(b.TotalVolume(), 1.0, 1e-9);
}

TEST(Tetrahedralizer, RejectsBadInput)
{
  Tetrahedralizer tetrahedralizer;
  TetMesh tets;
  // Open surface: a cube without one triangle.
  LabeledSurface cube = testshapes::VoxelSurface(testshapes::CubeVoxels(), 2);
  std::vector<Triangle> open = cube.mesh.Triangles();
  open.pop_back();
  TriangleMesh openMesh(cube.mesh.Points(), open);
  openMesh.BuildAdjacency();
  EXPECT_FALSE(tetrahedralizer.Tetrahedralize(openMesh, tets));
  EXPECT_NE(tetrahedralizer.GetMessage().find("manifold"), std::string::npos) << tetrahedralizer.GetMessage();
  EXPECT_EQ(tets.NumberOfTets(), 0);
  // Inward surface.
  TriangleMesh inward = cube.mesh;
  inward.FlipOrientation();
  EXPECT_FALSE(tetrahedralizer.Tetrahedralize(inward, tets));
  EXPECT_FALSE(tetrahedralizer.GetMessage().empty());
  // Self-intersecting: two overlapping cubes in one closed (but not embedded) surface.
  std::vector<Vec3> points = cube.mesh.Points();
  std::vector<Triangle> tris = cube.mesh.Triangles();
  const int offset = static_cast<int>(points.size());
  for (const Vec3& p : cube.mesh.Points())
  {
    points.push_back(p + Vec3(0.37, 0.29, 0.41));
  }
  for (const Triangle& t : cube.mesh.Triangles())
  {
    tris.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  TriangleMesh crossing(points, tris);
  crossing.BuildAdjacency();
  EXPECT_FALSE(tetrahedralizer.Tetrahedralize(crossing, tets));
  EXPECT_NE(tetrahedralizer.GetMessage().find("intersects itself"), std::string::npos) << tetrahedralizer.GetMessage();
}
