// SurfaceIsCertainlySimple: it must never clear a surface that intersects itself (constructed
// crossings, a vertex pushed through a face, coplanar folds of vertex- and edge-sharing
// triangles) and should clear the simple surfaces the pipeline meets (exact polycubes, their
// smooth displacements, the bundled models), so that Tetrahedralizer can skip TetGen's slow
// exact detection pass.
#include "MeshValidator.h"
#include "PolycubeGenerator.h"
#include "SurfaceSelfIntersection.h"
#include "TestMeshIO.h"
#include "Tetrahedralizer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace polycube
{
namespace
{
double Tolerance(const TriangleMesh& mesh) { return 1e-9 * mesh.BoundingBoxDiagonal(); }

testing::ExactPolycube Box(int subdivisions)
{
  testing::ExactPolycube shape;
  EXPECT_TRUE(testing::MakeVoxelPolycube(testing::shapes::Cube(1), subdivisions, shape));
  return shape;
}

TEST(SurfaceSelfIntersection, ClearsExactAndDisplacedPolycubes)
{
  using namespace polycube::testing::shapes;
  for (const auto& voxels : { Cube(2), LShape(), Plus(), Staircase(), Ring(), DoubleRing(), CubeWithTunnel(),
         SixConnectedV6(), FourConnectedV6() })
  {
    for (int subdivisions = 1; subdivisions <= 3; ++subdivisions)
    {
      testing::ExactPolycube shape;
      ASSERT_TRUE(testing::MakeVoxelPolycube(voxels, subdivisions, shape));
      EXPECT_TRUE(SurfaceIsCertainlySimple(shape.mesh, Tolerance(shape.mesh)));
      testing::DisplaceSmoothly(shape.mesh, 0.05, 7);
      EXPECT_TRUE(SurfaceIsCertainlySimple(shape.mesh, Tolerance(shape.mesh)));
    }
  }
}

TEST(SurfaceSelfIntersection, ClearsTheBundledModels)
{
  for (const std::string name : { "fandisk.obj", "spot.obj", "rocker-arm.obj", "mambo_B0.obj", "coarse_bracket.stl" })
  {
    TriangleMesh mesh;
    ASSERT_TRUE(testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh));
    ASSERT_TRUE(MeshValidator().CheckAndOrient(mesh).IsValid());
    EXPECT_TRUE(SurfaceIsCertainlySimple(mesh, Tolerance(mesh))) << name;
  }
}

TEST(SurfaceSelfIntersection, RejectsTwoOverlappingBoxes)
{
  const testing::ExactPolycube box = Box(3);
  std::vector<Vec3> points = box.mesh.Points();
  std::vector<Triangle> triangles = box.mesh.Triangles();
  const int offset = static_cast<int>(points.size());
  for (const Vec3& p : box.mesh.Points())
  {
    points.push_back(p + Vec3(0.37, 0.29, 0.41));
  }
  for (const Triangle& t : box.mesh.Triangles())
  {
    triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  const TriangleMesh crossing(points, triangles);
  EXPECT_FALSE(SurfaceIsCertainlySimple(crossing, Tolerance(crossing)));
  // Apart, the two boxes are two simple components: cleared.
  for (int v = offset; v < static_cast<int>(points.size()); ++v)
  {
    points[v] += Vec3(2.0, 0.0, 0.0);
  }
  EXPECT_TRUE(SurfaceIsCertainlySimple(TriangleMesh(points, triangles), Tolerance(crossing)));
}

// Every grid vertex of a face pushed through the opposite face, and (a touching case) exactly
// onto it, one at a time.
TEST(SurfaceSelfIntersection, RejectsAVertexPushedThroughTheBox)
{
  const testing::ExactPolycube box = Box(4);
  int tested = 0;
  for (int v = 0; v < box.mesh.NumberOfPoints(); ++v)
  {
    const Vec3 p = box.mesh.Point(v);
    const bool interiorOfTop = p.z() == 1.0 && p.x() > 0.0 && p.x() < 1.0 && p.y() > 0.0 && p.y() < 1.0;
    if (!interiorOfTop)
    {
      continue;
    }
    for (double z : { -0.3, 0.0 })
    {
      TriangleMesh moved = box.mesh;
      moved.MutablePoints()[v] = Vec3(p.x(), p.y(), z);
      EXPECT_FALSE(SurfaceIsCertainlySimple(moved, Tolerance(box.mesh))) << "vertex " << v << " to z = " << z;
    }
    ++tested;
  }
  EXPECT_EQ(tested, 9);
}

// A top-face vertex slid within the face past its neighbours: its fan folds over in the plane,
// so triangles sharing an edge or a vertex overlap without any edge crossing another triangle's
// interior transversally.
TEST(SurfaceSelfIntersection, RejectsCoplanarFolds)
{
  const testing::ExactPolycube box = Box(4);
  int tested = 0;
  for (int v = 0; v < box.mesh.NumberOfPoints(); ++v)
  {
    const Vec3 p = box.mesh.Point(v);
    if (!(p.z() == 1.0 && p.x() > 0.3 && p.x() < 0.7 && p.y() > 0.3 && p.y() < 0.7))
    {
      continue;
    }
    for (const Vec3& shift : { Vec3(0.4, 0.0, 0.0), Vec3(0.0, -0.4, 0.0), Vec3(0.3, 0.3, 0.0) })
    {
      TriangleMesh moved = box.mesh;
      moved.MutablePoints()[v] = p + shift;
      EXPECT_FALSE(SurfaceIsCertainlySimple(moved, Tolerance(box.mesh))) << "vertex " << v;
    }
    ++tested;
  }
  EXPECT_EQ(tested, 1);
  // A small slide keeps the fan unfolded: cleared.
  for (int v = 0; v < box.mesh.NumberOfPoints(); ++v)
  {
    const Vec3 p = box.mesh.Point(v);
    if (p.z() == 1.0 && p.x() > 0.3 && p.x() < 0.7 && p.y() > 0.3 && p.y() < 0.7)
    {
      TriangleMesh moved = box.mesh;
      moved.MutablePoints()[v] = p + Vec3(0.05, 0.03, 0.0);
      EXPECT_TRUE(SurfaceIsCertainlySimple(moved, Tolerance(box.mesh)));
    }
  }
}

// The Tetrahedralizer still rejects a self-intersecting surface (the screen sends it to TetGen's
// exact pass) and meshes a simple one.
TEST(SurfaceSelfIntersection, TetrahedralizerStillRejectsCrossings)
{
  const testing::ExactPolycube box = Box(3);
  TriangleMesh moved = box.mesh;
  for (int v = 0; v < moved.NumberOfPoints(); ++v)
  {
    const Vec3 p = moved.Point(v);
    if (p.z() == 1.0 && p.x() > 0.0 && p.x() < 1.0 && p.y() > 0.0 && p.y() < 1.0)
    {
      moved.MutablePoints()[v] = Vec3(p.x(), p.y(), -0.3);
      break;
    }
  }
  moved.BuildAdjacency();
  Tetrahedralizer tetrahedralizer;
  TetMesh tets;
  EXPECT_FALSE(tetrahedralizer.Tetrahedralize(moved, tets));
  EXPECT_NE(tetrahedralizer.GetMessage().find("intersects itself"), std::string::npos) << tetrahedralizer.GetMessage();
  TriangleMesh simple = box.mesh;
  EXPECT_TRUE(tetrahedralizer.Tetrahedralize(simple, tets)) << tetrahedralizer.GetMessage();
}
} // namespace
} // namespace polycube
