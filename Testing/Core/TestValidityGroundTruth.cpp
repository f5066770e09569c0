// The validity checker against the quad-mesh ground truth of exact voxel polycubes (the
// generator never looks at triangle angles), exact and smoothly displaced.
#include "PolycubeGenerator.h"
#include "ValidityChecker.h"
#include "ValidityTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <tuple>

using namespace polycube;
using polycube::testing::ExactPolycube;
using polycube::testing::Voxel;

namespace
{
// Displacement amplitude in voxel units (the checker also passes at 0.35, checked by hand).
constexpr double Amplitude = 0.15;

using LoopKey = std::array<int, 6>; // label, delta, nT1..nT4

std::vector<LoopKey> LoopKeys(const ValidityReport& r)
{
  std::vector<LoopKey> keys;
  for (const BoundaryLoop& l : r.loops)
  {
    keys.push_back({ l.label, l.delta, l.nT[1], l.nT[2], l.nT[3], l.nT[4] });
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<LoopKey> LoopKeys(const polycube::testing::PolycubeTruth& truth)
{
  std::vector<LoopKey> keys;
  for (const polycube::testing::LoopTruth& l : truth.loops)
  {
    keys.push_back({ l.label, l.delta, l.nT[1], l.nT[2], l.nT[3], l.nT[4] });
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

// Every count of the report equals the truth, and the theorem holds.
void ExpectMatchesTruth(const ExactPolycube& pc, const ValidityReport& r)
{
  const polycube::testing::PolycubeTruth& truth = pc.truth;
  EXPECT_EQ(r.genus, truth.genus);
  EXPECT_EQ(r.numberOfCharts, truth.numberOfCharts);
  EXPECT_EQ(r.nV3, truth.nV3);
  EXPECT_EQ(r.nV5, truth.nV5);
  EXPECT_EQ(r.nV6, truth.nV6);
  for (int c : { 3, 4, 6 })
  {
    EXPECT_EQ(r.nV6ByConnectivity[c], truth.nV6ByConnectivity[c]) << "V6 of connectivity " << c;
  }
  EXPECT_EQ(r.nErrorVertices, 0);
  EXPECT_EQ(r.numberOfCorners, static_cast<int>(truth.cornerVertices.size()));
  int mismatches = 0;
  for (int v = 0; v < pc.mesh.NumberOfPoints(); ++v)
  {
    if (r.cornerType[v] != truth.cornerType[v] || r.cornerConnectivity[v] != truth.cornerConnectivity[v])
    {
      if (++mismatches <= 3)
      {
        ADD_FAILURE() << "vertex " << v << ": V" << r.cornerType[v] << "/" << r.cornerConnectivity[v]
                      << " instead of V" << truth.cornerType[v] << "/" << truth.cornerConnectivity[v];
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Same partition of the triangles into charts.
  std::map<int, int> toTruth;
  bool samePartition = true;
  for (int t = 0; t < pc.mesh.NumberOfTriangles(); ++t)
  {
    auto it = toTruth.emplace(r.charts.triangleChart[t], truth.triangleChart[t]).first;
    samePartition = samePartition && it->second == truth.triangleChart[t];
  }
  EXPECT_TRUE(samePartition);
  EXPECT_EQ(LoopKeys(r), LoopKeys(truth));
  EXPECT_EQ(r.nTurningPoints, 0);
  EXPECT_TRUE(r.condition1);
  EXPECT_TRUE(r.condition2);
  EXPECT_TRUE(r.condition3);
  EXPECT_TRUE(r.enhancedValid);
  EXPECT_EQ(r.validityEnergy, 0);
  // Traditional validity fails exactly at V6 corners on these shapes.
  if (truth.nV6 > 0)
  {
    EXPECT_FALSE(r.traditionalValid);
    EXPECT_GE(r.nCornersNot3Connected, truth.nV6ByConnectivity[4] + truth.nV6ByConnectivity[6]);
  }
  if (r.traditionalValid)
  {
    EXPECT_EQ(truth.nV6, 0);
  }
  polycube::testing::ExpectConsistentReport(pc.mesh, r);
}

// Exact, then displaced by 0.15 voxel units (labels kept), at subdivisions 1 and 2.
void CheckShape(ValidityChecker& checker, const std::vector<Voxel>& voxels, const std::string& name, unsigned seed,
  const std::function<void(const ExactPolycube&, const ValidityReport&)>& extra = nullptr)
{
  for (int subdivisions = 1; subdivisions <= 2; ++subdivisions)
  {
    ExactPolycube pc;
    std::string reason;
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, subdivisions, pc, &reason)) << name << ": " << reason;
    for (int displaced = 0; displaced < 2; ++displaced)
    {
      SCOPED_TRACE(name + " subdivisions " + std::to_string(subdivisions) + (displaced ? " displaced" : " exact"));
      if (displaced)
      {
        polycube::testing::DisplaceSmoothly(pc.mesh, Amplitude, seed);
      }
      // The general-valence option must not change anything on a polycube (k <= 6 there).
      ValidityChecker::Options options;
      options.generalValence = true;
      ValidityChecker general(options);
      const ValidityReport& g = general.Evaluate(pc.mesh, pc.labels);
      const ValidityReport& r = checker.Evaluate(pc.mesh, pc.labels);
      EXPECT_EQ(g.cornerType, r.cornerType);
      EXPECT_EQ(g.validityEnergy, r.validityEnergy);
      ExpectMatchesTruth(pc, r);
      if (extra)
      {
        extra(pc, r);
      }
    }
  }
}
} // namespace

TEST(ValidityGroundTruth, NamedShapes)
{
  namespace shapes = polycube::testing::shapes;
  ValidityChecker checker;
  const std::vector<std::pair<std::string, std::vector<Voxel>>> named = { { "cube", shapes::Cube(1) },
    { "cube3", shapes::Cube(3) }, { "L", shapes::LShape() }, { "plus", shapes::Plus() },
    { "staircase", shapes::Staircase() }, { "ring", shapes::Ring() }, { "double ring", shapes::DoubleRing() },
    { "cube with tunnel", shapes::CubeWithTunnel() } };
  unsigned seed = 1;
  for (const auto& [name, voxels] : named)
  {
    CheckShape(checker, voxels, name, seed++, [](const ExactPolycube& pc, const ValidityReport& r) {
      EXPECT_TRUE(r.traditionalValid);
      EXPECT_EQ(r.invalidityScore, 0);
      (void)pc;
    });
  }
}

TEST(ValidityGroundTruth, NamedShapeNumbers)
{
  // The generator's documented numbers, read off the report directly.
  namespace shapes = polycube::testing::shapes;
  ValidityChecker checker;
  ExactPolycube pc;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(shapes::Ring(), 2, pc));
  const ValidityReport& ring = checker.Evaluate(pc.mesh, pc.labels);
  EXPECT_EQ(ring.genus, 1);
  EXPECT_EQ(ring.nV3, 8);
  EXPECT_EQ(ring.nV5, 8);
  EXPECT_EQ(ring.numberOfCharts, 10);
  EXPECT_EQ(ring.loops.size(), 12u);
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(shapes::CubeWithTunnel(), 1, pc));
  const ValidityReport& tunnel = checker.Evaluate(pc.mesh, pc.labels);
  int inner = 0;
  for (const BoundaryLoop& loop : tunnel.loops)
  {
    if (loop.delta < 0)
    {
      ++inner;
      EXPECT_TRUE(loop.label == 4 || loop.label == 5);
      EXPECT_EQ(loop.nT[3], 4);
      EXPECT_EQ(loop.residual, 0);
    }
  }
  EXPECT_EQ(inner, 2);
  EXPECT_TRUE(tunnel.enhancedValid);
}

TEST(ValidityGroundTruth, SolidWithCavity)
{
  // A 3x3x3 block with its centre voxel hollow: two genus-0 shells, each a polycube of 8 V3.
  ExactPolycube outer;
  ExactPolycube inner;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(3), 2, outer));
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube({ { 1, 1, 1 } }, 2, inner));
  const TriangleMesh solid = polycube::testing::CombineShells(outer.mesh, inner.mesh);
  std::vector<int> labels = outer.labels;
  for (int label : inner.labels)
  {
    labels.push_back(label ^ 1); // the cavity's triangles face into it: opposite directions
  }
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(solid, labels);
  EXPECT_EQ(r.numberOfShells, 2);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.nV3, 16);
  EXPECT_EQ(r.numberOfCharts, 12);
  EXPECT_TRUE(r.enhancedValid) << (r.failures.empty() ? "" : r.failures.front());
  polycube::testing::ExpectConsistentReport(solid, r);

  // One label on the whole cavity: its shell has no corner; the outer shell still holds.
  std::fill(labels.begin() + static_cast<long>(outer.labels.size()), labels.end(), 0);
  const ValidityReport& bad = checker.Evaluate(solid, labels);
  EXPECT_FALSE(bad.condition1);
  EXPECT_EQ(bad.globalResidual, 8);
  ASSERT_FALSE(bad.failures.empty());
  bool named = false;
  for (const std::string& failure : bad.failures)
  {
    named = named || failure.find("condition 1: shell 1: n(V3) = 0 is below 8") != std::string::npos;
    EXPECT_EQ(failure.find("shell 0"), std::string::npos) << failure;
  }
  EXPECT_TRUE(named);
}

