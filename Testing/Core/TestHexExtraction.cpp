// Tests of quantisation, hex extraction, hex quality, padding, smoothing and surface distance.
#include "DeformationTestShapes.h"
#include "PolycubeGenerator.h"

#include "Charts.h"
#include "HexExtraction.h"
#include "HexMesh.h"
#include "HexQuality.h"
#include "HexSurfaceDistance.h"
#include "Labels.h"
#include "PolycubeDeformation.h"
#include "PolycubeQuantization.h"
#include "Tetrahedralizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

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
  // Extraction produces the VTK order: a unit cube at scale 1 is exactly `cube`.
  IdentityRun run;
  RunIdentity(polycube::testing::shapes::Cube(1), 1.0, run);
  ASSERT_EQ(run.hexes.mesh.NumberOfHexes(), 1);
  for (int k = 0; k < 8; ++k)
  {
    EXPECT_LT((run.hexes.mesh.points[run.hexes.mesh.hexes[0][k]] - cube[k]).norm(), 1e-12) << k;
  }
}

TEST(HexExtraction, ExactCube) { CheckExactShape("cube", polycube::testing::shapes::Cube(2)); }
TEST(HexExtraction, ExactLShape) { CheckExactShape("L", polycube::testing::shapes::LShape()); }
TEST(HexExtraction, ExactPlus) { CheckExactShape("plus", polycube::testing::shapes::Plus()); }
TEST(HexExtraction, ExactStaircase) { CheckExactShape("staircase", polycube::testing::shapes::Staircase()); }
TEST(HexExtraction, ExactRing) { CheckExactShape("ring", polycube::testing::shapes::Ring()); }
TEST(HexExtraction, ExactDoubleRing) { CheckExactShape("double ring", polycube::testing::shapes::DoubleRing()); }
TEST(HexExtraction, ExactCubeWithTunnel) { CheckExactShape("tunnel", polycube::testing::shapes::CubeWithTunnel()); }
