// Tests of quantisation, hex extraction, hex quality, padding, smoothing and surface distance.
#include "DeformationTestShapes.h"
#include "PolycubeGenerator.h"

#include "Charts.h"
#include "HexExtraction.h"
#include "HexMeshBuilder.h"
#include "HexMesh.h"
#include "HexBoundaryStructure.h"
#include "HexPadding.h"
#include "HexQuality.h"
#include "HexSmoothing.h"
#include "HexSurfaceDistance.h"
#include "Labels.h"
#include "MovingVertexQuality.h"
#include "PolycubeDeformation.h"
#include "PolycubeQuantization.h"
#include "Tetrahedralizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <vector>

using namespace polycube;
using polycube::testing::ExactPolycube;
using polycube::testing::Voxel;

namespace
{
TetMesh Tetrahedralize(const TriangleMesh& surface)
{
  Tetrahedralizer tetrahedralizer;
  TetMesh tets;
  EXPECT_TRUE(tetrahedralizer.Tetrahedralize(surface, tets)) << tetrahedralizer.GetMessage();
  return tets;
}

ExactPolycube MakeShape(const std::vector<Voxel>& voxels)
{
  ExactPolycube shape;
  std::string reason;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 1, shape, &reason)) << reason;
  return shape;
}

// Independent conformity check: every hex face is used once (boundary) or twice (interior);
// the boundary quads form a closed, consistently oriented 2-manifold: each directed edge once,
// each undirected edge in exactly two quads. Returns the number of boundary quads.
int CheckConforming(const HexMesh& mesh)
{
  const int faces[6][4] = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 }, { 4, 5, 6, 7 } };
  std::map<std::array<int, 4>, std::vector<std::array<int, 4>>> uses;
  for (const Hex& h : mesh.hexes)
  {
    std::set<int> distinct(h.begin(), h.end());
    EXPECT_EQ(distinct.size(), 8u);
    for (const auto& f : faces)
    {
      std::array<int, 4> q = { h[f[0]], h[f[1]], h[f[2]], h[f[3]] };
      std::array<int, 4> key = q;
      std::sort(key.begin(), key.end());
      uses[key].push_back(q);
    }
  }
  std::map<std::pair<int, int>, int> directed;
  int boundary = 0;
  for (const auto& [key, list] : uses)
  {
    EXPECT_LE(list.size(), 2u);
    if (list.size() != 1) continue;
    ++boundary;
    const auto& q = list[0];
    for (int k = 0; k < 4; ++k)
    {
      ++directed[{ q[k], q[(k + 1) % 4] }];
    }
  }
  int bad = 0;
  for (const auto& [edge, n] : directed)
  {
    const auto back = directed.find({ edge.second, edge.first });
    bad += (n != 1 || back == directed.end() || back->second != 1) ? 1 : 0;
  }
  EXPECT_EQ(bad, 0);
  return boundary;
}

// Identity map of an exact polycube, quantised at `scale` and extracted.
struct IdentityRun
{
  ExactPolycube shape;
  TetMesh tets;
  QuantizedPolycube quantized;
  HexExtractionResult hexes;
};

void RunIdentity(const std::vector<Voxel>& voxels, double scale, IdentityRun& run)
{
  run.shape = MakeShape(voxels);
  run.tets = Tetrahedralize(run.shape.mesh);
  const ChartSet charts = ComputeCharts(run.shape.mesh, run.shape.labels);
  PolycubeQuantization quantization;
  quantization.SetScale(scale);
  ASSERT_TRUE(quantization.Quantize(run.shape.mesh, charts, run.tets.points, run.quantized)) << run.quantized.message;
  HexExtraction extraction;
  ASSERT_TRUE(extraction.Extract(run.tets, run.tets.points, run.quantized, run.hexes)) << run.hexes.message;
}

// The vertex at each integer point of the polycube grid.
std::map<std::array<long, 3>, int> GridIndex(const HexMesh& mesh)
{
  std::map<std::array<long, 3>, int> index;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d& g = mesh.polycubePoints[v];
    index[{ std::lround(g.x()), std::lround(g.y()), std::lround(g.z()) }] = v;
  }
  return index;
}

void CheckExactShape(const char* name, const std::vector<Voxel>& voxels)
{
  const std::set<Voxel> filled(voxels.begin(), voxels.end());
  for (int s = 1; s <= 3; ++s)
  {
    SCOPED_TRACE(std::string(name) + " scale " + std::to_string(s));
    IdentityRun run;
    RunIdentity(voxels, s, run);
    const HexMesh& mesh = run.hexes.mesh;
    ASSERT_EQ(mesh.NumberOfHexes(), static_cast<int>(filled.size()) * s * s * s);
    EXPECT_EQ(run.hexes.unlocatedCorners, 0);
    // Every hex is an axis-aligned cube of edge 1/s inside a voxel of the shape.
    std::vector<double> quality;
    const HexQualityStatistics stats = ComputeHexQuality(mesh, &quality);
    EXPECT_EQ(stats.inverted, 0);
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      ASSERT_NEAR(quality[h], 1.0, 1e-9);
      const Eigen::Vector3d& p0 = mesh.points[mesh.hexes[h][0]];
      const Eigen::Vector3d& p6 = mesh.points[mesh.hexes[h][6]];
      ASSERT_LT((p6 - p0 - Eigen::Vector3d::Constant(1.0 / s)).norm(), 1e-9);
      const Eigen::Vector3d c = 0.5 * (p0 + p6);
      const Voxel v = { int(std::floor(c.x())), int(std::floor(c.y())), int(std::floor(c.z())) };
      ASSERT_TRUE(filled.count(v));
    }
    // Conforming; the boundary has s^2 quads per unit square of the voxel boundary.
    EXPECT_EQ(CheckConforming(mesh), run.shape.truth.numberOfSquares * s * s);
    const HexSurfaceDistanceResult distance = ComputeHexSurfaceDistance(mesh, run.shape.mesh, 2);
    EXPECT_LT(distance.hausdorff, 1e-9);
  }
}
} // namespace

TEST(HexQuality, UnitCubeNodeOrder)
{
  // The VTK order of the unit cube.
  std::array<Eigen::Vector3d, 8> cube = { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
    Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(1, 1, 1),
    Eigen::Vector3d(0, 1, 1) };
  EXPECT_NEAR(HexScaledJacobian(cube), 1.0, 1e-15);
  // Mirrored (top and bottom swapped).
  std::array<Eigen::Vector3d, 8> mirrored;
  for (int k = 0; k < 4; ++k)
  {
    mirrored[k] = cube[k + 4];
    mirrored[k + 4] = cube[k];
  }
  EXPECT_NEAR(HexScaledJacobian(mirrored), -1.0, 1e-15);
  // A sheared cube: the corner angle is 45 degrees, so sin = 1/sqrt(2).
  std::array<Eigen::Vector3d, 8> sheared = cube;
  for (int k = 4; k < 8; ++k) sheared[k].x() += 1.0;
  EXPECT_NEAR(HexScaledJacobian(sheared), std::sqrt(0.5), 1e-12);
  // A zero-length edge is invalid, not perfect.
  std::array<Eigen::Vector3d, 8> collapsed = cube;
  collapsed[1] = collapsed[0];
  EXPECT_LE(HexScaledJacobian(collapsed), 0.0);
  // So is one a few ulps long (two vertices projected onto one surface point), which Verdict
  // reports as degenerate (squared length below 1e-30) although its direction may look valid.
  collapsed[1] = cube[0];
  collapsed[1].z() = std::nextafter(collapsed[1].z(), 1.0);
  EXPECT_EQ(HexScaledJacobian(collapsed), 0.0);
  // Extraction produces the VTK order: a unit cube at scale 1 is exactly `cube`.
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::Cube(1), 1.0, run);
  ASSERT_EQ(run.hexes.mesh.NumberOfHexes(), 1);
  for (int k = 0; k < 8; ++k)
  {
    EXPECT_LT((run.hexes.mesh.points[run.hexes.mesh.hexes[0][k]] - cube[k]).norm(), 1e-12) << k;
  }
}

// The smoothing's trial evaluation re-evaluates only what a moving vertex changes; its values
// must be HexScaledJacobian's bit for bit (the smoothing's decisions compare them), for good,
// inverted and collapsed hexes alike.
TEST(HexQuality, MovingVertexMatchesTheFullEvaluation)
{
  // A jittered 3 x 3 x 3 vertex grid: 8 hexes, the centre vertex in all of them.
  HexMesh mesh;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15), anywhere(-1.5, 1.5);
  auto id = [](int i, int j, int k) { return i + 3 * j + 9 * k; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        mesh.points.push_back(Eigen::Vector3d(i + jitter(random), j + jitter(random), k + jitter(random)));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        mesh.hexes.push_back({ id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
          id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) });
  // A collapsed edge away from the moving vertex in one hex (vertex 1 onto vertex 0).
  HexMesh collapsedElsewhere = mesh;
  collapsedElsewhere.points[1] = collapsedElsewhere.points[0];
  int compared = 0, nonPositive = 0, zero = 0;
  for (const HexMesh* base : { &mesh, &collapsedElsewhere })
  {
    for (int v = 0; v < base->NumberOfPoints(); ++v)
    {
      HexMesh trial = *base;
      std::vector<int> around;
      for (int h = 0; h < trial.NumberOfHexes(); ++h)
        if (std::count(trial.hexes[h].begin(), trial.hexes[h].end(), v)) around.push_back(h);
      MovingVertexQuality moving;
      moving.Prepare(trial, v, around.data(), static_cast<int>(around.size()));
      ASSERT_EQ(moving.NumberOfHexes(), static_cast<int>(around.size()));
      std::vector<Eigen::Vector3d> positions = { base->points[v] };
      for (int r = 0; r < 40; ++r)
        positions.push_back(base->points[v] + Eigen::Vector3d(anywhere(random), anywhere(random), anywhere(random)));
      // Onto a neighbour (a collapsed edge at the vertex), and a few ulps from it.
      const int neighbour = v % 3 ? v - 1 : v + 1;
      positions.push_back(base->points[neighbour]);
      Eigen::Vector3d ulps = base->points[neighbour];
      ulps.z() = std::nextafter(ulps.z(), 10.0);
      positions.push_back(ulps);
      for (const Eigen::Vector3d& p : positions)
      {
        trial.points[v] = p;
        for (size_t i = 0; i < around.size(); ++i)
        {
          const double full = HexScaledJacobian(trial, around[i]);
          EXPECT_EQ(moving.Evaluate(static_cast<int>(i), p), full) << "vertex " << v << " hex " << around[i];
          ++compared;
          nonPositive += full <= 0.0;
          zero += full == 0.0;
        }
      }
    }
  }
  // The cases the comparison must have covered.
  EXPECT_GT(compared, 2000);
  EXPECT_GT(nonPositive, 100);
  EXPECT_GT(zero, 50);
}