TEST(ValidityGroundTruth, V6ShapesExpandTheSolvableSpace)
{
  namespace shapes = polycube::testing::shapes;
  ValidityChecker checker;
  CheckShape(checker, shapes::SixConnectedV6(), "6-connected V6", 11, [](const ExactPolycube& pc, const ValidityReport& r) {
    EXPECT_EQ(r.nV6ByConnectivity[6], 1);
    // Vertex (1,1,1) is the V6: grid points are the first mesh vertices.
    for (size_t v = 0; v < pc.gridPoints.size(); ++v)
    {
      if (pc.gridPoints[v] == Voxel{ 1, 1, 1 })
      {
        EXPECT_EQ(r.cornerType[v], 6);
        EXPECT_EQ(r.cornerConnectivity[v], 6);
      }
    }
    EXPECT_FALSE(r.traditionalValid);
    EXPECT_TRUE(r.enhancedValid);
  });
  CheckShape(checker, shapes::FourConnectedV6(), "4-connected V6", 12, [](const ExactPolycube&, const ValidityReport& r) {
    EXPECT_EQ(r.nV6ByConnectivity[4], 1);
    EXPECT_GE(r.nCornersNot3Connected, 1);
    EXPECT_FALSE(r.traditionalValid);
    EXPECT_TRUE(r.enhancedValid);
    int t2 = 0;
    for (const BoundaryLoop& loop : r.loops)
    {
      t2 += loop.nT[2];
    }
    EXPECT_EQ(t2, 2); // the two T2 sectors of the 4-connected V6
  });
}

