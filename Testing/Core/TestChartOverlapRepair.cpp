// Charts that overlap themselves along their axis (ChartOverlapRepair): found on a helical
// strip, cut into steps on the field corpus's screw thread, whose map then succeeds.
#include "ChartOverlapRepair.h"
#include "Labels.h"
#include "Pipeline.h"
#include "TestMeshIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

using namespace polycube;

namespace
{

constexpr double Pi = 3.14159265358979323846;

// An open strip along a helix around the Y axis: `turns` turns of radius 1 to 1.5, rising by
// `pitch` per turn, every triangle facing +Y (up the ramp's slope).
TriangleMesh HelicalStrip(double turns, double pitch, int segmentsPerTurn = 48)
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  const int segments = static_cast<int>(std::round(turns * segmentsPerTurn));
  for (int i = 0; i <= segments; ++i)
  {
    const double angle = 2.0 * Pi * i / segmentsPerTurn;
    const double height = pitch * i / segmentsPerTurn;
    points.emplace_back(std::cos(angle), height, -std::sin(angle));
    points.emplace_back(1.5 * std::cos(angle), height, -1.5 * std::sin(angle));
  }
  for (int i = 0; i < segments; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    triangles.push_back({ a, b, c });
    triangles.push_back({ b, d, c });
  }
  TriangleMesh mesh(points, triangles);
  mesh.BuildAdjacency();
  return mesh;
}

} // namespace

TEST(ChartOverlapRepair, FindsTheTwoLayersOfAHelicalRampAndWhereToCutThem)
{
  const TriangleMesh ramp = HelicalStrip(1.5, 0.4);
  for (int t = 0; t < ramp.NumberOfTriangles(); ++t)
  {
    ASSERT_GT(ramp.TriangleNormal(t).y(), 0.9);
  }
  const std::vector<int> labels(ramp.NumberOfTriangles(), MakeLabel(1, +1));
  const std::vector<ChartOverlap> overlaps = FindChartOverlaps(ramp, labels, 0.2);
  ASSERT_EQ(overlaps.size(), 1u);
  EXPECT_EQ(overlaps[0].label, MakeLabel(1, +1));
  EXPECT_EQ(overlaps[0].triangles, ramp.NumberOfTriangles());
  EXPECT_GT(overlaps[0].overlappingPairs, 10);
  // The layers are one pitch apart; the cut goes between them, where the upper half turn
  // starts over the lower one: at 0.2 .. 0.4 of the height (0.6).
  EXPECT_NEAR(overlaps[0].largestGap, 0.4, 0.02);
  EXPECT_GT(overlaps[0].level, 0.15);
  EXPECT_LT(overlaps[0].level, 0.45);
  EXPECT_NE(DescribeChartOverlaps(overlaps, 1.0).find("(+Y, 144 triangles) overlaps itself"), std::string::npos)
    << DescribeChartOverlaps(overlaps, 1.0);

  // Less than a turn covers no place twice, and overlaps closer than the gap do not count.
  EXPECT_TRUE(FindChartOverlaps(HelicalStrip(0.9, 0.4), std::vector<int>(86, MakeLabel(1, +1)), 0.2).empty());
  EXPECT_TRUE(FindChartOverlaps(ramp, labels, 0.45).empty());
  // Labelled by the side the ramp does not face, no triangle is tested.
  EXPECT_TRUE(FindChartOverlaps(ramp, std::vector<int>(labels.size(), MakeLabel(1, -1)), 0.2).empty());
}