// A twisted face is measured as the fan of four triangles around its centre: the distance does
// not depend on which diagonal a split would take, i.e. on where the face's vertex list starts.
TEST(HexSurfaceDistance, TwistedFaceIndependentOfVertexOrder)
{
  HexMesh hex;
  hex.points = { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 0),
    Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(1, 1, 1.6), Eigen::Vector3d(0, 1, 1) };
  hex.hexes = { { 0, 1, 2, 3, 4, 5, 6, 7 } };
  HexMesh rotated = hex;
  rotated.hexes = { { 1, 2, 3, 0, 5, 6, 7, 4 } }; // the same hex, a quarter turn about z
  // The surface: the flat square z = 1 over the top face, finely triangulated.
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  const int n = 8;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) points.push_back(Vec3(double(i) / n, double(j) / n, 1.0));
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * (n + 1) + i;
      triangles.push_back({ a, a + 1, a + n + 2 });
      triangles.push_back({ a, a + n + 2, a + n + 1 });
    }
  }
  const TriangleMesh square(points, triangles);
  const HexSurfaceDistanceResult d = ComputeHexSurfaceDistance(hex, square);
  const HexSurfaceDistanceResult r = ComputeHexSurfaceDistance(rotated, square);
  EXPECT_NEAR(d.surfaceToHexMax, r.surfaceToHexMax, 1e-12);
  EXPECT_NEAR(d.hexToSurfaceMax, r.hexToSurfaceMax, 1e-12);
  // The far corner of the square is 0.6 below the raised corner's face; the fan's centre is at
  // height 1.15, so the surface-to-hex distance is positive but well below the raised 0.6.
  EXPECT_GT(d.surfaceToHexMax, 0.05);
  EXPECT_LT(d.surfaceToHexMax, 0.3);
}

TEST(HexSurfaceDistance, CertifiedMaximaFindWhatTheSamplesMiss)
{
  // Hex -> surface: a unit cube hex against its own boundary with a square hole [0.375, 0.625]^2
  // in the top face. The top quad's centre is 0.125 from the surface; every sample of the plain
  // 4 x 4 grid (at thirds) lies on the surface.
  HexMesh cube;
  cube.points = { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 0),
    Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(0, 1, 1) };
  cube.hexes = { { 0, 1, 2, 3, 4, 5, 6, 7 } };
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  const int n = 8;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int first = static_cast<int>(points.size());
      for (int j = 0; j <= n; ++j)
      {
        for (int i = 0; i <= n; ++i)
        {
          Vec3 p;
          p[axis] = side;
          p[(axis + 1) % 3] = double(i) / n;
          p[(axis + 2) % 3] = double(j) / n;
          points.push_back(p);
        }
      }
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          if (axis == 2 && side == 1 && i >= 3 && i < 5 && j >= 3 && j < 5) continue; // the hole
          const int a = first + j * (n + 1) + i;
          triangles.push_back({ a, a + 1, a + n + 2 });
          triangles.push_back({ a, a + n + 2, a + n + 1 });
        }
      }
    }
  }
  const TriangleMesh holed(points, triangles);
  const double tolerance = 1e-4 * holed.BoundingBoxDiagonal();
  const HexSurfaceDistanceResult sampled = ComputeHexSurfaceDistance(cube, holed, 3, 0.0);
  EXPECT_LT(sampled.hexToSurfaceMax, 1e-12);
  EXPECT_EQ(sampled.certifiedTolerance, 0.0);
  EXPECT_FALSE(sampled.certified);
  const HexSurfaceDistanceResult certified = ComputeHexSurfaceDistance(cube, holed);
  // Flat faces on many triangles: the certification may stop above its tolerance (budget), but
  // it finds the hole's centre first, the least certain piece being refined first.
  EXPECT_GE(certified.certifiedTolerance, tolerance);
  EXPECT_LT(certified.certifiedTolerance, 0.01);
  EXPECT_LE(certified.hexToSurfaceMax, 0.125 + 1e-12); // a distance found, so at most the true one
  EXPECT_GE(certified.hexToSurfaceMax, 0.125 - tolerance);
  EXPECT_LT(certified.surfaceToHexMax, 1e-12);
  ASSERT_EQ(certified.hexDeviation.size(), 1u);
  EXPECT_EQ(certified.hexDeviation[0], certified.hausdorff);
  // The same cube as 3 x 3 x 3 hexes: the deviation belongs to the top middle hex (its face
  // [1/3, 2/3]^2 spans the hole), none to the inner hex or the others.
  HexMesh grid;
  for (int k = 0; k <= 3; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i) grid.points.push_back(Eigen::Vector3d(i, j, k) / 3.0);
  auto gridId = [](int i, int j, int k) { return (k * 4 + j) * 4 + i; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        grid.hexes.push_back({ gridId(i, j, k), gridId(i + 1, j, k), gridId(i + 1, j + 1, k), gridId(i, j + 1, k),
          gridId(i, j, k + 1), gridId(i + 1, j, k + 1), gridId(i + 1, j + 1, k + 1), gridId(i, j + 1, k + 1) });
  const HexSurfaceDistanceResult perHex = ComputeHexSurfaceDistance(grid, holed);
  ASSERT_EQ(perHex.hexDeviation.size(), 27u);
  const int topMiddle = (2 * 3 + 1) * 3 + 1, inner = (1 * 3 + 1) * 3 + 1;
  EXPECT_EQ(perHex.hexDeviation[topMiddle], perHex.hausdorff);
  EXPECT_GE(perHex.hexDeviation[topMiddle], 0.125 - perHex.certifiedTolerance);
  for (int h = 0; h < 27; ++h)
  {
    if (h != topMiddle) EXPECT_LT(perHex.hexDeviation[h], 1e-12) << "hex " << h;
  }
  EXPECT_EQ(perHex.hexDeviation[inner], 0.0);

  // Surface -> hex: an L of three unit hexes (the notch [1,2] x [1,2] x [0,1] is outside) and one
  // skinny triangle across the notch, its corners on the L's faces. Its edge's midpoint
  // (1.45, 1.45, 0.5) is 0.45 from the L; the plain samples at thirds of the edge see 0.3.
  HexMesh l;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) l.points.push_back(Eigen::Vector3d(i, j, k));
  auto id = [](int i, int j, int k) { return k * 9 + j * 3 + i; };
  for (const auto& [i, j] : { std::pair<int, int>{ 0, 0 }, std::pair<int, int>{ 1, 0 }, std::pair<int, int>{ 0, 1 } })
  {
    l.hexes.push_back({ id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0), id(i, j, 1), id(i + 1, j, 1),
      id(i + 1, j + 1, 1), id(i, j + 1, 1) });
  }
  const TriangleMesh across({ Vec3(1.9, 1, 0.5), Vec3(1, 1.9, 0.5), Vec3(1.9, 1, 0.6) }, { { 0, 1, 2 } });
  const double edgeMidpoint = 0.45;
  EXPECT_NEAR(ComputeHexSurfaceDistance(l, across, 3, 0.0).surfaceToHexMax, 0.3, 1e-9);
  const HexSurfaceDistanceResult notch = ComputeHexSurfaceDistance(l, across);
  EXPECT_LE(notch.surfaceToHexMax, edgeMidpoint + 1e-12);
  EXPECT_GE(notch.surfaceToHexMax, edgeMidpoint - 1e-4 * across.BoundingBoxDiagonal());
  EXPECT_TRUE(notch.certified);
  EXPECT_DOUBLE_EQ(notch.certifiedTolerance, 1e-4 * across.BoundingBoxDiagonal());
  ASSERT_EQ(notch.hexDeviation.size(), 3u);
  EXPECT_EQ(*std::max_element(notch.hexDeviation.begin(), notch.hexDeviation.end()), notch.hausdorff);
}

