#include "DeformationTestShapes.h"
#include "PolycubeGenerator.h"

#include "Charts.h"
#include "Labels.h"
#include "PolycubeDeformation.h"
#include "Tetrahedralizer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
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
void CheckMap(const LabeledSurface& shape, const TetMesh& input, const PolycubeMapResult& r)
{
  const TetMesh& tets = r.mesh;
  ASSERT_EQ(r.points.size(), tets.points.size());
  ASSERT_GE(tets.NumberOfTets(), input.NumberOfTets());
  for (int v = 0; v < input.NumberOfPoints(); ++v)
  {
    ASSERT_EQ(tets.points[v], input.points[v]);
  }
  EXPECT_NEAR(tets.TotalVolume(), input.TotalVolume(), 1e-9 * input.TotalVolume());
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

// A fine surface (unit cube, 24 x 24 squares per face) with a small edge factor: without the
// lower bound the interior is as fine as the surface; with 0.2 of the diagonal it is graded, so
// far fewer tets, and the boundary stays the input triangulation either way.
TEST(Tetrahedralizer, MinimumEdgeFractionKeepsTheInteriorCoarse)
{
  LabeledSurface cube = testshapes::VoxelSurface(testshapes::CubeVoxels(), 24);
  Tetrahedralizer uniform, graded;
  uniform.SetEdgeLengthFactor(1.0);
  graded.SetEdgeLengthFactor(1.0);
  graded.SetMinimumEdgeFraction(0.2);
  EXPECT_EQ(graded.GetMinimumEdgeFraction(), 0.2);
  TetMesh a, b;
  ASSERT_TRUE(uniform.Tetrahedralize(cube.mesh, a)) << uniform.GetMessage();
  ASSERT_TRUE(graded.Tetrahedralize(cube.mesh, b)) << graded.GetMessage();
  EXPECT_LT(2 * b.NumberOfTets(), a.NumberOfTets()) << b.NumberOfTets() << " vs " << a.NumberOfTets();
  EXPECT_EQ(b.boundaryFaces.size(), cube.mesh.Triangles().size());
  EXPECT_NEAR(b.TotalVolume(), 1.0, 1e-9);
  // The fraction only raises the size: on a coarse surface it changes nothing.
  LabeledSurface coarse = testshapes::VoxelSurface(testshapes::CubeVoxels(), 2);
  TetMesh c, d;
  Tetrahedralizer plain, bounded;
  bounded.SetMinimumEdgeFraction(0.02);
  ASSERT_TRUE(plain.Tetrahedralize(coarse.mesh, c));
  ASSERT_TRUE(bounded.Tetrahedralize(coarse.mesh, d));
  EXPECT_EQ(plain.GetSwitches(), bounded.GetSwitches());
  EXPECT_EQ(c.NumberOfTets(), d.NumberOfTets());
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

namespace
{
// Exact polycube labeled by its normals: the map must be the identity up to a similarity.
void CheckSimilarity(const LabeledSurface& shape, int directSolverLimit = 8000)
{
  const TetMesh tets = Tetrahedralize(shape.mesh);
  PolycubeDeformation deformation;
  deformation.SetDirectSolverLimit(directSolverLimit);
  PolycubeMapResult r;
  ASSERT_TRUE(deformation.Map(shape.mesh, shape.labels, tets, r)) << r.message;
  CheckMap(shape, tets, r);
  double scale = 0.0;
  Vec3 shift;
  const double diagonal = shape.mesh.BoundingBoxDiagonal();
  EXPECT_LT(SimilarityResidual(r.mesh.points, r.points, scale, shift), 1e-6 * diagonal);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(r.maxConformal - 1.0, 1e-6);
  EXPECT_LT(r.maxStretch - 1.0, 1e-6);
  EXPECT_LT(r.maxDeterminant / r.minDeterminant - 1.0, 1e-6);
  EXPECT_EQ(r.invertedTets, 0);
  EXPECT_LT(r.planarityError, 1e-12);
  // Every chart plane is the input's plane under the same similarity.
  for (int c = 0; c < r.charts.NumberOfCharts(); ++c)
  {
    int t = 0;
    while (r.charts.triangleChart[t] != c) ++t;
    const int axis = LabelAxis(r.charts.chartLabel[c]);
    const double input = shape.mesh.Point(shape.mesh.Tri(t)[0])[axis];
    EXPECT_NEAR(r.chartPlane[c], scale * input + shift[axis], 1e-6 * diagonal);
  }
}

// Deformed shape: must come out valid and planar; returns the result for extra checks.
PolycubeMapResult MapDeformed(const LabeledSurface& shape, const TetMesh& tets)
{
  PolycubeDeformation deformation;
  PolycubeMapResult r;
  EXPECT_TRUE(deformation.Map(shape.mesh, shape.labels, tets, r)) << r.message;
  CheckMap(shape, tets, r);
  EXPECT_LT(r.planarityError, 1e-9);
  EXPECT_EQ(r.invertedTets, 0);
  EXPECT_EQ(r.flippedBoundaryTriangles, 0);
  std::cout << "  " << tets.NumberOfTets() << " tets: stretch mean " << r.meanStretch << " max " << r.maxStretch
            << ", conformal mean " << r.meanConformal << " max " << r.maxConformal << ", min det " << r.minDeterminant
            << ", ARAP " << r.arapIterations << ", untangle " << r.untangleIterations << "/" << r.lbfgsIterations
            << ", " << r.seconds << " s" << std::endl;
  return r;
}
} // namespace

TEST(PolycubeDeformation, ExactCubeIsSimilarity)
{
  CheckSimilarity(testshapes::VoxelSurface(testshapes::CubeVoxels(), 5));
}

TEST(PolycubeDeformation, ExactLShapeIsSimilarity)
{
  CheckSimilarity(testshapes::VoxelSurface(testshapes::LVoxels(), 4));
}

TEST(PolycubeDeformation, ExactLShapeIsSimilarityWithIterativeSolver)
{
  CheckSimilarity(testshapes::VoxelSurface(testshapes::LVoxels(), 4), 0);
}

TEST(PolycubeDeformation, MinDeterminantTargetTriggersRefinement)
{
  LabeledSurface shape = testshapes::VoxelSurface(testshapes::CubeVoxels(), 6);
  for (Vec3& p : shape.mesh.MutablePoints()) p *= 2.0;
  testshapes::Displace(shape.mesh, 1.0);
  const TetMesh tets = Tetrahedralize(shape.mesh);
  PolycubeDeformation plain, refined;
  PolycubeMapResult a, b;
  ASSERT_TRUE(plain.Map(shape.mesh, shape.labels, tets, a)) << a.message;
  EXPECT_EQ(a.untangleIterations, 0);
  refined.SetMinDeterminantTarget(2.0 * a.minDeterminant);
  ASSERT_TRUE(refined.Map(shape.mesh, shape.labels, tets, b)) << b.message;
  EXPECT_GT(b.untangleIterations, 0);
  EXPECT_GT(b.minDeterminant, a.minDeterminant);
  EXPECT_LT(b.planarityError, 1e-12);
}

TEST(PolycubeDeformation, DeformedCube)
{
  LabeledSurface shape = testshapes::VoxelSurface(testshapes::CubeVoxels(), 8);
  for (Vec3& p : shape.mesh.MutablePoints()) p *= 2.0;
  testshapes::Displace(shape.mesh, 1.0);
  const TetMesh tets = Tetrahedralize(shape.mesh);
  const PolycubeMapResult r = MapDeformed(shape, tets);
  EXPECT_EQ(r.charts.NumberOfCharts(), 6);
  EXPECT_LT(r.meanStretch, 2.0);
}

TEST(PolycubeDeformation, DeformedLShape)
{
  LabeledSurface shape = testshapes::VoxelSurface(testshapes::LVoxels(), 6);
  testshapes::Displace(shape.mesh, 1.0);
  const TetMesh tets = Tetrahedralize(shape.mesh);
  const PolycubeMapResult r = MapDeformed(shape, tets);
  EXPECT_EQ(r.charts.NumberOfCharts(), 8);
  EXPECT_LT(r.meanStretch, 2.0);
}

TEST(PolycubeDeformation, RoundedBoxClosestAxis)
{
  const LabeledSurface box = testshapes::RoundedBox(16);
  const TetMesh tets = Tetrahedralize(box.mesh);
  const PolycubeMapResult r = MapDeformed(box, tets);
  EXPECT_EQ(r.charts.NumberOfCharts(), 6);
  EXPECT_LT(r.meanStretch, 3.0);
}

TEST(PolycubeDeformation, InvalidLabelings)
{
  const LabeledSurface cube = testshapes::VoxelSurface(testshapes::CubeVoxels(), 3);
  const TetMesh tets = Tetrahedralize(cube.mesh);
  PolycubeDeformation deformation;
  PolycubeMapResult r;
  // All +X.
  std::vector<int> labels(cube.labels.size(), 0);
  EXPECT_FALSE(deformation.Map(cube.mesh, labels, tets, r));
  EXPECT_NE(r.message.find("-X"), std::string::npos) << r.message;
  // Out of range.
  labels = cube.labels;
  labels[5] = 7;
  EXPECT_FALSE(deformation.Map(cube.mesh, labels, tets, r));
  EXPECT_NE(r.message.find("outside"), std::string::npos) << r.message;
  // Wrong count.
  labels.pop_back();
  EXPECT_FALSE(deformation.Map(cube.mesh, labels, tets, r));
  // Half of the +X face relabeled -X: +X then meets -X across an edge.
  labels = cube.labels;
  for (int t = 0; t < cube.mesh.NumberOfTriangles(); ++t)
  {
    if (labels[t] == 0 && cube.mesh.TriangleCentroid(t).y() < 0.5) labels[t] = 1;
  }
  EXPECT_FALSE(deformation.Map(cube.mesh, labels, tets, r));
  EXPECT_NE(r.message.find("opposite"), std::string::npos) << r.message;
  EXPECT_EQ(r.collapsedCharts.size(), 2u);
  // A +X patch inside the +Z face: bordered by +Z only, its polygon would collapse.
  labels = cube.labels;
  int patch = -1;
  for (int t = 0; t < cube.mesh.NumberOfTriangles(); ++t)
  {
    const Vec3 c = cube.mesh.TriangleCentroid(t);
    if (labels[t] == 4 && std::abs(c.x() - 0.5) < 0.17 && std::abs(c.y() - 0.5) < 0.17)
    {
      labels[t] = 0;
      patch = t;
    }
  }
  ASSERT_GE(patch, 0);
  EXPECT_FALSE(deformation.Map(cube.mesh, labels, tets, r));
  ASSERT_EQ(r.collapsedCharts.size(), 1u);
  EXPECT_EQ(r.collapsedCharts[0], r.charts.triangleChart[patch]);
}

TEST(PolycubeDeformation, AbortStopsEarly)
{
  LabeledSurface shape = testshapes::VoxelSurface(testshapes::CubeVoxels(), 6);
  testshapes::Displace(shape.mesh, 1.0);
  const TetMesh tets = Tetrahedralize(shape.mesh);
  PolycubeDeformation deformation;
  int calls = 0;
  deformation.SetProgressCallback([&](double) { return ++calls < 3; });
  PolycubeMapResult r;
  EXPECT_FALSE(deformation.Map(shape.mesh, shape.labels, tets, r));
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(calls, 3);
  EXPECT_LE(r.arapIterations, 2);
}

TEST(PolycubeDeformation, InfeasibleLabelingFailsInBoundedTime)
{
  // A +X tongue in the top face reaching the +Y face: it passes the cheap checks (it borders Y
  // and Z charts), but its outline is one segment of z = top and one of y = back, which encloses
  // no area, so no valid map exists. The solver must give up within its iteration limits.
  const LabeledSurface cube = testshapes::VoxelSurface(testshapes::CubeVoxels(), 6);
  std::vector<int> labels = cube.labels;
  int tongue = -1;
  for (int t = 0; t < cube.mesh.NumberOfTriangles(); ++t)
  {
    const Vec3 c = cube.mesh.TriangleCentroid(t);
    if (labels[t] == 4 && std::abs(c.x() - 0.5) < 0.17 && c.y() > 0.5)
    {
      labels[t] = 0;
      tongue = t;
    }
  }
  ASSERT_GE(tongue, 0);
  // Give back to +Z the tongue's corner triangle whose three vertices all lie on its outline
  // (the cheap degeneracy check would reject it before the solver runs).
  std::vector<int> onOutline(cube.mesh.NumberOfPoints(), 0);
  for (int t = 0; t < cube.mesh.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int n = cube.mesh.TriangleNeighbor(t, k);
      if (labels[t] == 0 && labels[n] != 0)
      {
        onOutline[cube.mesh.Tri(t)[k]] = onOutline[cube.mesh.Tri(t)[(k + 1) % 3]] = 1;
      }
    }
  }
  for (int t = 0; t < cube.mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& f = cube.mesh.Tri(t);
    if (labels[t] == 0 && cube.labels[t] == 4 && onOutline[f[0]] && onOutline[f[1]] && onOutline[f[2]])
    {
      labels[t] = 4;
    }
  }
  const TetMesh tets = Tetrahedralize(cube.mesh);
  PolycubeDeformation deformation;
  deformation.SetMaxUntangleIterations(10);
  deformation.SetMaxLbfgsIterations(200);
  PolycubeMapResult r;
  EXPECT_FALSE(deformation.Map(cube.mesh, labels, tets, r));
  std::cout << "  " << r.message << " (" << r.seconds << " s, " << r.lbfgsIterations << " L-BFGS iterations)" << std::endl;
  EXPECT_LE(r.untangleIterations, 10);
  EXPECT_LE(r.lbfgsIterations, 10 * 200);
  const int chart = r.charts.triangleChart[tongue];
  EXPECT_NE(std::find(r.collapsedCharts.begin(), r.collapsedCharts.end(), chart), r.collapsedCharts.end());
}

namespace
{
LabeledSurface FromGenerator(const std::vector<polycube::testing::Voxel>& voxels, int subdivisions)
{
  polycube::testing::ExactPolycube exact;
  std::string reason;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, subdivisions, exact, &reason)) << reason;
  LabeledSurface shape;
  shape.mesh = exact.mesh;
  shape.labels = exact.labels;
  return shape;
}
} // namespace

