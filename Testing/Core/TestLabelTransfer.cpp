// Labelings carried between two triangulations of one surface (LabelTransfer), and the
// optimiser's search on a proxy of a large surface.
#include "Charts.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "LabelTransfer.h"
#include "MeshValidator.h"
#include "PolycubeGenerator.h"
#include "TestMeshIO.h"
#include "ValidityChecker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

using namespace polycube;

namespace
{

// Every triangle split into four at its edge midpoints: the same surface, exactly, finer.
TriangleMesh Subdivide(const TriangleMesh& mesh, std::vector<int>* labels = nullptr)
{
  std::vector<Vec3> points = mesh.Points();
  std::map<std::pair<int, int>, int> midpoint;
  auto middle = [&](int a, int b) {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    auto it = midpoint.find(key);
    if (it != midpoint.end())
    {
      return it->second;
    }
    points.push_back(0.5 * (mesh.Point(a) + mesh.Point(b)));
    midpoint.emplace(key, static_cast<int>(points.size()) - 1);
    return static_cast<int>(points.size()) - 1;
  };
  std::vector<Triangle> triangles;
  std::vector<int> fineLabels;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& v = mesh.Tri(t);
    const int ab = middle(v[0], v[1]), bc = middle(v[1], v[2]), ca = middle(v[2], v[0]);
    triangles.push_back({ v[0], ab, ca });
    triangles.push_back({ ab, v[1], bc });
    triangles.push_back({ ca, bc, v[2] });
    triangles.push_back({ ab, bc, ca });
    if (labels)
    {
      fineLabels.insert(fineLabels.end(), 4, (*labels)[t]);
    }
  }
  if (labels)
  {
    *labels = std::move(fineLabels);
  }
  TriangleMesh fine(std::move(points), std::move(triangles));
  fine.BuildAdjacency();
  return fine;
}

// The labels of `block` with `label` on the triangles of its top face (z = 2, a 2x2x2 block)
// whose centroid `where` accepts.
template <typename Where>
std::vector<int> TopFaceRelabeled(const polycube::testing::ExactPolycube& block, int label, Where where)
{
  std::vector<int> labels = block.labels;
  for (int t = 0; t < block.mesh.NumberOfTriangles(); ++t)
  {
    const Vec3 c = block.mesh.TriangleCentroid(t);
    if (std::abs(c.z() - 2.0) < 1e-9 && where(c))
    {
      labels[t] = label;
    }
  }
  return labels;
}

ValidityReport Check(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  return ValidityChecker().Evaluate(mesh, labels);
}

} // namespace

TEST(LabelTransfer, ExactPolycubeLabelsSurviveBothWays)
{
  using namespace polycube::testing::shapes;
  for (const auto& voxels : { LShape(), Staircase(), CubeWithTunnel(), FourConnectedV6() })
  {
    polycube::testing::ExactPolycube coarse, fine;
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 2, coarse));
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 6, fine));
    const LabelTransferResult down = TransferLabeling(coarse.mesh, coarse.labels, fine.mesh, LabelTransferOptions());
    EXPECT_EQ(down.labels, fine.labels);
    EXPECT_EQ(down.absorbedPieces, 0);
    EXPECT_EQ(down.smoothedTriangles, 0);
    const LabelTransferResult up = TransferLabeling(fine.mesh, fine.labels, coarse.mesh, LabelTransferOptions());
    EXPECT_EQ(up.labels, coarse.labels);
  }
}

TEST(LabelTransfer, DisplacedPolycubeKeepsItsChartsAndStaysValid)
{
  using namespace polycube::testing::shapes;
  for (const auto& voxels : { Staircase(), CubeWithTunnel(), FourConnectedV6() })
  {
    // One smooth displacement applied to a coarse and a fine triangulation: two meshes of
    // nearly the same curved surface, whose vertices do not lie on each other.
    polycube::testing::ExactPolycube coarse, fine;
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 3, coarse));
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 8, fine));
    polycube::testing::DisplaceSmoothly(coarse.mesh, 0.15, 7);
    polycube::testing::DisplaceSmoothly(fine.mesh, 0.15, 7);
    const LabelTransferResult down = TransferLabeling(coarse.mesh, coarse.labels, fine.mesh, LabelTransferOptions());
    const ValidityReport report = Check(fine.mesh, down.labels);
    EXPECT_TRUE(report.enhancedValid) << (report.failures.empty() ? "" : report.failures[0]);
    EXPECT_EQ(ComputeCharts(fine.mesh, down.labels).NumberOfCharts(), fine.truth.numberOfCharts);
    int differ = 0;
    for (int t = 0; t < fine.mesh.NumberOfTriangles(); ++t)
    {
      differ += down.labels[t] != fine.labels[t];
    }
    EXPECT_LT(differ, fine.mesh.NumberOfTriangles() / 50);
  }
}