TEST(HexSurfaceDistance, ExactFlatMeshOnLargeTrianglesStopsWithItsUncertainty)
{
  // 4 x 4 x 4 hexes filling the unit cube against the cube's 12 triangles: the distance is 0, but
  // certifying that means following every face edge across the large triangles down to 1e-4; the
  // budget stops it and the result says how far it got.
  HexMesh grid;
  const int m = 4;
  for (int k = 0; k <= m; ++k)
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i <= m; ++i) grid.points.push_back(Eigen::Vector3d(i, j, k) / m);
  auto id = [&](int i, int j, int k) { return (k * (m + 1) + j) * (m + 1) + i; };
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        grid.hexes.push_back({ id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
          id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) });
  std::vector<Vec3> corners;
  for (int c = 0; c < 8; ++c) corners.push_back(Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1));
  const TriangleMesh cube(corners, { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 }, { 0, 5, 4 },
                                     { 2, 6, 7 }, { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } });
  const HexSurfaceDistanceResult d = ComputeHexSurfaceDistance(grid, cube);
  EXPECT_LT(d.hausdorff, 1e-12);
  EXPECT_GT(d.certifiedTolerance, 1e-4 * cube.BoundingBoxDiagonal()); // the budget ran out
  EXPECT_FALSE(d.certified);
  EXPECT_LT(d.certifiedTolerance, 0.1);                               // but it got somewhere
}

TEST(HexExtraction, ExactCube) { CheckExactShape("cube", polycube::testing::shapes::Cube(2)); }
TEST(HexExtraction, ExactLShape) { CheckExactShape("L", polycube::testing::shapes::LShape()); }
TEST(HexExtraction, ExactPlus) { CheckExactShape("plus", polycube::testing::shapes::Plus()); }
TEST(HexExtraction, ExactStaircase) { CheckExactShape("staircase", polycube::testing::shapes::Staircase()); }
TEST(HexExtraction, ExactRing) { CheckExactShape("ring", polycube::testing::shapes::Ring()); }
TEST(HexExtraction, ExactDoubleRing) { CheckExactShape("double ring", polycube::testing::shapes::DoubleRing()); }
TEST(HexExtraction, ExactCubeWithTunnel) { CheckExactShape("tunnel", polycube::testing::shapes::CubeWithTunnel()); }

namespace
{
// Piecewise-linear monotone warp of one axis of an exact polycube's vertices: integer i goes to
// values[i] (the planes of that axis then sit at those values; labels are unchanged).
void WarpAxis(ExactPolycube& shape, int axis, const std::vector<double>& values)
{
  for (Vec3& p : shape.mesh.MutablePoints())
  {
    const int i = static_cast<int>(std::lround(p[axis]));
    ASSERT_NEAR(p[axis], i, 1e-12);
    ASSERT_GE(i, 0);
    ASSERT_LT(i, static_cast<int>(values.size()));
    p[axis] = values[i];
  }
  shape.mesh.BuildAdjacency();
}

// The chart of the given label whose triangles' centroids satisfy `where`.
int FindChart(const ExactPolycube& shape, const ChartSet& charts, int label, const std::function<bool(const Vec3&)>& where)
{
  for (int t = 0; t < shape.mesh.NumberOfTriangles(); ++t)
  {
    if (shape.labels[t] == label && where(shape.mesh.TriangleCentroid(t))) return charts.triangleChart[t];
  }
  return -1;
}
} // namespace

TEST(PolycubeQuantization, KeepsOrderAndRoundsSeparatedPlanes)
{
  // Staircase: z planes 0,1,2,3 warped to 0, 0.31, 0.74, 1.5; x planes 0..3 to 0, 0.52, 0.9, 2.04.
  ExactPolycube shape = MakeShape(polycube::testing::shapes::Staircase());
  WarpAxis(shape, 2, { 0.0, 0.31, 0.74, 1.5 });
  WarpAxis(shape, 0, { 0.0, 0.52, 0.9, 2.04 });
  const ChartSet charts = ComputeCharts(shape.mesh, shape.labels);
  PolycubeQuantization quantization;
  quantization.SetScale(10.0);
  QuantizedPolycube q;
  ASSERT_TRUE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q)) << q.message;
  EXPECT_NEAR(q.scale, 10.0, 1e-12);
  EXPECT_NEAR(q.polycubeScale, 10.0, 1e-9); // identity map: same volume
  ASSERT_EQ(q.planes[2].size(), 4u);
  ASSERT_EQ(q.planes[0].size(), 4u);
  ASSERT_EQ(q.planes[1].size(), 2u);
  // Well separated planes round to the nearest integer of 10 x value (here no repair is needed).
  const std::vector<int> z = { 0, 3, 7, 15 }, x = { 0, 5, 9, 20 };
  EXPECT_EQ(q.integers[2], z);
  EXPECT_EQ(q.integers[0], x);
  EXPECT_EQ(q.integers[1], std::vector<int>({ 0, 20 }));
  EXPECT_LE(q.maxShift, 0.5 + 1e-9);
  // Remap: exact at the planes, monotone in between.
  for (size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(q.FromInteger(2, z[i]), q.planes[2][i]);
    EXPECT_NEAR(q.ToInteger(2, q.planes[2][i]), z[i], 1e-12);
  }
  EXPECT_NEAR(q.ToInteger(2, 0.5 * (0.31 + 0.74)), 5.0, 1e-12);
  // Every chart's plane index points at its own value.
  for (int c = 0; c < charts.NumberOfCharts(); ++c)
  {
    const int axis = LabelAxis(charts.chartLabel[c]);
    EXPECT_GE(q.chartPlaneIndex[c], 0);
    EXPECT_LT(q.chartPlaneIndex[c], static_cast<int>(q.planes[axis].size()));
  }
  // Extraction: 15 z-cells, 20 x-cells, 20 y-cells; count cells inside the warped staircase
  // independently from the voxel set.
  const TetMesh tets = Tetrahedralize(shape.mesh);
  HexExtraction extraction;
  HexExtractionResult hexes;
  ASSERT_TRUE(extraction.Extract(tets, tets.points, q, hexes)) << hexes.message;
  const std::vector<Voxel> voxels = polycube::testing::shapes::Staircase();
  long long expected = 0;
  for (const Voxel& v : voxels)
  {
    expected += static_cast<long long>(x[v[0] + 1] - x[v[0]]) * 20 / 2 * (z[v[2] + 1] - z[v[2]]);
  }
  EXPECT_EQ(hexes.mesh.NumberOfHexes(), expected);
  const HexQualityStatistics stats = ComputeHexQuality(hexes.mesh);
  EXPECT_NEAR(stats.minimum, 1.0, 1e-9); // boxes
  EXPECT_LT(ComputeHexSurfaceDistance(hexes.mesh, shape.mesh, 2).hausdorff, 1e-9);
}

TEST(PolycubeQuantization, ClosePlanesStayDistinct)
{
  // L shape with x planes at 0, 0.1, 1: the arm (x in [0, 0.1]) is thinner than one hex at scale 1,
  // but its +Y chart needs the planes 0 and 0.1 apart.
  ExactPolycube shape = MakeShape(polycube::testing::shapes::LShape());
  WarpAxis(shape, 0, { 0.0, 0.1, 1.0 });
  const ChartSet charts = ComputeCharts(shape.mesh, shape.labels);
  const int armTop = FindChart(shape, charts, 2, [](const Vec3& c) { return c.y() > 1.5; });
  ASSERT_GE(armTop, 0);
  PolycubeQuantization quantization;
  quantization.SetScale(1.0);
  QuantizedPolycube q;
  ASSERT_TRUE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q)) << q.message;
  ASSERT_EQ(q.planes[0].size(), 3u);
  EXPECT_LT(q.integers[0][0], q.integers[0][1]);
  EXPECT_LT(q.integers[0][1], q.integers[0][2]);
  EXPECT_EQ(q.integers[0][2] - q.integers[0][0], 2);
  const TetMesh tets = Tetrahedralize(shape.mesh);
  HexExtraction extraction;
  HexExtractionResult hexes;
  ASSERT_TRUE(extraction.Extract(tets, tets.points, q, hexes)) << hexes.message;
  EXPECT_EQ(hexes.mesh.NumberOfHexes(), 3);
  EXPECT_EQ(ComputeHexQuality(hexes.mesh).inverted, 0);

  // Keeping the box (extent round(1 x 1) = 1 along x) cannot realise the arm's chart.
  quantization.SetKeepExtents(true);
  EXPECT_FALSE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q));
  EXPECT_NE(q.message.find("charts " + std::to_string(armTop) + " (+Y)"), std::string::npos) << q.message;
  EXPECT_NE(q.message.find("finer scale"), std::string::npos) << q.message;
  EXPECT_EQ(q.unrealisableCharts, std::vector<int>({ armTop })) << q.message;
  EXPECT_NEAR(q.suggestedScale, 2.0, 1e-6);
  // The suggested scale works.
  quantization.SetScale(q.suggestedScale);
  EXPECT_TRUE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q)) << q.message;
  EXPECT_EQ(q.integers[0], std::vector<int>({ 0, 1, 2 }));
  HexExtractionResult failed;
  QuantizedPolycube bad;
  EXPECT_FALSE(extraction.Extract(tets, tets.points, bad, failed));
}

namespace
{
// Extraction of an exact voxel shape whose z planes are warped to `zPlanes`, at `scale`, with or
// without the thin-layer collapse.
HexExtractionResult ExtractWarped(
  const std::vector<Voxel>& voxels, const std::vector<double>& zPlanes, double scale, bool collapse, ExactPolycube& shape)
{
  shape = MakeShape(voxels);
  WarpAxis(shape, 2, zPlanes);
  const ChartSet charts = ComputeCharts(shape.mesh, shape.labels);
  PolycubeQuantization quantization;
  quantization.SetScale(scale);
  QuantizedPolycube q;
  EXPECT_TRUE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q)) << q.message;
  const TetMesh tets = Tetrahedralize(shape.mesh);
  HexExtraction extraction;
  extraction.SetCollapseThinLayers(collapse);
  HexExtractionResult hexes;
  EXPECT_TRUE(extraction.Extract(tets, tets.points, q, hexes)) << hexes.message;
  return hexes;
}