TEST(ValidityGroundTruth, RandomVoxelUnions)
{
  ValidityChecker checker;
  int checked = 0, withV6 = 0;
  for (unsigned seed = 0; seed < 80; ++seed)
  {
    const std::vector<Voxel> voxels = polycube::testing::RandomVoxelUnion(seed, 3 + static_cast<int>(seed % 14), 4);
    ExactPolycube probe;
    if (!polycube::testing::MakeVoxelPolycube(voxels, 1, probe))
    {
      continue;
    }
    ++checked;
    withV6 += probe.truth.nV6 > 0;
    CheckShape(checker, voxels, "union seed " + std::to_string(seed), 100 + seed);
  }
  std::cout << "random unions: " << checked << " manifold, " << withV6 << " with V6\n";
  EXPECT_GE(checked, 25);
  EXPECT_GE(withV6, 2);
}

TEST(ValidityGroundTruth, RandomTunnelledBlocks)
{
  ValidityChecker checker;
  int checked = 0, withGenus = 0, withV6 = 0;
  for (unsigned seed = 0; seed < 40; ++seed)
  {
    const std::vector<Voxel> voxels =
      polycube::testing::RandomTunnelledBlock(seed, 6, 1 + static_cast<int>(seed % 4), static_cast<int>(seed % 5));
    ExactPolycube probe;
    if (!polycube::testing::MakeVoxelPolycube(voxels, 1, probe))
    {
      continue;
    }
    ++checked;
    withGenus += probe.truth.genus > 0;
    withV6 += probe.truth.nV6 > 0;
    CheckShape(checker, voxels, "tunnelled seed " + std::to_string(seed), 200 + seed);
  }
  std::cout << "tunnelled blocks: " << checked << " manifold, " << withGenus << " with genus > 0, " << withV6
            << " with V6\n";
  EXPECT_GE(checked, 15);
  EXPECT_GE(withGenus, 8);
  EXPECT_GE(withV6, 3);
}