TEST(LabelTransfer, ASubdivisionKeepsEveryTriangleWithItsParent)
{
  polycube::testing::ExactPolycube coarse;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(2), 1, coarse));
  polycube::testing::DisplaceSmoothly(coarse.mesh, 0.3, 3);
  const std::vector<int> start = InitialLabeling::Compute(coarse.mesh, LabelingOptions()).labels;
  std::vector<int> expected = start;
  const TriangleMesh fine = Subdivide(Subdivide(coarse.mesh, &expected), &expected);
  LabelTransferOptions options;
  options.bandRings = 0;
  EXPECT_EQ(TransferLabeling(coarse.mesh, start, fine, options).labels, expected);
}

TEST(LabelTransfer, StrayPiecesJoinTheChartAroundThem)
{
  // On the top face (z = 2) of a 2x2x2 block, a -X chart made of the unit squares [0,1]^2 and
  // [1,2]^2 joined by a strip 1/8 wide along x = 1..1.125: a coarse mesh has no triangle whose
  // centroid lies in the strip, so the chart arrives in two pieces; one must join the +Z chart.
  polycube::testing::ExactPolycube fine, coarse;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(2), 8, fine));
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(2), 1, coarse));
  const std::vector<int> labels = TopFaceRelabeled(fine, 1, [](const Vec3& c) {
    const bool squares = (c.x() < 1 && c.y() < 1) || (c.x() > 1 && c.y() > 1);
    const bool strip = c.x() > 1 && c.x() < 1.125 && c.y() < 1;
    return squares || strip;
  });
  const ChartSet source = ComputeCharts(fine.mesh, labels);
  const std::vector<int> direct = TransferByClosestTriangle(fine.mesh, source.triangleChart, coarse.mesh);
  ASSERT_GT(ComputeCharts(coarse.mesh, direct).NumberOfCharts(), source.NumberOfCharts()); // the case arises

  LabelTransferOptions options;
  options.bandRings = 0;
  options.flattenedRounds = 0; // the -X squares on a +Z face are flat on purpose
  const LabelTransferResult down = TransferLabeling(fine.mesh, labels, coarse.mesh, options);
  EXPECT_EQ(down.absorbedPieces, 1);
  EXPECT_EQ(ComputeCharts(coarse.mesh, down.labels).NumberOfCharts(), source.NumberOfCharts());
  int topMinusX = 0;
  for (int t = 0; t < coarse.mesh.NumberOfTriangles(); ++t)
  {
    topMinusX += std::abs(coarse.mesh.TriangleCentroid(t).z() - 2.0) < 1e-9 && down.labels[t] == 1;
  }
  EXPECT_EQ(topMinusX, 2); // one unit square of two triangles kept, the other given to +Z
}

TEST(LabelTransfer, TwoChartsOfOneLabelStayApartWhereTheChartBetweenThemThins)
{
  // The top face (z = 2) of a 2x2x2 block split into two +Z charts by a -Y strip along y = 1:
  // 0.4 wide for x > 0.5, 1/8 wide for x < 0.5. The coarse mesh (cells of 1/4) has no triangle
  // centroid in the thin part, so a plain transfer joins the two +Z charts there into one.
  polycube::testing::ExactPolycube fine, coarse;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(2), 16, fine));
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(2), 4, coarse));
  const std::vector<int> labels = TopFaceRelabeled(
    fine, 3, [](const Vec3& c) { return std::abs(c.y() - 1.0) < (c.x() > 0.5 ? 0.2 : 0.0625); });
  const ChartSet source = ComputeCharts(fine.mesh, labels);
  const std::vector<int> direct = TransferByClosestTriangle(fine.mesh, labels, coarse.mesh);
  ASSERT_LT(ComputeCharts(coarse.mesh, direct).NumberOfCharts(), source.NumberOfCharts()); // the case arises

  // No boundary re-solve: the -Y strip lies flat on a +Z face, which the labeling energy would
  // dissolve altogether.
  LabelTransferOptions options;
  options.keepChartsApart = true;
  options.bandRings = 0;
  options.flattenedRounds = 0;
  const LabelTransferResult down = TransferLabeling(fine.mesh, labels, coarse.mesh, options);
  EXPECT_GT(down.separatedTriangles, 0);
  EXPECT_EQ(ComputeCharts(coarse.mesh, down.labels).NumberOfCharts(), source.NumberOfCharts());
  options.keepChartsApart = false;
  EXPECT_LT(ComputeCharts(coarse.mesh, TransferLabeling(fine.mesh, labels, coarse.mesh, options).labels).NumberOfCharts(),
    source.NumberOfCharts());
}

