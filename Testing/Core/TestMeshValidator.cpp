#include "MeshValidator.h"
#include "PolycubeGenerator.h"
#include "TestMeshIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace polycube;

namespace
{
TriangleMesh Load(const std::string& name)
{
  TriangleMesh mesh;
  EXPECT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh)) << name;
  return mesh;
}

// Octahedron, outward.
TriangleMesh Octahedron(double scale = 1.0)
{
  std::vector<Vec3> p = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  for (Vec3& x : p)
  {
    x *= scale;
  }
  std::vector<Triangle> t = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
    { 3, 1, 5 }, { 0, 3, 5 } };
  return TriangleMesh(p, t);
}

bool Mentions(const ValidationReport& r, const std::string& text)
{
  return r.ErrorSummary().find(text) != std::string::npos;
}
} // namespace

TEST(MeshValidator, RealModelsAreValidWithTheirGenus)
{
  const std::pair<const char*, int> models[] = { { "fandisk.obj", 0 }, { "rocker-arm.obj", 1 }, { "spot.obj", 0 },
    { "mambo_B0.obj", 0 }, { "coarse_bracket.stl", 0 } };
  for (const auto& [name, genus] : models)
  {
    TriangleMesh mesh = Load(name);
    ValidationReport r = MeshValidator().CheckAndOrient(mesh);
    EXPECT_TRUE(r.IsValid()) << name << ": " << r.ErrorSummary();
    EXPECT_EQ(r.genus, genus) << name;
    EXPECT_GT(mesh.SignedVolume(), 0) << name;
  }
}

TEST(MeshValidator, SharedDefectiveModels)
{
  {
    ValidationReport r = MeshValidator().Check(Load("bad/woody_open.obj"));
    EXPECT_EQ(r.boundaryEdges, 119);
    EXPECT_TRUE(Mentions(r, "open surface: 119 boundary edges")) << r.ErrorSummary();
  }
  {
    ValidationReport r = MeshValidator().Check(Load("bad/suzanne_nonmanifold_open.obj"));
    EXPECT_EQ(r.boundaryEdges, 42);
    EXPECT_EQ(r.nonManifoldEdges, 1);
    EXPECT_EQ(r.components, 3);
    EXPECT_TRUE(Mentions(r, "1 non-manifold edge")) << r.ErrorSummary();
    EXPECT_TRUE(Mentions(r, "3 connected components")) << r.ErrorSummary();
  }
  {
    ValidationReport r = MeshValidator().Check(Load("bad/cow_pinched_vertex.obj"));
    EXPECT_EQ(r.boundaryEdges, 0);
    EXPECT_EQ(r.nonManifoldVertices, 1);
    EXPECT_TRUE(Mentions(r, "1 non-manifold (pinched) vertex")) << r.ErrorSummary();
  }
}

TEST(MeshValidator, EmptyAndBadIndices)
{
  EXPECT_TRUE(Mentions(MeshValidator().Check(TriangleMesh()), "empty mesh"));
  TriangleMesh bad({ { 0, 0, 0 } }, { { 0, 1, 2 } });
  ValidationReport r = MeshValidator().Check(bad);
  EXPECT_EQ(r.invalidIndices, 2);
  EXPECT_FALSE(r.IsValid());
}

TEST(MeshValidator, NonFiniteDegenerateDuplicate)
{
  {
    TriangleMesh mesh = Octahedron();
    std::vector<Vec3> p = mesh.Points();
    p[4].x() = std::numeric_limits<double>::quiet_NaN();
    p[5].y() = std::numeric_limits<double>::infinity();
    ValidationReport r = MeshValidator().Check(TriangleMesh(p, mesh.Triangles()));
    EXPECT_EQ(r.nonFinitePoints, 2);
    EXPECT_TRUE(Mentions(r, "2 points have a NaN or infinite coordinate"));
  }
  {
    TriangleMesh mesh = Octahedron();
    std::vector<Vec3> p = mesh.Points();
    p[4] = Vec3(0.5, 0.5, 0); // triangle (0,2,4) collapses onto a segment
    ValidationReport r = MeshValidator().Check(TriangleMesh(p, mesh.Triangles()));
    EXPECT_GE(r.degenerateTriangles, 1);
    EXPECT_TRUE(Mentions(r, "degenerate triangle"));
  }
  {
    TriangleMesh mesh = Octahedron();
    std::vector<Triangle> t = mesh.Triangles();
    t.push_back(t[0]);
    ValidationReport r = MeshValidator().Check(TriangleMesh(mesh.Points(), t));
    EXPECT_EQ(r.duplicateTriangles, 1);
    EXPECT_TRUE(Mentions(r, "1 duplicate triangle"));
  }
}