// Smallest ratio of a hex's shortest to its longest edge.
double SmallestEdgeRatio(const HexMesh& mesh)
{
  double smallest = 1.0;
  for (const Hex& h : mesh.hexes)
  {
    double shortest = 1e300, longest = 0.0;
    for (const auto& e : HexMesh::EdgeCorners)
    {
      const double length = (mesh.points[h[e[0]]] - mesh.points[h[e[1]]]).norm();
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
    smallest = std::min(smallest, shortest / longest);
  }
  return smallest;
}
} // namespace

TEST(HexLayerCollapse, RemovesTheSheetBetweenTwoUnrelatedPlanes)
{
  // A U whose prongs end at z = 2 (left) and z = 2.05 (right): at 4 cells per unit the chain of
  // the quantisation puts one layer between the two tops, a sheet 0.05 thick across the right
  // prong. No chart needs it (the right prong's walls run from z = 1 to 2.05).
  const std::vector<Voxel> u = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 0, 1 }, { 2, 0, 1 }, { 2, 0, 2 } };
  const std::vector<double> z = { 0.0, 1.0, 2.0, 2.05 };
  ExactPolycube shape;
  const HexExtractionResult kept = ExtractWarped(u, z, 4.0, false, shape);
  const HexExtractionResult collapsed = ExtractWarped(u, z, 4.0, true, shape);
  EXPECT_EQ(kept.layers.collapsed, 0);
  EXPECT_LT(SmallestEdgeRatio(kept.mesh), 0.25); // the sheet: 0.05 against 0.25
  EXPECT_EQ(collapsed.layers.candidates, 1);
  EXPECT_EQ(collapsed.layers.collapsed, 1);
  EXPECT_EQ(collapsed.layers.collapsedPerAxis[2], 1);
  EXPECT_EQ(collapsed.layers.removedHexes, 16); // the right prong's 4 x 4 cells of that layer
  EXPECT_EQ(collapsed.mesh.NumberOfHexes(), kept.mesh.NumberOfHexes() - 16);
  CheckConforming(collapsed.mesh);
  const HexQualityStatistics quality = ComputeHexQuality(collapsed.mesh);
  EXPECT_EQ(quality.inverted, 0);
  EXPECT_NEAR(quality.minimum, 1.0, 1e-9); // still boxes
  EXPECT_GT(SmallestEdgeRatio(collapsed.mesh), 0.8); // the top layer of the right prong: 0.3 x 0.25
  // The boundary points keep their places: the right prong's top stays at 2.05.
  EXPECT_LT(ComputeHexSurfaceDistance(collapsed.mesh, shape.mesh, 2).hausdorff, 1e-9);
  // Grid coordinates stay integer and contiguous: both tops on one level.
  double top = 0.0;
  for (const Eigen::Vector3d& g : collapsed.mesh.polycubePoints) top = std::max(top, g.z());
  EXPECT_EQ(top, 8.0);
}

TEST(HexLayerCollapse, KeepsTheLayerAChartNeeds)
{
  // Staircase with its lowest riser (x = 2, z from 1 to 1.05) thinner than a cell: the riser
  // chart lies in the layer, so the layer stays.
  ExactPolycube shape;
  const HexExtractionResult hexes =
    ExtractWarped(polycube::testing::shapes::Staircase(), { 0.0, 1.0, 1.05, 2.0 }, 4.0, true, shape);
  EXPECT_EQ(hexes.layers.candidates, 1);
  EXPECT_EQ(hexes.layers.collapsed, 0);
  EXPECT_LT(ComputeHexSurfaceDistance(hexes.mesh, shape.mesh, 2).hausdorff, 1e-9);
}

TEST(PolycubeQuantization, TargetCountAndSize)
{
  ExactPolycube shape = MakeShape(polycube::testing::shapes::Cube(2)); // volume 8
  const ChartSet charts = ComputeCharts(shape.mesh, shape.labels);
  PolycubeQuantization quantization;
  QuantizedPolycube q;
  quantization.SetTargetHexCount(1000); // 1000 / 8 -> 5 per unit
  ASSERT_TRUE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q)) << q.message;
  EXPECT_NEAR(q.scale, 5.0, 1e-9);
  EXPECT_EQ(q.Extents(), (std::array<int, 3>{ 10, 10, 10 }));
  quantization.SetTargetHexSize(0.25);
  ASSERT_TRUE(quantization.Quantize(shape.mesh, charts, shape.mesh.Points(), q)) << q.message;
  EXPECT_EQ(q.Extents(), (std::array<int, 3>{ 8, 8, 8 }));
  // A polycube twice as large as the model: hexes per model unit stay, so the polycube scale halves.
  std::vector<Vec3> doubled = shape.mesh.Points();
  for (Vec3& p : doubled) p *= 2.0;
  quantization.SetScale(3.0);
  ASSERT_TRUE(quantization.Quantize(shape.mesh, charts, doubled, q)) << q.message;
  EXPECT_NEAR(q.polycubeScale, 1.5, 1e-9);
  EXPECT_EQ(q.Extents(), (std::array<int, 3>{ 6, 6, 6 }));
  // A chart that is not planar is refused with its id.
  std::vector<Vec3> bent = shape.mesh.Points();
  bent[shape.mesh.Tri(0)[0]][LabelAxis(shape.labels[0])] += 0.01;
  EXPECT_FALSE(quantization.Quantize(shape.mesh, charts, bent, q));
  EXPECT_NE(q.message.find("chart " + std::to_string(charts.triangleChart[0])), std::string::npos) << q.message;
}

TEST(HexPipeline, DisplacedLShape)
{
  testshapes::LabeledSurface shape = testshapes::VoxelSurface(testshapes::LVoxels(), 6);
  testshapes::Displace(shape.mesh, 1.0);
  const TetMesh tets = Tetrahedralize(shape.mesh);
  PolycubeDeformation deformation;
  PolycubeMapResult map;
  ASSERT_TRUE(deformation.Map(shape.mesh, shape.labels, tets, map)) << map.message;
  PolycubeQuantization quantization;
  quantization.SetTargetHexCount(1500);
  QuantizedPolycube q;
  ASSERT_TRUE(quantization.Quantize(shape.mesh, map, q)) << q.message;
  HexExtraction extraction;
  HexExtractionResult hexes;
  ASSERT_TRUE(extraction.Extract(map, q, hexes)) << hexes.message;
  const HexQualityStatistics stats = ComputeHexQuality(hexes.mesh);
  const HexSurfaceDistanceResult distance = ComputeHexSurfaceDistance(hexes.mesh, shape.mesh);
  std::cout << "  " << q.message << "; " << hexes.message << ", " << hexes.seconds << " s; SJ min " << stats.minimum
            << " mean " << stats.mean << ", Hausdorff " << distance.relativeHausdorff << " of the diagonal" << std::endl;
  EXPECT_EQ(stats.inverted, 0);
  EXPECT_GT(hexes.mesh.NumberOfHexes(), 1000);
  EXPECT_LT(hexes.mesh.NumberOfHexes(), 2500);
  CheckConforming(hexes.mesh);
  // The boundary quads are chords of the input surface: close, not exact.
  EXPECT_LT(distance.relativeHausdorff, 0.02);

  // Post-processing: smoothing alone, then the padding layer on the smoothed mesh, then
  // smoothing again.
  HexSmoothing smoothing;
  auto report = [&](const char* what, const HexMesh& mesh) {
    const HexQualityStatistics s = ComputeHexQuality(mesh);
    const HexSurfaceDistanceResult d = ComputeHexSurfaceDistance(mesh, shape.mesh);
    std::cout << "  " << what << ": " << mesh.NumberOfHexes() << " hexes, SJ min " << s.minimum << " mean " << s.mean
              << ", Hausdorff " << d.relativeHausdorff << std::endl;
    EXPECT_EQ(s.inverted, 0) << what;
    EXPECT_LT(d.relativeHausdorff, 0.02) << what;
    CheckConforming(mesh);
    return s;
  };
  HexMesh smoothedOnly = hexes.mesh;
  HexSmoothingResult smoothed;
  smoothing.Smooth(smoothedOnly, shape.mesh, shape.labels, &smoothed);
  const HexQualityStatistics a = report("smoothed", smoothedOnly);
  EXPECT_GE(a.minimum, stats.minimum);
  EXPECT_EQ(smoothed.minimumBefore, stats.minimum);
  EXPECT_GT(smoothed.acceptedMoves, 0);
  HexMesh padded = smoothedOnly;
  HexPaddingResult layer;
  ASSERT_TRUE(HexPadding().Pad(padded, layer)) << layer.message;
  EXPECT_EQ(layer.invertedAfter, 0);
  const HexQualityStatistics b = report("padded", padded);
  EXPECT_EQ(padded.NumberOfHexes(), hexes.mesh.NumberOfHexes() + layer.paddingHexes);
  // The boundary does not move.
  for (int v = 0; v < smoothedOnly.NumberOfPoints(); ++v) EXPECT_EQ(padded.points[v], smoothedOnly.points[v]);
  smoothing.Smooth(padded, shape.mesh, shape.labels, &smoothed);
  const HexQualityStatistics c = report("padded + smoothed", padded);
  EXPECT_GE(c.minimum, b.minimum);

  // Automatic padding on hexes that are not perfect builds both candidates and keeps the better;
  // the progress runs from 0 to 1 on the calling thread.
  HexMeshBuilder builder;
  std::vector<double> fractions;
  const std::thread::id caller = std::this_thread::get_id();
  bool otherThread = false;
  builder.SetProgressCallback([&](double f) {
    fractions.push_back(f);
    otherThread = otherThread || std::this_thread::get_id() != caller;
    return true;
  });
  HexMeshBuilderResult automatic;
  ASSERT_TRUE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, automatic)) << automatic.message;
  EXPECT_TRUE(automatic.unpaddedBuilt && automatic.paddedBuilt) << automatic.message;
  const bool globalBest = HexMeshBuilder::IsBetter(automatic.paddedQuality, automatic.unpaddedQuality) &&
    !(automatic.selectiveBuilt && HexMeshBuilder::IsBetter(automatic.selectiveQuality, automatic.paddedQuality));
  const bool selectiveBest = automatic.selectiveBuilt &&
    HexMeshBuilder::IsBetter(automatic.selectiveQuality, automatic.unpaddedQuality) &&
    HexMeshBuilder::IsBetter(automatic.selectiveQuality, automatic.paddedQuality);
  EXPECT_EQ(automatic.padded, globalBest || selectiveBest);
  EXPECT_EQ(automatic.paddedSelectively, selectiveBest);
  EXPECT_GT(automatic.smoothing.sweeps, 0);
  ASSERT_FALSE(fractions.empty());
  EXPECT_FALSE(otherThread);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GE(fractions.front(), 0.0);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  // Stopped at the first report: both candidates stop after their sweep, Build fails.
  builder.SetProgressCallback([](double) { return false; });
  HexMeshBuilderResult stopped;
  EXPECT_FALSE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, stopped));
  EXPECT_TRUE(stopped.aborted);
  EXPECT_NE(stopped.message.find("aborted"), std::string::npos) << stopped.message;
}

