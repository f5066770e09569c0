// Seeded fuzzing of the validity checker on real models: random labelings never crash and
// every report satisfies the consistency relations (T sums, passages, Gauss-Bonnet identity).
#include "Charts.h"
#include "Labels.h"
#include "TestMeshIO.h"
#include "ValidityChecker.h"
#include "ValidityTestUtilities.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <string>

using namespace polycube;

namespace
{
std::vector<int> ClosestLabels(const TriangleMesh& mesh)
{
  std::vector<int> labels(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    labels[t] = ClosestLabel(mesh.TriangleNormal(t));
  }
  return labels;
}

void Fuzz(const std::string& file, unsigned seed, int runs, int* consistentOut = nullptr)
{
  TriangleMesh mesh;
  ASSERT_TRUE(polycube::testing::ReadOBJ(std::string(POLYCUBE_DATA_DIR) + "/" + file, mesh)) << file;
  mesh.BuildAdjacency();
  const std::vector<int> base = ClosestLabels(mesh);
  const ChartSet baseCharts = ComputeCharts(mesh, base);
  const int nt = mesh.NumberOfTriangles();

  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> anyLabel(0, 5);
  ValidityChecker checker;
  ValidityChecker::Options general;
  general.generalValence = true;
  ValidityChecker generalChecker(general);
  std::vector<int> labels;
  int consistentRuns = 0, errorRuns = 0;
  for (int run = 0; run < runs; ++run)
  {
    SCOPED_TRACE(file + " run " + std::to_string(run));
    if (run % 2 == 0)
    {
      // Per-triangle noise on part of the surface (all of it every tenth run).
      labels = base;
      const double p = run % 10 == 0 ? 1.0 : std::uniform_real_distribution<double>(0.001, 0.2)(rng);
      std::bernoulli_distribution flip(p);
      for (int t = 0; t < nt; ++t)
      {
        if (flip(rng))
        {
          labels[t] = anyLabel(rng);
        }
      }
    }
    else
    {
      // Whole charts of the normal-based labeling relabelled.
      labels = base;
      const int relabelled = 1 + static_cast<int>(rng() % 6);
      std::vector<int> chartLabel = baseCharts.chartLabel;
      for (int i = 0; i < relabelled; ++i)
      {
        chartLabel[rng() % chartLabel.size()] = anyLabel(rng);
      }
      for (int t = 0; t < nt; ++t)
      {
        labels[t] = chartLabel[baseCharts.triangleChart[t]];
      }
    }
    if (run % 50 == 7)
    {
      labels[rng() % nt] = 6 + static_cast<int>(rng() % 5); // an out-of-range label now and then
    }
    ValidityChecker& c = run % 5 == 4 ? generalChecker : checker;
    const ValidityReport& r = c.Evaluate(mesh, labels);
    ASSERT_EQ(static_cast<int>(r.charts.triangleChart.size()), nt);
    EXPECT_EQ(r.genus, file == "rocker-arm.obj" ? 1 : 0);
    polycube::testing::ExpectConsistentReport(mesh, r);
    consistentRuns += r.nErrorVertices == 0 && r.nChartHandles == 0;
    errorRuns += r.nErrorVertices > 0;
    if (::testing::Test::HasFailure())
    {
      return; // one failing labeling is enough to look at
    }
  }
  std::cout << file << ": " << runs << " labelings, " << consistentRuns << " without error vertices or chart handles, "
            << errorRuns << " with error vertices\n";
  // Labelings with error vertices occur (the general identity branch) ...
  EXPECT_GT(errorRuns, 0);
  if (consistentOut)
  {
    *consistentOut = consistentRuns;
  }
}
} // namespace

TEST(ValidityFuzz, Fandisk)
{
  int consistent = 0;
  Fuzz("fandisk.obj", 2024, 500, &consistent);
  // ... and so do consistent ones, where condition 3 summed must give condition 1's count.
  EXPECT_GT(consistent, 20);
}

TEST(ValidityFuzz, RockerArm)
{
  Fuzz("rocker-arm.obj", 7, 500);
}

TEST(ValidityFuzz, NormalLabelingsAreDeterministic)
{
  // Two checkers, or one checker called twice, give identical reports.
  TriangleMesh mesh;
  ASSERT_TRUE(polycube::testing::ReadOBJ(std::string(POLYCUBE_DATA_DIR) + "/fandisk.obj", mesh));
  mesh.BuildAdjacency();
  const std::vector<int> labels = ClosestLabels(mesh);
  ValidityChecker a, b;
  const ValidityReport& ra = a.Evaluate(mesh, labels);
  const int ev = ra.validityEnergy;
  const std::vector<int> types = ra.cornerType;
  b.Evaluate(mesh, std::vector<int>(mesh.NumberOfTriangles(), 0));
  const ValidityReport& rb = b.Evaluate(mesh, labels);
  EXPECT_EQ(rb.validityEnergy, ev);
  EXPECT_EQ(rb.cornerType, types);
  EXPECT_EQ(a.Evaluate(mesh, labels).validityEnergy, ev);
}

TEST(ValidityFuzz, ExactBracketIsValid)
{
  // coarse_bracket.stl is an exact polycube made of long thin triangles: its closest-axis
  // labeling must satisfy the theorem and the traditional criterion (it has no V6).
  TriangleMesh mesh;
  ASSERT_TRUE(polycube::testing::ReadSTL(std::string(POLYCUBE_DATA_DIR) + "/coarse_bracket.stl", mesh));
  mesh.BuildAdjacency();
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, ClosestLabels(mesh));
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.nErrorVertices, 0);
  EXPECT_EQ(r.nV6, 0);
  EXPECT_EQ(r.nV3, 13); // Data/SOURCES.md
  EXPECT_EQ(r.nV5, 5);
  EXPECT_TRUE(r.enhancedValid);
  EXPECT_EQ(r.validityEnergy, 0);
  EXPECT_TRUE(r.traditionalValid);
  EXPECT_EQ(r.nTurningPoints, 0);
  polycube::testing::ExpectConsistentReport(mesh, r);
}

TEST(ValidityFuzz, BrokenMeshesDoNotCrash)
{
  // Outside the contract (open, non-manifold, pinched): the checker must still return, and
  // must not call such a labeling valid.
  for (const char* file : { "bad/woody_open.obj", "bad/suzanne_nonmanifold_open.obj", "bad/cow_pinched_vertex.obj" })
  {
    TriangleMesh mesh;
    ASSERT_TRUE(polycube::testing::ReadOBJ(std::string(POLYCUBE_DATA_DIR) + "/" + file, mesh)) << file;
    mesh.BuildAdjacency();
    ValidityChecker checker;
    const ValidityReport& r = checker.Evaluate(mesh, ClosestLabels(mesh));
    EXPECT_FALSE(r.enhancedValid) << file;
    EXPECT_GT(r.validityEnergy, 0) << file;
  }
  // A mesh without adjacency is reported, not walked.
  TriangleMesh raw({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } });
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(raw, { 4 });
  EXPECT_FALSE(r.enhancedValid);
  EXPECT_FALSE(r.failures.empty());
}