TEST(PolycubeDeformation, GeneratorPolycubesAreSimilarities)
{
  namespace shapes = polycube::testing::shapes;
  for (const auto& voxels : { shapes::LShape(), shapes::Plus(), shapes::Staircase(), shapes::Ring(),
         shapes::CubeWithTunnel(), shapes::SixConnectedV6(), shapes::FourConnectedV6() })
  {
    CheckSimilarity(FromGenerator(voxels, 2));
  }
}

TEST(PolycubeDeformation, GeneratorPolycubesDisplaced)
{
  namespace shapes = polycube::testing::shapes;
  unsigned seed = 1;
  for (const auto& voxels : { shapes::LShape(), shapes::Staircase(), shapes::Ring(), shapes::FourConnectedV6() })
  {
    LabeledSurface shape = FromGenerator(voxels, 3);
    polycube::testing::DisplaceSmoothly(shape.mesh, 0.25, seed++);
    shape.mesh.BuildAdjacency();
    const TetMesh tets = Tetrahedralize(shape.mesh);
    MapDeformed(shape, tets);
  }
}

TEST(PolycubeDeformation, RandomUnionsStronglyDisplaced)
{
  int mapped = 0;
  for (unsigned seed = 1; seed <= 12 && mapped < 5; ++seed)
  {
    const auto voxels = polycube::testing::RandomVoxelUnion(seed, 8, 3);
    polycube::testing::ExactPolycube exact;
    if (!polycube::testing::MakeVoxelPolycube(voxels, 3, exact))
    {
      continue; // non-manifold union
    }
    LabeledSurface shape;
    shape.mesh = exact.mesh;
    shape.labels = exact.labels;
    polycube::testing::DisplaceSmoothly(shape.mesh, 0.5, seed);
    shape.mesh.BuildAdjacency();
    const TetMesh tets = Tetrahedralize(shape.mesh);
    SCOPED_TRACE("seed " + std::to_string(seed));
    MapDeformed(shape, tets);
    ++mapped;
  }
  EXPECT_EQ(mapped, 5);
}