namespace
{
// The raw hexes of a displaced L (VoxelSurface resolution `resolution`) at about `target` hexes.
struct DisplacedLHexes
{
  testshapes::LabeledSurface shape;
  PolycubeMapResult map;
  HexExtractionResult hexes;
};

void MakeDisplacedLHexes(int resolution, int target, DisplacedLHexes& run)
{
  run.shape = testshapes::VoxelSurface(testshapes::LVoxels(), resolution);
  testshapes::Displace(run.shape.mesh, 1.0);
  const TetMesh tets = Tetrahedralize(run.shape.mesh);
  ASSERT_TRUE(PolycubeDeformation().Map(run.shape.mesh, run.shape.labels, tets, run.map)) << run.map.message;
  PolycubeQuantization quantization;
  quantization.SetTargetHexCount(target);
  QuantizedPolycube q;
  ASSERT_TRUE(quantization.Quantize(run.shape.mesh, run.map, q)) << q.message;
  ASSERT_TRUE(HexExtraction().Extract(run.map, q, run.hexes)) << run.hexes.message;
}
} // namespace

// The final fitting pass (after the optimisation) never lowers the minimum scaled Jacobian nor
// raises the largest distance to the surface, and brings the boundary closer on average; without
// it the mesh is the one the optimisation left.
TEST(HexSmoothing, FinalFittingKeepsTheMinimumAndBringsTheBoundaryCloser)
{
  DisplacedLHexes run;
  MakeDisplacedLHexes(6, 400, run);
  if (::testing::Test::HasFatalFailure()) return;
  const testshapes::LabeledSurface& shape = run.shape;
  const HexExtractionResult& hexes = run.hexes;

  auto smooth = [&](bool final, HexSmoothingResult& result) {
    HexSmoothing smoothing;
    smoothing.SetFittingTolerance(0.001); // below this coarse mesh's distance, so there is work left
    smoothing.SetFittingIterations(5);
    smoothing.SetOptimizationIterations(10);
    smoothing.SetFinalFitting(final);
    HexMesh mesh = hexes.mesh;
    smoothing.Smooth(mesh, shape.mesh, shape.labels, &result);
    return mesh;
  };
  HexSmoothingResult without, with;
  const HexMesh a = smooth(false, without);
  const HexMesh b = smooth(true, with);
  EXPECT_EQ(without.finalFittedMoves, 0);
  EXPECT_EQ(without.finalFittingSweeps, 0);
  EXPECT_EQ(with.fittedMoves, without.fittedMoves);
  EXPECT_EQ(with.optimizedMoves, without.optimizedMoves);
  const HexQualityStatistics qa = ComputeHexQuality(a), qb = ComputeHexQuality(b);
  const HexSurfaceDistanceResult da = ComputeHexSurfaceDistance(a, shape.mesh);
  const HexSurfaceDistanceResult db = ComputeHexSurfaceDistance(b, shape.mesh);
  std::cout << "  final fitting: " << with.finalFittedMoves << " moves in " << with.finalFittingSweeps
            << " sweeps; minimum " << qa.minimum << " -> " << qb.minimum << ", Hausdorff " << da.relativeHausdorff
            << " -> " << db.relativeHausdorff << ", mean distance " << da.hexToSurfaceMean << " -> "
            << db.hexToSurfaceMean << std::endl;
  EXPECT_GT(with.finalFittedMoves, 0);
  EXPECT_GE(qb.minimum, qa.minimum);
  EXPECT_EQ(qb.inverted, 0);
  EXPECT_LE(db.hausdorff, da.hausdorff + da.certifiedTolerance);
  EXPECT_LT(db.hexToSurfaceMean, da.hexToSurfaceMean);
  int moved = 0;
  for (int v = 0; v < a.NumberOfPoints(); ++v) moved += a.points[v] != b.points[v];
  EXPECT_GT(moved, 0);
  EXPECT_LE(moved, with.finalFittedMoves);
}

// A progress callback that says stop ends the smoothing after the sweep it reports; the moves
// made stay (guarded), the later passes do not run.
TEST(HexSmoothing, StopsWhenTheProgressCallbackSaysSo)
{
  DisplacedLHexes run;
  MakeDisplacedLHexes(4, 500, run);
  if (::testing::Test::HasFatalFailure()) return;
  const testshapes::LabeledSurface& shape = run.shape;
  const HexExtractionResult& hexes = run.hexes;
  const HexQualityStatistics before = ComputeHexQuality(hexes.mesh);

  HexSmoothing smoothing;
  int calls = 0;
  smoothing.SetProgressCallback([&](double) {
    ++calls;
    return false;
  });
  HexMesh mesh = hexes.mesh;
  HexSmoothingResult result;
  smoothing.Smooth(mesh, shape.mesh, shape.labels, &result);
  EXPECT_TRUE(result.aborted);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(result.sweeps, 1);
  EXPECT_EQ(result.fittingSweeps, 0);
  EXPECT_EQ(result.optimizationSweeps, 0);
  EXPECT_GE(ComputeHexQuality(mesh).minimum, before.minimum);

  // Without a callback (or one that never says stop) every pass runs.
  HexMesh full = hexes.mesh;
  HexSmoothingResult complete;
  HexSmoothing().Smooth(full, shape.mesh, shape.labels, &complete);
  EXPECT_FALSE(complete.aborted);
  EXPECT_GT(complete.optimizationSweeps, 0);
}