// Two charts of one axis that cross: a ramp facing +Y that lies above a ceiling facing -Y at
// one end and descends below it at the other (two ramps of a tunnel passing over each other).
TEST(ChartOverlapRepair, FindsARampThatPassesAboveACeilingAndBelowIt)
{
  // The ramp: x from 0 to 4, height 1 down to -0.5, 2 wide in z; the ceiling at height 0.6 over
  // x from 0 to 1. Quads of 0.25 split into two triangles.
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  auto grid = [&](double x0, double x1, int nx, const std::function<double(double)>& height, bool up) {
    const int base = static_cast<int>(points.size());
    for (int i = 0; i <= nx; ++i)
    {
      for (int j = 0; j <= 8; ++j)
      {
        const double x = x0 + (x1 - x0) * i / nx;
        points.emplace_back(x, height(x), 0.25 * j);
      }
    }
    for (int i = 0; i < nx; ++i)
    {
      for (int j = 0; j < 8; ++j)
      {
        const int a = base + 9 * i + j, b = a + 9, c = a + 1, d = b + 1;
        // (b - a) x (c - a) = x x z = -y: reversed for an upward normal.
        if (up)
        {
          triangles.push_back({ a, c, b });
          triangles.push_back({ b, c, d });
        }
        else
        {
          triangles.push_back({ a, b, c });
          triangles.push_back({ b, d, c });
        }
      }
    }
  };
  grid(0.0, 4.0, 16, [](double x) { return 1.0 - 0.375 * x; }, true);
  const int rampTriangles = static_cast<int>(triangles.size());
  grid(0.0, 1.0, 4, [](double) { return 0.6; }, false);
  TriangleMesh mesh(points, triangles);
  mesh.BuildAdjacency();
  std::vector<int> labels(mesh.NumberOfTriangles(), MakeLabel(1, -1));
  std::fill(labels.begin(), labels.begin() + rampTriangles, MakeLabel(1, +1));
  ASSERT_GT(mesh.TriangleNormal(0).y(), 0.9);
  ASSERT_LT(mesh.TriangleNormal(rampTriangles).y(), -0.9);

  const std::vector<ChartOverlap> overlaps = FindChartOverlaps(mesh, labels, 0.5);
  ASSERT_EQ(overlaps.size(), 1u);
  const ChartOverlap& crossing = overlaps[0];
  EXPECT_EQ(crossing.label, MakeLabel(1, +1));
  EXPECT_EQ(crossing.otherLabel, MakeLabel(1, -1));
  EXPECT_EQ(crossing.triangles, rampTriangles);
  EXPECT_EQ(crossing.otherTriangles, mesh.NumberOfTriangles() - rampTriangles);
  // The ramp's lowest centroid (-0.469) lies 1.069 below the ceiling (0.6).
  EXPECT_NEAR(crossing.largestGap, 1.069, 0.001);
  // Cut in the solid between them where they overlap: between 0.6 and the ramp above it (0.63 .. 1).
  EXPECT_GT(crossing.level, 0.6);
  EXPECT_LT(crossing.level, 0.8);
  EXPECT_NE(DescribeChartOverlaps(overlaps, 1.0).find("lies above chart"), std::string::npos);
  // A ceiling the ramp does not reach below is no crossing.
  EXPECT_TRUE(FindChartOverlaps(mesh, labels, 1.2).empty());
}

// cuboid_screw_thread (field corpus): a cuboid with a thread going around it about one and a
// half times. Its optimised labeling gives the thread's top and bottom one chart each; the map
// flattens them onto themselves and fails. With steps cut into them the labeling stays valid and
// the map is injective.
TEST(ChartOverlapRepair, StepsMakeTheScrewThreadMappable)
{
  const std::string path = std::string(POLYCUBE_CORPUS_DIR) + "/cuboid_screw_thread.stl";
  if (!std::ifstream(path).good())
  {
    GTEST_SKIP() << "no field corpus at " << POLYCUBE_CORPUS_DIR;
  }
  TriangleMesh surface;
  ASSERT_TRUE(polycube::testing::ReadMesh(path, surface));
  PipelineOptions options;
  options.remesh = true;
  const PipelineResult plain = Pipeline(options).Run(surface);
  ASSERT_TRUE(plain.optimization.valid);
  // The thread's top and bottom overlap themselves; the top also reaches below the bottom of
  // the turn above it.
  ASSERT_GE(plain.chartOverlaps.size(), 2u);
  EXPECT_GT(plain.chartOverlaps[0].largestGap, 0.2 * plain.surface.BoundingBoxDiagonal());
  EXPECT_FALSE(plain.ok);
  EXPECT_EQ(plain.failedStage, "deform");
  EXPECT_NE(plain.message.find("overlap themselves"), std::string::npos) << plain.message;

  options.optimization.repairChartOverlaps = true;
  const PipelineResult stepped = Pipeline(options).Run(surface);
  EXPECT_TRUE(stepped.optimization.valid);
  const ChartOverlapRepairResult& repair = stepped.optimization.chartOverlapRepair;
  EXPECT_EQ(repair.overlappingCharts, static_cast<int>(plain.chartOverlaps.size()));
  EXPECT_GE(repair.steps, 2);
  EXPECT_EQ(repair.remainingCharts, 0);
  EXPECT_FALSE(repair.rejected);
  EXPECT_TRUE(stepped.chartOverlaps.empty());
  ASSERT_TRUE(stepped.ok) << stepped.failedStage << ": " << stepped.message;
  EXPECT_TRUE(stepped.deformation.mapValid);
  EXPECT_EQ(stepped.quality.inverted, 0);
  EXPECT_LT(stepped.hexes.distance.relativeHausdorff, 0.01);
}