// The Laplacian-preconditioned L-BFGS of the refinement must untangle what ARAP leaves inverted
// as the plain one does, in far fewer iterations (the point of preconditioning), on shapes where
// the refinement has work to do. With the axes on conjugate gradients (direct solver limit 0)
// the preconditioner is the Laplacian's diagonal: weaker, but still fewer iterations.
TEST(PolycubeDeformation, PreconditionedRefinementNeedsFewerIterations)
{
  for (const int directSolverLimit : { 20000, 0 })
  {
    int compared = 0;
    int plainIterations = 0, preconditionedIterations = 0;
    for (const double amplitude : { 1.3, 1.6 })
    {
      LabeledSurface shape = testshapes::VoxelSurface(testshapes::LVoxels(), 6);
      testshapes::Displace(shape.mesh, amplitude);
      const TetMesh tets = Tetrahedralize(shape.mesh);
      PolycubeDeformation plain, preconditioned;
      plain.SetDirectSolverLimit(directSolverLimit);
      preconditioned.SetDirectSolverLimit(directSolverLimit);
      plain.SetPreconditionedRefinement(false);
      EXPECT_TRUE(preconditioned.GetPreconditionedRefinement());
      PolycubeMapResult a, b;
      SCOPED_TRACE("amplitude " + std::to_string(amplitude) + ", direct solver limit " + std::to_string(directSolverLimit));
      ASSERT_TRUE(plain.Map(shape.mesh, shape.labels, tets, a)) << a.message;
      ASSERT_TRUE(preconditioned.Map(shape.mesh, shape.labels, tets, b)) << b.message;
      EXPECT_EQ(b.invertedTets, 0);
      EXPECT_EQ(b.flippedBoundaryTriangles, 0);
      EXPECT_LT(b.planarityError, 1e-9);
      std::cout << "  direct solver limit " << directSolverLimit << ", amplitude " << amplitude
                << ": L-BFGS iterations plain " << a.lbfgsIterations << ", preconditioned " << b.lbfgsIterations
                << "; min det " << a.minDeterminant << " / " << b.minDeterminant << std::endl;
      if (a.lbfgsIterations >= 20)
      {
        plainIterations += a.lbfgsIterations;
        preconditionedIterations += b.lbfgsIterations;
        ++compared;
      }
    }
    EXPECT_GE(compared, 2);
    if (directSolverLimit > 0)
    {
      EXPECT_LT(2 * preconditionedIterations, plainIterations);
    }
    else
    {
      EXPECT_LT(preconditionedIterations * 4, plainIterations * 3);
    }
  }
}