// The inversion repair: extra worst-hex sweeps only while hexes are still inverted after the
// regular ones, and only within two vertex rings of them. A tangle in an exact cube's grid that
// one regular sweep cannot undo: the repair undoes it, leaves every vertex away from it where
// the regular sweep put it, and does nothing on a mesh the regular sweeps leave untangled.
TEST(HexSmoothing, InversionRepairWorksOnlyAroundHexesLeftInverted)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::Cube(2), 4.0, run); // 8 x 8 x 8 unit hexes
  HexMesh tangled = run.hexes.mesh;
  // Interior grid points (1..7 on each axis): pull a 2 x 2 x 2 block through its +x neighbours.
  const std::map<std::array<long, 3>, int> index = GridIndex(tangled);
  const double cell = (tangled.points[index.at({ 1, 0, 0 })] - tangled.points[index.at({ 0, 0, 0 })]).norm();
  for (long x : { 3L, 4L })
    for (long y : { 3L, 4L })
      for (long z : { 3L, 4L }) tangled.points[index.at({ x, y, z })].x() += 2.0 * cell;
  // And every interior point off its grid position a little, so that sweeps over the whole mesh
  // would move every vertex.
  for (const auto& [g, v] : index)
  {
    if (std::min({ g[0], g[1], g[2] }) < 1 || std::max({ g[0], g[1], g[2] }) > 7) continue;
    const double phase = 0.7 * g[0] + 1.3 * g[1] + 2.1 * g[2];
    tangled.points[v] += 0.08 * cell * Eigen::Vector3d(std::sin(phase), std::cos(1.7 * phase), std::sin(2.3 * phase));
  }
  ASSERT_GT(ComputeHexQuality(tangled).inverted, 0);

  auto smooth = [&](const HexMesh& input, int repairSweeps, HexSmoothingResult& result) {
    HexSmoothing smoothing;
    smoothing.SetIterations(0);
    smoothing.SetOptimizationIterations(1);
    smoothing.SetInversionRepairIterations(repairSweeps);
    HexMesh mesh = input;
    smoothing.Smooth(mesh, run.shape.mesh, run.shape.labels, &result);
    return mesh;
  };
  HexSmoothingResult plain, repaired;
  const HexMesh withoutRepair = smooth(tangled, 0, plain);
  const HexMesh withRepair = smooth(tangled, 30, repaired);
  std::vector<double> quality;
  const HexQualityStatistics left = ComputeHexQuality(withoutRepair, &quality);
  ASSERT_GT(left.inverted, 0) << "one regular sweep undid the tangle: the test needs a harder one";
  EXPECT_EQ(plain.inversionRepairs, 0);
  EXPECT_EQ(plain.inversionRepairSweeps, 0);
  EXPECT_EQ(ComputeHexQuality(withRepair).inverted, 0);
  EXPECT_EQ(repaired.inversionRepairs, 1);
  EXPECT_GT(repaired.inversionRepairSweeps, 0);
  EXPECT_EQ(repaired.optimizationSweeps, 1 + repaired.inversionRepairSweeps);
  EXPECT_GE(repaired.minimumAfter, plain.minimumAfter);
  // Vertices farther than two rings of hexes from the hexes the regular sweep left inverted stay.
  std::vector<char> near(withoutRepair.NumberOfPoints(), 0);
  for (int h = 0; h < withoutRepair.NumberOfHexes(); ++h)
    if (quality[h] <= 0.0)
      for (int v : withoutRepair.hexes[h]) near[v] = 1;
  for (int ring = 0; ring < 2; ++ring)
  {
    std::vector<char> grown = near;
    for (const Hex& hex : withoutRepair.hexes)
      if (std::any_of(hex.begin(), hex.end(), [&](int v) { return near[v] != 0; }))
        for (int v : hex) grown[v] = 1;
    near.swap(grown);
  }
  // (Every repair sweep works around the hexes inverted at its start; here they stay within the
  // first sweep's region.) Regular sweeps instead of the repair move vertices far from it too.
  HexSmoothing global;
  global.SetIterations(0);
  global.SetOptimizationIterations(1 + repaired.inversionRepairSweeps);
  global.SetInversionRepairIterations(0);
  HexMesh globallySmoothed = tangled;
  global.Smooth(globallySmoothed, run.shape.mesh, run.shape.labels);
  int far = 0, moved = 0, movedFar = 0, movedFarGlobally = 0;
  for (int v = 0; v < withRepair.NumberOfPoints(); ++v)
  {
    const bool same = withRepair.points[v] == withoutRepair.points[v];
    far += !near[v];
    movedFar += !near[v] && !same;
    movedFarGlobally += !near[v] && globallySmoothed.points[v] != withoutRepair.points[v];
    moved += !same;
  }
  std::cout << "  repair: " << repaired.inversionRepairSweeps << " sweeps moved " << moved << " vertices, " << movedFar
            << " of the " << far << " away from the inverted hexes (regular sweeps: " << movedFarGlobally << ")"
            << std::endl;
  EXPECT_GT(moved, 0);
  EXPECT_EQ(movedFar, 0);
  EXPECT_GT(movedFarGlobally, far / 4);

  // A mesh the regular sweeps leave without inverted hexes: the repair does not run.
  HexSmoothingResult a, b;
  const HexMesh gridA = smooth(run.hexes.mesh, 0, a);
  const HexMesh gridB = smooth(run.hexes.mesh, 30, b);
  EXPECT_EQ(b.inversionRepairSweeps, 0);
  EXPECT_EQ(gridA.points, gridB.points);
}

// The sheet of interior vertices one layer above the bottom face, pushed 1.5 cells through it:
// the repair, whose moves may not lower the minimum of a vertex's hexes, leaves 13 of the 64
// inverted hexes (moving one vertex of the sheet up opens its hexes below and closes those
// beside it). The untangling's sweeps, which take the least corner energy whatever the minimum
// does, lift the sheet back.
TEST(HexSmoothing, UntanglingLiftsASheetPushedThroughTheBoundary)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::Cube(2), 4.0, run); // 8 x 8 x 8 unit hexes
  HexMesh tangled = run.hexes.mesh;
  const std::map<std::array<long, 3>, int> index = GridIndex(tangled);
  const Eigen::Vector3d bottom = tangled.points[index.at({ 0, 0, 0 })];
  const double cell = (tangled.points[index.at({ 1, 0, 0 })] - bottom).norm();
  for (long x = 1; x <= 7; ++x)
    for (long y = 1; y <= 7; ++y) tangled.points[index.at({ x, y, 1 })].z() = bottom.z() - 1.5 * cell;
  const HexQualityStatistics start = ComputeHexQuality(tangled);
  ASSERT_GE(start.inverted, 36);

  HexSmoothing smoothing;
  smoothing.SetIterations(0);
  smoothing.SetOptimizationIterations(1);
  HexSmoothingResult result;
  HexMesh mesh = tangled;
  smoothing.Smooth(mesh, run.shape.mesh, run.shape.labels, &result);
  const HexQualityStatistics end = ComputeHexQuality(mesh);
  std::cout << "  " << start.inverted << " inverted hexes; the repair's " << result.inversionRepairSweeps
            << " sweeps leave " << result.untangledHexes << ", which " << result.untangleSweeps
            << " untangling sweeps remove; minimum " << end.minimum << std::endl;
  EXPECT_EQ(result.inversionRepairs, 1);
  EXPECT_GT(result.untangledHexes, 0) << "the repair alone undid the tangle: the test needs a harder one";
  EXPECT_GT(result.untangleSweeps, 0);
  EXPECT_EQ(end.inverted, 0);
  EXPECT_GT(end.minimum, 0.1);
  // Without the repair (and so without the untangling) the sheet stays inverted.
  smoothing.SetInversionRepairIterations(0);
  HexSmoothingResult plain;
  HexMesh unrepaired = tangled;
  smoothing.Smooth(unrepaired, run.shape.mesh, run.shape.labels, &plain);
  EXPECT_GT(ComputeHexQuality(unrepaired).inverted, 0);
  EXPECT_EQ(plain.untangleSweeps, 0);
}

// A polycube corner that lies on a straight line with its two crease neighbours (as where the
// surface's boundary runs straight on through a corner that the polycube turns) leaves its hex
// with two collinear edges; no vertex but the corner can open it. The corner pass slides the
// corner on the surface and opens it without lowering any other hex; turned off it changes
// nothing.
TEST(HexSmoothing, CornerPassOpensACornerOnAStraightLine)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::Cube(2), 4.0, run); // 8 x 8 x 8 unit hexes
  HexMesh flat = run.hexes.mesh;
  const std::map<std::array<long, 3>, int> index = GridIndex(flat);
  const int corner = index.at({ 0, 0, 0 });
  const Eigen::Vector3d alongY = flat.points[index.at({ 0, 1, 0 })], alongZ = flat.points[index.at({ 0, 0, 1 })];
  flat.points[corner] = 0.5 * (alongY + alongZ); // on the face x = 0, in line with both neighbours
  std::vector<double> before;
  const HexQualityStatistics start = ComputeHexQuality(flat, &before);
  ASSERT_LT(start.minimum, 1e-6);

  HexSmoothing smoothing;
  smoothing.SetFittingTolerance(0.05); // the corner starts this far from the cube's corner
  HexSmoothingResult result;
  HexMesh opened = flat;
  smoothing.SmoothCorners(opened, run.shape.mesh, run.shape.labels, &result);
  std::vector<double> after;
  const HexQualityStatistics end = ComputeHexQuality(opened, &after);
  std::cout << "  corner pass: " << result.cornerPassMoves << " moves (" << result.movedCorners << " of corners) in "
            << result.cornerPassSweeps << " sweeps; minimum " << start.minimum << " -> " << end.minimum << std::endl;
  EXPECT_GT(result.movedCorners, 0);
  EXPECT_EQ(end.inverted, 0);
  EXPECT_GT(end.minimum, 0.3);
  for (size_t h = 0; h < after.size(); ++h) EXPECT_GE(after[h], std::min(before[h], end.minimum) - 1e-12) << h;
  // Every point stays in the cube.
  Eigen::Vector3d low = run.hexes.mesh.points[0], high = low;
  for (const Eigen::Vector3d& p : run.hexes.mesh.points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  for (const Eigen::Vector3d& p : opened.points)
  {
    EXPECT_TRUE((p.array() >= low.array() - 1e-9).all() && (p.array() <= high.array() + 1e-9).all()) << p.transpose();
  }

  smoothing.SetCornerOptimization(false);
  HexMesh unchanged = flat;
  smoothing.SmoothCorners(unchanged, run.shape.mesh, run.shape.labels, &result);
  EXPECT_EQ(unchanged.points, flat.points);
}

TEST(HexPostProcessing, ExactShapesStayPerfect)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::LShape(), 2.0, run);
  HexMesh mesh = run.hexes.mesh;
  const int boundaryQuads = CheckConforming(mesh);
  ASSERT_EQ(boundaryQuads, run.shape.truth.numberOfSquares * 4);
  // Smoothing a uniform grid keeps it (every vertex is the average of its neighbours).
  HexSmoothing smoothing;
  HexSmoothingResult smoothed;
  smoothing.Smooth(mesh, run.shape.mesh, run.shape.labels, &smoothed);
  EXPECT_NEAR(smoothed.minimumAfter, 1.0, 1e-9);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    EXPECT_LT((mesh.points[v] - run.hexes.mesh.points[v]).norm(), 1e-12);
  }
  // Corners are the V3 and V5 corners. Interior: lattice points strictly inside the L polygon
  // (0,0)-(4,0)-(4,2)-(2,2)-(2,4)-(0,4) at z = 1: 5. Crease vertices: s - 1 inside each unit
  // crease edge plus the unit grid points where a crease passes straight (degree 2).
  const polycube::testing::PolycubeTruth& truth = run.shape.truth;
  EXPECT_EQ(smoothed.cornerVertices, truth.nV3 + truth.nV5);
  EXPECT_EQ(smoothed.interiorVertices, 5);
  int cornerDegrees = 0;
  for (int v : truth.cornerVertices) cornerDegrees += truth.cornerConnectivity[v];
  const int passing = (2 * truth.numberOfCreaseEdges - cornerDegrees) / 2;
  EXPECT_EQ(smoothed.creaseVertices, truth.numberOfCreaseEdges * (2 - 1) + passing);
}