TEST(LabelOptimizer, LargeSurfaceIsSearchedOnAProxyAndCheckedOnTheSurface)
{
  polycube::testing::ExactPolycube shape;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Staircase(), 10, shape));
  polycube::testing::DisplaceSmoothly(shape.mesh, 0.2, 5);
  ASSERT_TRUE(MeshValidator().CheckAndOrient(shape.mesh).IsValid());
  const std::vector<int> start = InitialLabeling::Compute(shape.mesh, LabelingOptions()).labels;
  const int nt = shape.mesh.NumberOfTriangles();

  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  options.proxyTriangles = nt / 8;
  const LabelOptimizer::Result result = LabelOptimizer(options).Run(shape.mesh, start);
  std::printf("%d triangles, proxy %d: %s, %d generations (%d on the proxy), %.2f s, %d charts\n", nt,
    result.proxyTriangles, result.valid ? "valid" : "NOT valid", result.generations, result.proxyGenerations,
    result.seconds, result.fitness.charts);
  EXPECT_GT(result.proxyTriangles, options.proxyTriangles / 2);
  EXPECT_LT(result.proxyTriangles, 2 * options.proxyTriangles);
  EXPECT_TRUE(result.proxyMessage.empty()) << result.proxyMessage;
  ASSERT_EQ(result.labels.size(), start.size());
  EXPECT_TRUE(result.valid);
  EXPECT_TRUE(Check(shape.mesh, result.labels).enhancedValid);
  EXPECT_EQ(result.fitness.charts, shape.truth.numberOfCharts);
  EXPECT_EQ(static_cast<int>(result.history.size()), result.generations);

  options.proxyTriangles = 0;
  EXPECT_EQ(LabelOptimizer(options).Run(shape.mesh, start).proxyTriangles, 0);
}

TEST(LabelOptimizer, RockerArmSubdividedIsValidThroughItsProxy)
{
  // The same surface as rocker-arm, exactly, with 4 times the triangles.
  TriangleMesh coarse;
  ASSERT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/rocker-arm.obj", coarse));
  ASSERT_TRUE(MeshValidator().CheckAndOrient(coarse).IsValid());
  TriangleMesh fine = Subdivide(coarse);
  ASSERT_TRUE(MeshValidator().CheckAndOrient(fine).IsValid());
  const std::vector<int> start = InitialLabeling::Compute(fine, LabelingOptions()).labels;
  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  const LabelOptimizer::Result result = LabelOptimizer(options).Run(fine, start);
  std::printf("rocker-arm x4 (%d triangles), proxy %d: %s, Ev %d, %d generations (%d on the proxy), %.2f s, %d charts\n",
    fine.NumberOfTriangles(), result.proxyTriangles, result.valid ? "valid" : "NOT valid",
    result.fitness.validityEnergy, result.generations, result.proxyGenerations, result.seconds, result.fitness.charts);
  EXPECT_GT(result.proxyTriangles, 0);
  EXPECT_TRUE(result.valid);
  EXPECT_EQ(result.fitness.validityEnergy, 0);
  // The labeling carried back is repaired near its defects first, which keeps the proxy's
  // charts (a search over the whole surface dissolved two of them here).
  const int proxyCharts = ComputeCharts(result.proxy, result.proxyLabels).NumberOfCharts();
  EXPECT_TRUE(result.proxyValid);
  EXPECT_EQ(result.fitness.charts, proxyCharts);

  // For a map built on the proxy (the pipeline's default) nothing but that repair runs: the
  // same labeling, valid on the surface with the proxy's charts.
  options.searchSurfaceAfterProxy = false;
  const LabelOptimizer::Result onProxy = LabelOptimizer(options).Run(fine, start);
  std::printf("map on the proxy: %s, Ev %d, %d charts (proxy %d), %.2f s\n", onProxy.valid ? "valid" : "NOT valid",
    onProxy.fitness.validityEnergy, onProxy.fitness.charts, proxyCharts, onProxy.seconds);
  EXPECT_TRUE(onProxy.proxyValid);
  EXPECT_TRUE(onProxy.valid);
  EXPECT_EQ(onProxy.fitness.charts, proxyCharts);
  EXPECT_TRUE(onProxy.labels == result.labels);
}
