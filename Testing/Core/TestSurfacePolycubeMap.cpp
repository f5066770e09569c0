#include "PolycubeGenerator.h"
#include "SurfacePolycubeMap.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;

namespace
{
polycube::testing::ExactPolycube MakeShape(const std::vector<polycube::testing::Voxel>& voxels, int subdivisions)
{
  polycube::testing::ExactPolycube shape;
  std::string reason;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, subdivisions, shape, &reason)) << reason;
  return shape;
}
} // namespace

TEST(SurfacePolycubeMap, SingularValueDistortionIsZeroOnlyForIsometries)
{
  EXPECT_DOUBLE_EQ(SurfacePolycubeMap::SingularValueDistortion(1, 1), 0.0);
  // s = (2, 1): conformal 2 + 1/2 - 2 = 0.5, area 2 + 1/2 - 2 = 0.5.
  EXPECT_NEAR(SurfacePolycubeMap::SingularValueDistortion(2, 1), 1.0, 1e-15);
  // Uniform scale 2: conformal 0, area 4 + 1/4 - 2.
  EXPECT_NEAR(SurfacePolycubeMap::SingularValueDistortion(2, 2), 2.25, 1e-15);
}

TEST(SurfacePolycubeMap, ExactPolycubeMapsByATranslation)
{
  using namespace polycube::testing::shapes;
  for (const auto& voxels : { Cube(2), LShape(), Staircase(), Ring(), CubeWithTunnel(), FourConnectedV6() })
  {
    const polycube::testing::ExactPolycube shape = MakeShape(voxels, 2);
    SurfacePolycubeMap map;
    ASSERT_TRUE(map.Compute(shape.mesh, shape.labels));
    EXPECT_LE(map.GetDistortion(), 1e-9);
    EXPECT_EQ(map.GetNumberOfFlippedTriangles(), 0);
    const Vec3 shift = map.GetPositions()[0] - shape.mesh.Point(0);
    double worst = 0.0;
    for (int v = 0; v < shape.mesh.NumberOfPoints(); ++v)
    {
      worst = std::max(worst, (map.GetPositions()[v] - shape.mesh.Point(v) - shift).norm());
    }
    EXPECT_LE(worst, 1e-9);
  }
}

// One map object reused on several meshes (it keeps an elimination order per mesh) gives what a
// fresh one gives.
TEST(SurfacePolycubeMap, ReusedMapMatchesAFreshOne)
{
  using namespace polycube::testing::shapes;
  polycube::testing::ExactPolycube a = MakeShape(Staircase(), 3);
  polycube::testing::ExactPolycube b = MakeShape(LShape(), 3);
  polycube::testing::DisplaceSmoothly(a.mesh, 0.08, 5);
  polycube::testing::DisplaceSmoothly(b.mesh, 0.08, 5);
  SurfacePolycubeMap reused;
  for (const polycube::testing::ExactPolycube* shape : { &a, &b, &a })
  {
    SurfacePolycubeMap fresh;
    ASSERT_TRUE(reused.Compute(shape->mesh, shape->labels));
    ASSERT_TRUE(fresh.Compute(shape->mesh, shape->labels));
    EXPECT_GT(fresh.GetDistortion(), 1e-4);
    EXPECT_NEAR(reused.GetDistortion(), fresh.GetDistortion(), 1e-12);
  }
}

TEST(SurfacePolycubeMap, DisplacedPolycubeHasSmallPositiveDistortion)
{
  polycube::testing::ExactPolycube shape = MakeShape(polycube::testing::shapes::Staircase(), 3);
  polycube::testing::DisplaceSmoothly(shape.mesh, 0.08, 5);
  SurfacePolycubeMap map;
  ASSERT_TRUE(map.Compute(shape.mesh, shape.labels));
  EXPECT_GT(map.GetDistortion(), 1e-4);
  EXPECT_LT(map.GetDistortion(), 0.2);
  EXPECT_EQ(map.GetNumberOfFlippedTriangles(), 0);
  // Every vertex of a chart lies on one plane of the chart's axis.
  const std::vector<Vec3>& q = map.GetPositions();
  for (int t = 0; t < shape.mesh.NumberOfTriangles(); ++t)
  {
    const int axis = shape.labels[t] / 2;
    const Triangle& tri = shape.mesh.Tri(t);
    EXPECT_NEAR(q[tri[0]][axis], q[tri[1]][axis], 1e-9);
    EXPECT_NEAR(q[tri[0]][axis], q[tri[2]][axis], 1e-9);
  }
}

TEST(SurfacePolycubeMap, CollapsingLabelingFlipsTriangles)
{
  // All triangles +X: every vertex on one x-plane, the +-Y and +-Z faces collapse to lines and
  // the -X face is mirrored.
  polycube::testing::ExactPolycube shape = MakeShape(polycube::testing::shapes::Cube(1), 2);
  std::vector<int> labels(shape.mesh.NumberOfTriangles(), 0);
  SurfacePolycubeMap map;
  ASSERT_TRUE(map.Compute(shape.mesh, labels));
  EXPECT_GE(map.GetNumberOfFlippedTriangles(), shape.mesh.NumberOfTriangles() / 2);
  EXPECT_GT(map.GetDistortion(), 1.0);
  std::vector<int> bad(shape.mesh.NumberOfTriangles(), 7);
  EXPECT_FALSE(map.Compute(shape.mesh, bad));
}