// The padding layer of an exact L (identity map, scale 2, perfect cubes of edge 1/2): one hex per
// boundary quad, the surface unchanged, every inner vertex offset inward by the thickness times
// the edge length along each outward normal of its quads (so 0.3 grid cells inside every face it
// belongs to, as its polycube point says), and no hex with more than one boundary face.
TEST(HexPostProcessing, PaddingLayerOfAnExactShape)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::LShape(), 2.0, run);
  const int boundaryQuads = CheckConforming(run.hexes.mesh);
  HexMesh mesh = run.hexes.mesh;
  HexPadding padding;
  EXPECT_DOUBLE_EQ(padding.GetThickness(), 0.3);
  HexPaddingResult padded;
  ASSERT_TRUE(padding.Pad(mesh, padded)) << padded.message;
  EXPECT_EQ(padded.paddingHexes, boundaryQuads);
  EXPECT_EQ(padded.shortenedCopies, 0);
  EXPECT_EQ(padded.invertedAfter, 0);
  EXPECT_EQ(mesh.NumberOfHexes(), run.hexes.mesh.NumberOfHexes() + boundaryQuads);
  EXPECT_EQ(CheckConforming(mesh), boundaryQuads);
  EXPECT_LT(ComputeHexSurfaceDistance(mesh, run.shape.mesh, 2).hausdorff, 1e-9);
  // Boundary faces per hex.
  std::vector<int> owner;
  const std::vector<Quad> quads = mesh.BoundaryQuads(&owner);
  std::vector<int> faces(mesh.NumberOfHexes(), 0);
  for (int h : owner) ++faces[h];
  EXPECT_EQ(*std::max_element(faces.begin(), faces.end()), 1);
  // The identity map: positions are the polycube points (grid units of 1/2), and the inner
  // vertices sit 0.3 grid cells inside every face they belong to.
  int inner = 0;
  for (int v = run.hexes.mesh.NumberOfPoints(); v < mesh.NumberOfPoints(); ++v, ++inner)
  {
    const Eigen::Vector3d g = mesh.polycubePoints[v];
    EXPECT_LT((mesh.points[v] - 0.5 * g).norm(), 1e-9);
    for (int d = 0; d < 3; ++d)
    {
      const double fraction = std::abs(g[d] - std::round(g[d]));
      EXPECT_TRUE(fraction < 1e-12 || std::abs(fraction - 0.3) < 1e-12) << v;
    }
  }
  EXPECT_GT(inner, 0);
  // The layer's prisms at edges and corners: no hex inverted, the worst at a convex corner
  // (1/sqrt(3) at its outer corner) or at the concave edge.
  const HexQualityStatistics stats = ComputeHexQuality(mesh);
  EXPECT_EQ(stats.inverted, 0);
  EXPECT_GT(stats.minimum, 0.3);
  std::cout << "  padded L at scale 2: " << mesh.NumberOfHexes() << " hexes, SJ min " << stats.minimum << " mean "
            << stats.mean << std::endl;
  // A copy that would invert a hex moves back towards its vertex: a thickness of 3 edges pushes
  // the copies through the L's one-cell-thick parts, and halving brings them back.
  HexMesh thick = run.hexes.mesh;
  padding.SetThickness(3.0);
  ASSERT_TRUE(padding.Pad(thick, padded)) << padded.message;
  EXPECT_GT(padded.shortenedCopies, 0);
  EXPECT_EQ(padded.invertedAfter, ComputeHexQuality(thick).inverted);
  // No boundary, no layer; the mesh is left as it was.
  HexMesh empty;
  EXPECT_FALSE(HexPadding().Pad(empty, padded));
  EXPECT_NE(padded.message.find("no boundary"), std::string::npos) << padded.message;
}

// A polycube edge on a smooth part of the surface: a 2 x 2 x 2 box whose +X/+Z edge is rounded
// into a fillet of radius 0.8, labelled as the exact box (so the polycube edge runs along the
// middle of the fillet, where the surface is smooth). Without padding, the hexes along that edge
// have two faces on nearly the same plane and no smoothing move opens them; the padding layer
// gives each of them one face on the boundary and an interior vertex to move.
TEST(HexMeshBuilder, PaddingOpensTheHexesOfAPolycubeEdgeOnAFillet)
{
  ExactPolycube shape;
  std::string reason;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(2), 12, shape, &reason)) << reason;
  const double radius = 0.8, inner = 2.0 - radius;
  // The square [inner, 2]^2 of the xz-plane onto the quarter disc (each point scaled by its
  // max-norm over its 2-norm), so the +X and +Z faces there go onto the arc and the -Y and +Y
  // faces stay planar.
  for (Vec3& p : shape.mesh.MutablePoints())
  {
    if (p.x() <= inner || p.z() <= inner) continue;
    const Eigen::Vector2d d(p.x() - inner, p.z() - inner);
    const Eigen::Vector2d rounded = Eigen::Vector2d(inner, inner) + d * (d.cwiseAbs().maxCoeff() / d.norm());
    p.x() = rounded.x();
    p.z() = rounded.y();
  }
  const TetMesh tets = Tetrahedralize(shape.mesh);
  PolycubeMapResult map;
  ASSERT_TRUE(PolycubeDeformation().Map(shape.mesh, shape.labels, tets, map)) << map.message;
  PolycubeQuantization quantization;
  quantization.SetTargetHexCount(1500);
  QuantizedPolycube q;
  ASSERT_TRUE(quantization.Quantize(shape.mesh, map, q)) << q.message;
  // The hexes within one cell of the polycube edge (grid x and z both within 1 of their maximum),
  // away from its two ends (y within one cell of the -Y or +Y face): at the ends three boundary
  // vertices of a hex lie on the flat face's rounded profile, which bounds its quality the same
  // with and without padding.
  auto edgeMinimum = [](const HexMesh& mesh) {
    double top[3] = { -1e300, -1e300, -1e300 };
    for (const Eigen::Vector3d& g : mesh.polycubePoints)
      for (int d = 0; d < 3; ++d) top[d] = std::max(top[d], g[d]);
    double worst = 1e300;
    int count = 0;
    for (int h = 0; h < mesh.NumberOfHexes(); ++h)
    {
      const bool nearEdge = std::any_of(mesh.hexes[h].begin(), mesh.hexes[h].end(), [&](int v) {
        const Eigen::Vector3d& g = mesh.polycubePoints[v];
        return g.x() >= top[0] - 1.0 && g.z() >= top[2] - 1.0;
      });
      const bool nearEnd = std::any_of(mesh.hexes[h].begin(), mesh.hexes[h].end(), [&](int v) {
        const double y = mesh.polycubePoints[v].y();
        return y < 1.0 || y > top[1] - 1.0;
      });
      if (!nearEdge || nearEnd) continue;
      worst = std::min(worst, HexScaledJacobian(mesh, h));
      ++count;
    }
    EXPECT_GT(count, 0);
    return worst;
  };
  HexMeshBuilder builder;
  HexMeshBuilderResult off, on, automatic;
  builder.SetPaddingMode(PaddingMode::Off);
  ASSERT_TRUE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, off)) << off.message;
  builder.SetPaddingMode(PaddingMode::On);
  ASSERT_TRUE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, on)) << on.message;
  builder.SetPaddingMode(PaddingMode::Automatic);
  ASSERT_TRUE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, automatic)) << automatic.message;
  const double withoutPadding = edgeMinimum(off.extraction.mesh), withPadding = edgeMinimum(on.extraction.mesh);
  std::cout << "  filleted box: " << off.extraction.mesh.NumberOfHexes() << " hexes, edge minimum " << withoutPadding
            << " (mesh " << off.unpaddedQuality.minimum << "); padded " << on.extraction.mesh.NumberOfHexes()
            << " hexes, edge minimum " << withPadding << " (mesh " << on.paddedQuality.minimum << ")" << std::endl;
  EXPECT_LT(withoutPadding, 0.3);
  EXPECT_GT(withPadding, 0.3);
  EXPECT_EQ(on.paddedQuality.inverted, 0);
  EXPECT_GT(on.paddedQuality.minimum, off.unpaddedQuality.minimum);
  EXPECT_TRUE(automatic.padded) << automatic.message;
  EXPECT_LT(automatic.distance.relativeHausdorff, 0.01);

  // Selective padding pads the two charts of the fillet (+X and +Z) and leaves the sharp edges'
  // hexes as they were: the fillet's hexes open up as with the full layer, with fewer hexes.
  HexMeshBuilderResult selective;
  builder.SetPaddingMode(PaddingMode::Selective);
  ASSERT_TRUE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, selective)) << selective.message;
  EXPECT_TRUE(selective.padded && selective.paddedSelectively) << selective.message;
  EXPECT_EQ(selective.selection.charts, 6);
  EXPECT_EQ(selective.selection.smoothCharts, 2);
  EXPECT_EQ(selective.selection.selectedCharts, 2);
  const double selectivePadding = edgeMinimum(selective.extraction.mesh);
  std::cout << "  selectively padded " << selective.extraction.mesh.NumberOfHexes() << " hexes, edge minimum "
            << selectivePadding << " (mesh " << selective.selectiveQuality.minimum << " / " << selective.selectiveQuality.mean
            << "; full layer mean " << on.paddedQuality.mean << ")" << std::endl;
  EXPECT_GT(selectivePadding, 0.3);
  EXPECT_EQ(selective.selectiveQuality.inverted, 0);
  EXPECT_GT(selective.selectiveQuality.minimum, off.unpaddedQuality.minimum);
  EXPECT_LT(selective.extraction.paddingHexes, on.extraction.paddingHexes);
  EXPECT_GT(selective.selectiveQuality.mean, on.paddedQuality.mean);
  // Automatic mode builds both layers at both thicknesses and keeps the best by minimum.
  EXPECT_TRUE(automatic.selectiveBuilt);
  ASSERT_EQ(automatic.paddingCandidates.size(), 4u);
  double best = automatic.unpaddedQuality.minimum;
  int thick = 0;
  for (const HexPaddingCandidate& candidate : automatic.paddingCandidates)
  {
    EXPECT_TRUE(candidate.built) << candidate.message;
    best = std::max(best, candidate.quality.minimum);
    thick += candidate.thickness == builder.GetSecondPaddingThickness();
    std::cout << "  automatic candidate: " << (candidate.selective ? "selective" : "full") << " layer "
              << candidate.thickness << " thick, min " << candidate.quality.minimum << std::endl;
  }
  EXPECT_EQ(thick, 2);
  const double kept = ComputeHexQuality(automatic.extraction.mesh).minimum;
  EXPECT_NEAR(kept, best, 1e-12);
  EXPECT_GT(automatic.paddingThickness, 0.0);

  // The candidates are built in parallel; on one thread the result is the same, point for point.
  HexMeshBuilderResult serial;
  builder.SetPaddingMode(PaddingMode::Automatic);
  builder.SetNumberOfThreads(1);
  ASSERT_TRUE(builder.Build(map.mesh, map.points, q, shape.mesh, shape.labels, serial)) << serial.message;
  ASSERT_EQ(serial.extraction.mesh.points.size(), automatic.extraction.mesh.points.size());
  EXPECT_EQ(serial.paddingThickness, automatic.paddingThickness);
  EXPECT_EQ(serial.paddedSelectively, automatic.paddedSelectively);
  for (size_t v = 0; v < serial.extraction.mesh.points.size(); ++v)
  {
    ASSERT_EQ(serial.extraction.mesh.points[v], automatic.extraction.mesh.points[v]) << "vertex " << v;
  }
}

