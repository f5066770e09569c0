// Shared checks for the validity tests: independent consistency relations that every report
// must satisfy, whatever the labeling.
#pragma once

#include "ValidityChecker.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <vector>

namespace polycube
{
namespace testing
{

/// Checks relations between the report's parts that do not depend on how corners are
/// classified: passages per corner equal its connectivity, T sums equal V indices, one outer
/// loop per chart, polycube edge count from the loops, symmetric chart adjacency, Ev >= 0 and
/// Ev == 0 iff valid, and the Gauss-Bonnet identity of Documentation/Method.md ("How the conditions
/// relate"): sum of loop residuals = sum_corners (4 - sum T) - 8 + 8g - 8 * chart handles
/// (+ 4 (2 - 2h) per chart without loops).
inline void ExpectConsistentReport(const TriangleMesh& mesh, const ValidityReport& r)
{
  const int nv = mesh.NumberOfPoints();
  ASSERT_EQ(static_cast<int>(r.cornerType.size()), nv);
  std::vector<int> passages(nv, 0), tSum(nv, 0);
  std::vector<int> outerCount(r.numberOfCharts, 0);
  int residualSum = 0;
  int segmentSides = 0;
  for (const BoundaryLoop& loop : r.loops)
  {
    ASSERT_EQ(loop.vertices.size(), loop.cornerT.size());
    ASSERT_GE(loop.chart, 0);
    ASSERT_LT(loop.chart, r.numberOfCharts);
    EXPECT_EQ(loop.label, r.charts.chartLabel[loop.chart]);
    outerCount[loop.chart] += loop.delta > 0 ? 1 : 0;
    std::array<int, 5> nT{};
    int cornerPassages = 0;
    for (size_t i = 0; i < loop.vertices.size(); ++i)
    {
      const int v = loop.vertices[i];
      const int t = loop.cornerT[i];
      if (r.cornerConnectivity[v] > 0)
      {
        EXPECT_GE(t, 1);
        EXPECT_LE(t, 4);
        ++passages[v];
        tSum[v] += t;
        ++nT[t];
        ++cornerPassages;
      }
      else
      {
        EXPECT_EQ(t, 0);
      }
    }
    for (int i = 1; i <= 4; ++i)
    {
      EXPECT_EQ(nT[i], loop.nT[i]);
    }
    EXPECT_EQ(loop.residual, loop.nT[1] - loop.nT[3] - 2 * loop.nT[4] - 4 * loop.delta);
    residualSum += loop.residual;
    segmentSides += std::max(1, cornerPassages);
  }
  for (int c = 0; c < r.numberOfCharts; ++c)
  {
    EXPECT_EQ(outerCount[c], r.chartLoopCount[c] > 0 ? 1 : 0) << "chart " << c;
    for (int n : r.chartNeighbors[c])
    {
      const std::vector<int>& back = r.chartNeighbors[n];
      EXPECT_TRUE(std::find(back.begin(), back.end(), c) != back.end());
    }
  }
  EXPECT_EQ(segmentSides, 2 * r.numberOfPolycubeEdges);

  int corners = 0, curvature = 0, errors = 0;
  std::map<int, int> valence;
  for (int v = 0; v < nv; ++v)
  {
    EXPECT_EQ(passages[v], r.cornerConnectivity[v]) << "vertex " << v;
    if (r.cornerConnectivity[v] == 0)
    {
      EXPECT_EQ(r.cornerType[v], 0);
      continue;
    }
    ++corners;
    curvature += 4 - tSum[v];
    if (r.cornerType[v] < 0)
    {
      ++errors;
    }
    else
    {
      EXPECT_EQ(tSum[v], r.cornerType[v]) << "vertex " << v;
      ++valence[r.cornerType[v]];
    }
    EXPECT_EQ(r.turningPoint[v], 0);
  }
  EXPECT_EQ(corners, r.numberOfCorners);
  EXPECT_EQ(errors, r.nErrorVertices);
  EXPECT_EQ(valence[3], r.nV3);
  EXPECT_EQ(valence[5], r.nV5);
  EXPECT_EQ(valence[6], r.nV6);
  // A chart without loops (the whole surface) enters Euler's formula but has no loop.
  int closedCharts = 0;
  for (int c = 0; c < r.numberOfCharts; ++c)
  {
    closedCharts += r.chartLoopCount[c] == 0 ? 4 * (2 - 2 * r.chartGenus[c]) : 0;
  }
  EXPECT_EQ(residualSum, curvature - 8 * r.numberOfShells + 8 * r.genus - 8 * r.nChartHandles + closedCharts);
  if (errors == 0 && r.nChartHandles == 0 && closedCharts == 0 && r.numberOfShells == 1)
  {
    // On a consistent classification condition 3 summed over loops is condition 1's equation.
    EXPECT_EQ(residualSum, r.globalResidual);
  }
  EXPECT_GE(r.validityEnergy, 0);
  EXPECT_EQ(r.validityEnergy == 0, r.enhancedValid);
  EXPECT_EQ(r.failures.empty(), r.enhancedValid);
}

} // namespace testing
} // namespace polycube