// TetGen runs in its own process: when it dies (as Debian's TetGen 1.5 does on its fatal errors,
// freeing its memory twice), the tetrahedralisation fails with that reason and this process goes
// on. The crash is injected (POLYCUBE_FAULT_INJECTION), since no known input reaches TetGen's
// fatal errors past the surface checks.
TEST(Tetrahedralizer, SurvivesTetGenDying)
{
  polycube::testing::ExactPolycube cube;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube({ { 0, 0, 0 } }, 2, cube));
  setenv("POLYCUBE_FAULT_INJECTION", "tetgen-crash", 1);
  Tetrahedralizer crashing;
  TetMesh tets;
  const bool ok = crashing.Tetrahedralize(cube.mesh, tets);
  unsetenv("POLYCUBE_FAULT_INJECTION");
  EXPECT_FALSE(ok);
  EXPECT_NE(crashing.GetMessage().find("TetGen crashed on this surface (signal 6"), std::string::npos)
    << crashing.GetMessage();
  EXPECT_EQ(tets.NumberOfTets(), 0);
  // The same surface, TetGen left alone: it is tetrahedralised, in this same process.
  Tetrahedralizer plain;
  ASSERT_TRUE(plain.Tetrahedralize(cube.mesh, tets)) << plain.GetMessage();
  EXPECT_GT(tets.NumberOfTets(), 0);
}