// The selection of selective padding on an exact L (scale 2, one voxel thick) whose convex
// vertical edge between the +X face and the inner +Y face is chamfered by half a cell, so that the
// two quads across it are coplanar: those two charts have a smooth polycube edge, and the inner
// +X face joins them across the concave edge (a layer cannot end there). The layer ends at the
// convex edges around the three charts: 12 padding hexes and 16 side faces on the boundary, and
// the copy of a vertex on the border lies on the unpadded chart.
TEST(HexPostProcessing, SelectivePaddingEndsAtConvexEdgesOnly)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::LShape(), 2.0, run);
  HexMesh mesh = run.hexes.mesh;
  const int boundaryQuads = CheckConforming(mesh);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d& g = mesh.polycubePoints[v];
    if (std::abs(g.x() - 4.0) < 1e-9 && std::abs(g.y() - 2.0) < 1e-9) mesh.points[v] -= Eigen::Vector3d(0.25, 0.25, 0.0);
  }
  const HexPaddingSelection selection = SelectPaddedQuads(mesh, 40.0);
  EXPECT_EQ(selection.charts, 8);
  EXPECT_EQ(selection.smoothCharts, 2);
  EXPECT_EQ(selection.selectedCharts, 3);
  EXPECT_EQ(selection.smoothEdgeSegments, 2); // the chamfered edge, two cells high
  const std::vector<Quad> quads = mesh.BoundaryQuads();
  ASSERT_EQ(selection.selected.size(), quads.size());
  const std::vector<int> labels = BoundaryQuadLabels(mesh, quads);
  int selectedQuads = 0;
  for (size_t i = 0; i < quads.size(); ++i)
  {
    if (!selection.selected[i]) continue;
    ++selectedQuads;
    EXPECT_TRUE(labels[i] == 0 || labels[i] == 2) << "quad " << i << " label " << labels[i];
  }
  EXPECT_EQ(selectedQuads, 12);

  HexMesh padded = mesh;
  HexPaddingResult layer;
  ASSERT_TRUE(HexPadding().Pad(padded, layer, selection.selected)) << layer.message;
  EXPECT_EQ(layer.paddingHexes, 12);
  EXPECT_EQ(padded.NumberOfHexes(), mesh.NumberOfHexes() + 12);
  EXPECT_EQ(CheckConforming(padded), boundaryQuads + 16);
  // The vertex at grid (4, 0, 1), on the border between the padded +X face and the unpadded -Y
  // face: its copy goes 0.3 cells along -X only, onto the -Y plane.
  bool found = false;
  for (int v = mesh.NumberOfPoints(); v < padded.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d& g = padded.polycubePoints[v];
    if (std::abs(g.y()) < 1e-12 && std::abs(g.z() - 1.0) < 1e-12 && std::abs(g.x() - 3.7) < 1e-12) found = true;
  }
  EXPECT_TRUE(found);
  // Every chart selected: the same as the full layer.
  std::vector<char> all(quads.size(), 1);
  HexMesh full = run.hexes.mesh, everyChart = run.hexes.mesh;
  HexPaddingResult fullLayer, everyLayer;
  ASSERT_TRUE(HexPadding().Pad(full, fullLayer));
  ASSERT_TRUE(HexPadding().Pad(everyChart, everyLayer, all));
  EXPECT_EQ(full.hexes, everyChart.hexes);
  // Nothing selected (or a selection of the wrong size): no layer, the mesh unchanged.
  HexMesh unchanged = mesh;
  EXPECT_FALSE(HexPadding().Pad(unchanged, layer, std::vector<char>(quads.size(), 0)));
  EXPECT_FALSE(HexPadding().Pad(unchanged, layer, std::vector<char>(3, 1)));
  EXPECT_EQ(unchanged.hexes, mesh.hexes);
  EXPECT_EQ(unchanged.NumberOfPoints(), mesh.NumberOfPoints());
  // An exact L has no smooth polycube edge.
  EXPECT_TRUE(SelectPaddedQuads(run.hexes.mesh, 40.0).None());
}

// Automatic padding keeps the better mesh: on an exact L (perfect cubes) that is the unpadded
// one, and the padded one is not even built (nothing beats perfect; the forced padded mesh is
// worse); On and Off force the choice.
TEST(HexMeshBuilder, AutomaticPaddingKeepsTheBetterMesh)
{
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::LShape(), 2.0, run);
  HexMeshBuilder builder;
  HexMeshBuilderResult automatic, on, off;
  ASSERT_TRUE(builder.Build(run.tets, run.tets.points, run.quantized, run.shape.mesh, run.shape.labels, automatic))
    << automatic.message;
  EXPECT_TRUE(automatic.unpaddedBuilt);
  EXPECT_FALSE(automatic.paddedBuilt);
  EXPECT_FALSE(automatic.padded);
  EXPECT_NE(automatic.message.find("already perfect"), std::string::npos) << automatic.message;
  EXPECT_NEAR(automatic.unpaddedQuality.minimum, 1.0, 1e-9);
  EXPECT_EQ(automatic.extraction.mesh.NumberOfHexes(), run.hexes.mesh.NumberOfHexes());
  builder.SetPaddingMode(PaddingMode::On);
  ASSERT_TRUE(builder.Build(run.tets, run.tets.points, run.quantized, run.shape.mesh, run.shape.labels, on));
  EXPECT_TRUE(on.padded);
  EXPECT_TRUE(on.unpaddedBuilt); // the padded mesh is made from it
  EXPECT_LT(on.paddedQuality.minimum, 0.9);
  EXPECT_EQ(on.extraction.mesh.NumberOfHexes(), run.hexes.mesh.NumberOfHexes() + on.extraction.paddingHexes);
  builder.SetPaddingMode(PaddingMode::Off);
  ASSERT_TRUE(builder.Build(run.tets, run.tets.points, run.quantized, run.shape.mesh, run.shape.labels, off));
  EXPECT_FALSE(off.padded);
  EXPECT_FALSE(off.paddedBuilt);
  // Fewer inverted hexes win over a higher minimum.
  HexQualityStatistics a, b;
  a.inverted = 0;
  a.minimum = 0.01;
  b.inverted = 1;
  b.minimum = -0.001;
  EXPECT_TRUE(HexMeshBuilder::IsBetter(a, b));
  b.inverted = 0;
  b.minimum = 0.5;
  EXPECT_FALSE(HexMeshBuilder::IsBetter(a, b));
  // With a distance gate, a mesh within it beats a better-shaped one outside it; without a
  // gate (0) the shape decides; an uncertified distance counts with its uncertainty.
  HexSurfaceDistanceResult near, far;
  near.relativeHausdorff = 0.008;
  near.certified = true;
  far.relativeHausdorff = 0.012;
  far.certified = true;
  EXPECT_TRUE(HexMeshBuilder::IsBetter(a, near, b, far, 0.01));
  EXPECT_FALSE(HexMeshBuilder::IsBetter(b, far, a, near, 0.01));
  EXPECT_FALSE(HexMeshBuilder::IsBetter(a, near, b, far, 0.0));
  near.certified = false;
  near.relativeCertifiedTolerance = 0.003;
  EXPECT_DOUBLE_EQ(HexMeshBuilder::HausdorffBound(near), 0.011);
  EXPECT_FALSE(HexMeshBuilder::IsBetter(a, near, b, far, 0.01));
  b.inverted = 1;
  EXPECT_TRUE(HexMeshBuilder::IsBetter(a, far, b, near, 0.01));
}