TEST(MeshValidator, ScaleFree)
{
  for (double scale : { 1e-12, 1.0, 1e12 })
  {
    TriangleMesh mesh = Octahedron(scale);
    ValidationReport r = MeshValidator().CheckAndOrient(mesh);
    EXPECT_TRUE(r.IsValid()) << scale << ": " << r.ErrorSummary();
    EXPECT_EQ(r.genus, 0);
  }
}

TEST(MeshValidator, InwardSurfaceIsFlippedWithWarning)
{
  TriangleMesh mesh = Octahedron();
  mesh.FlipOrientation();
  EXPECT_FALSE(MeshValidator().Check(mesh).IsValid());
  ValidationReport r = MeshValidator().CheckAndOrient(mesh);
  EXPECT_TRUE(r.IsValid());
  EXPECT_TRUE(r.flippedInward);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_GT(mesh.SignedVolume(), 0);
}

TEST(MeshValidator, InconsistentOrientationIsRepaired)
{
  TriangleMesh mesh = Octahedron();
  std::vector<Triangle> t = mesh.Triangles();
  std::swap(t[3][1], t[3][2]);
  std::swap(t[6][1], t[6][2]);
  TriangleMesh broken(mesh.Points(), t);
  ValidationReport check = MeshValidator().Check(broken);
  EXPECT_EQ(check.inconsistentEdges, 6);
  EXPECT_FALSE(check.IsValid());
  ValidationReport r = MeshValidator().CheckAndOrient(broken);
  EXPECT_TRUE(r.IsValid()) << r.ErrorSummary();
  EXPECT_TRUE(r.reorientedConsistently);
  EXPECT_NEAR(broken.SignedVolume(), Octahedron().SignedVolume(), 1e-12);
  EXPECT_EQ(MeshValidator().Check(broken).inconsistentEdges, 0);
}

TEST(MeshValidator, TwoComponents)
{
  TriangleMesh a = Octahedron();
  std::vector<Vec3> p = a.Points();
  std::vector<Triangle> t = a.Triangles();
  for (const Vec3& x : a.Points())
  {
    p.push_back(x + Vec3(5, 0, 0));
  }
  for (const Triangle& tri : a.Triangles())
  {
    t.push_back({ tri[0] + 6, tri[1] + 6, tri[2] + 6 });
  }
  ValidationReport r = MeshValidator().Check(TriangleMesh(p, t));
  EXPECT_EQ(r.components, 2);
  EXPECT_TRUE(Mentions(r, "2 connected components"));
}

TEST(MeshValidator, CheckLeavesInputUntouched)
{
  TriangleMesh mesh = Octahedron();
  mesh.FlipOrientation();
  const std::vector<Triangle> before = mesh.Triangles();
  MeshValidator().Check(mesh);
  EXPECT_EQ(mesh.Triangles(), before);
}

TEST(MeshValidator, SplitSeamIsExplained)
{
  // Two triangles of the octahedron use a copy of the apex: the surface opens along a seam.
  TriangleMesh mesh = Octahedron();
  std::vector<Vec3> p = mesh.Points();
  p.push_back(p[4]);
  std::vector<Triangle> t = mesh.Triangles();
  t[0][2] = 6;
  t[1][2] = 6;
  ValidationReport r = MeshValidator().Check(TriangleMesh(p, t));
  EXPECT_EQ(r.boundaryEdges, 4);
  EXPECT_EQ(r.coincidentPoints, 1);
  EXPECT_TRUE(Mentions(r, "1 point coincides with another: merge coincident points")) << r.ErrorSummary();
}

namespace
{
// A 3x3x3 block with the middle voxel's cube as a cavity: two shells, the inner one given with
// the orientation `innerOutward` (true: facing out of the small cube, i.e. into the solid).
TriangleMesh BlockWithCavity(bool innerOutward, const Vec3& innerOffset = Vec3(0, 0, 0))
{
  polycube::testing::ExactPolycube outer, inner;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(3), 1, outer));
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube({ { 1, 1, 1 } }, 1, inner));
  return polycube::testing::CombineShells(outer.mesh, inner.mesh, innerOutward, innerOffset);
}

double ComponentVolume(const TriangleMesh& mesh, int firstTriangle, int lastTriangle)
{
  double volume = 0.0;
  for (int t = firstTriangle; t < lastTriangle; ++t)
  {
    const Triangle& tri = mesh.Tri(t);
    volume += mesh.Point(tri[0]).dot(mesh.Point(tri[1]).cross(mesh.Point(tri[2]))) / 6.0;
  }
  return volume;
}
} // namespace

// A solid with a cavity is one solid: its two shells pass, the outer one faces out, the
// cavity's faces into the cavity (away from the solid), whichever way it was given.
TEST(MeshValidator, SolidWithCavityIsOneSolid)
{
  for (bool innerOutward : { true, false })
  {
    TriangleMesh mesh = BlockWithCavity(innerOutward);
    const int outerTriangles = 54 * 2;
    const ValidationReport r = MeshValidator().CheckAndOrient(mesh);
    EXPECT_TRUE(r.IsValid()) << r.ErrorSummary();
    EXPECT_EQ(r.components, 2);
    EXPECT_EQ(r.cavities, 1);
    EXPECT_EQ(r.genus, 0);
    EXPECT_GT(ComponentVolume(mesh, 0, outerTriangles), 0.0);
    EXPECT_LT(ComponentVolume(mesh, outerTriangles, mesh.NumberOfTriangles()), 0.0);
    EXPECT_NEAR(mesh.SignedVolume(), 27.0 - 1.0, 1e-9);
    EXPECT_EQ(r.flippedInward, innerOutward) << "only a cavity facing into the solid is turned around";
  }
  // Without repair, a cavity facing into the solid is an error that says so.
  const ValidationReport unrepaired = MeshValidator().Check(BlockWithCavity(true));
  EXPECT_TRUE(Mentions(unrepaired, "a cavity's shell faces into the solid")) << unrepaired.ErrorSummary();
}

// Shells side by side are separate solids: still an error.
TEST(MeshValidator, SeparateSolidsAreRejected)
{
  TriangleMesh mesh = BlockWithCavity(false, Vec3(5, 0, 0)); // the small cube outside the block
  const ValidationReport r = MeshValidator().CheckAndOrient(mesh);
  EXPECT_FALSE(r.IsValid());
  EXPECT_TRUE(Mentions(r, "2 connected components (expected 1)")) << r.ErrorSummary();
}

TEST(MeshValidator, TouchingShellsAreRejected)
{
  // A small tetrahedron on the edge x of a long one, half outside it (found by fuzzing): the
  // shells touch, so they bound neither one solid nor two separate ones.
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 9, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 3, 0, 0 }, { 4, 0, 0 },
    { 3, 1, 0 }, { 3, 0, 1 } };
  const std::vector<Triangle> triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 }, { 4, 6, 5 },
    { 4, 5, 7 }, { 4, 7, 6 }, { 5, 6, 7 } };
  TriangleMesh mesh(points, triangles);
  const ValidationReport r = MeshValidator().CheckAndOrient(mesh);
  EXPECT_FALSE(r.IsValid());
  EXPECT_TRUE(Mentions(r, "2 connected components (expected 1) that touch or cross each other")) << r.ErrorSummary();
}
