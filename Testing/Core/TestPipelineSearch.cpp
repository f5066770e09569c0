// The searching pipeline (PipelineSearch): which attempts it makes and in what order, that it
// keeps the best, stops when one passes, and ends within its time budget -- on an exact L-shaped
// polycube (three unit voxels, each subdivided), which meshes in about a second per attempt.
#include "Labels.h"
#include "PipelineSearch.h"
#include "PolycubeGenerator.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>

#include <string>
#include <vector>

namespace polycube
{
namespace
{

TriangleMesh LShape()
{
  testing::ExactPolycube polycube;
  std::string why;
  EXPECT_TRUE(testing::MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 4, polycube, &why)) << why;
  return polycube.mesh;
}

// A U whose prongs end 0.05 apart (z = 2 and 2.05): at a few thousand hexes the quantisation
// puts one layer of cells between the two tops, a candidate for HexLayerCollapse.
TriangleMesh UnevenU()
{
  testing::ExactPolycube polycube;
  std::string why;
  EXPECT_TRUE(testing::MakeVoxelPolycube(
    { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 0, 1 }, { 2, 0, 1 }, { 2, 0, 2 } }, 4, polycube, &why)) << why;
  for (Vec3& p : polycube.mesh.MutablePoints())
  {
    if (p.z() > 2.0) p.z() = 2.0 + 0.05 * (p.z() - 2.0);
  }
  polycube.mesh.BuildAdjacency();
  return polycube.mesh;
}

PipelineOptions Quick()
{
  PipelineOptions options;
  options.optimization.numberOfThreads = 2;
  options.hex.targetHexCount = 300;
  return options;
}

std::vector<std::string> Changes(const SearchResult& result)
{
  std::vector<std::string> changes;
  for (const SearchAttempt& attempt : result.attempts)
  {
    changes.push_back(attempt.change);
  }
  return changes;
}

} // namespace

// An exact polycube meshes at once: one attempt, the given options. (At 3000 hexes; at a few
// hundred its flat faces lie on input triangles too large for the distance to be certified
// within its budget, and the search goes on to the remeshed surface.)
TEST(PipelineSearch, StopsAtTheFirstAttemptThatPasses)
{
  PipelineOptions options = Quick();
  options.hex.targetHexCount = 3000;
  const SearchResult result = PipelineSearch(options, SearchOptions()).Run(LShape());
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.attempts[0].change, "the given options");
  EXPECT_TRUE(result.attempts[0].passed);
  EXPECT_EQ(result.bestAttempt, 1);
  EXPECT_EQ(result.stopReason, "passed");
  EXPECT_TRUE(result.best.ok && result.best.verdict.passed);
  EXPECT_EQ(result.best.quality.inverted, 0);
}

// A gate no mesh can meet: the moves in their order -- remeshed (the L has under 2,000
// triangles, as CAD exports do), the next seed, twice the hexes (the distance gate is the one
// missed), two more seeds -- each on the best attempt so far, then it stops with the best.
TEST(PipelineSearch, TriesTheMovesInOrderAndKeepsTheBest)
{
  PipelineOptions options = Quick();
  options.hex.maximumRelativeHausdorff = -1.0; // nothing is that close
  SearchOptions search;
  search.timeBudgetSeconds = 600;
  const SearchResult result = PipelineSearch(options, search).Run(LShape());
  const std::vector<std::string> expected = { "the given options", "remeshed", "seed 2", "twice the hexes", "seed 3",
    "seed 4" }; // no thin layer in the L: no "thin layers collapsed"; its exact labels are
                // the initial ones and face their normals: no "the shape kept where the mesh is far"
  EXPECT_EQ(Changes(result), expected);
  EXPECT_EQ(result.stopReason, "no more attempts");
  for (const SearchAttempt& attempt : result.attempts)
  {
    EXPECT_TRUE(attempt.meshed) << attempt.change << ": " << attempt.message;
    EXPECT_FALSE(attempt.passed);
    EXPECT_NE(attempt.message.find("Hausdorff distance"), std::string::npos) << attempt.message;
  }
  // The best: no attempt has fewer inverted hexes, none with as many has a smaller distance.
  const SearchAttempt& best = result.attempts[result.bestAttempt - 1];
  for (const SearchAttempt& attempt : result.attempts)
  {
    EXPECT_GE(attempt.invertedHexes, best.invertedHexes);
    if (attempt.invertedHexes == best.invertedHexes)
    {
      EXPECT_GE(attempt.relativeHausdorff, best.relativeHausdorff);
    }
  }
  EXPECT_EQ(result.best.hexes.built.extraction.mesh.NumberOfHexes(), best.hexes);
  // Twice the hexes doubled the target of the attempt it started from.
  EXPECT_EQ(result.attempts[3].options.hex.targetHexCount, 2 * result.attempts[2].options.hex.targetHexCount);
  EXPECT_EQ(result.attempts[1].options.remesh, true);
}

// A mesh too far from its surface whose quantisation has a thin layer: after the remeshed
// surface and the next seed, the next attempt collapses it, on the seed of the best attempt.
TEST(PipelineSearch, CollapsesThinLayersWhenTheDistanceGateIsMissed)
{
  PipelineOptions options = Quick();
  options.hex.targetHexCount = 2000;
  options.hex.maximumRelativeHausdorff = -1.0; // nothing is that close
  SearchOptions search;
  search.maximumAttempts = 4;
  search.timeBudgetSeconds = 600;
  const SearchResult result = PipelineSearch(options, search).Run(UnevenU());
  const std::vector<std::string> expected = { "the given options", "remeshed", "seed 2", "thin layers collapsed" };
  ASSERT_EQ(Changes(result), expected);
  EXPECT_GT(result.attempts[0].thinLayers, 0);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(result.attempts[i].options.hex.collapseThinLayers);
  EXPECT_TRUE(result.attempts[3].options.hex.collapseThinLayers);
  EXPECT_TRUE(result.attempts[3].meshed) << result.attempts[3].message;
  // The L has no thin layer: no such attempt there (TriesTheMovesInOrderAndKeepsTheBest).
}

// A surface searched and mapped on the optimiser's proxy whose mesh misses a gate: the map on the
// surface itself comes second when the surface has at most twice the proxy's triangles, and
// after the seeds otherwise -- decided by the counts, never by the seconds the attempts took, so
// the order is the same on a loaded machine.
TEST(PipelineSearch, TheMapOnTheSurfaceComesEarlyOnlyOnASurfaceTwiceTheProxyAtMost)
{
  testing::ExactPolycube polycube;
  std::string why;
  ASSERT_TRUE(testing::MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 10, polycube, &why)) << why;
  const TriangleMesh& surface = polycube.mesh; // 2,800 triangles: not a CAD export
  for (const int proxy : { 1600, 800 })
  {
    PipelineOptions options = Quick();
    options.hex.maximumRelativeHausdorff = -1.0; // nothing is that close
    options.optimization.proxyTriangles = proxy;
    SearchOptions search;
    search.maximumAttempts = 2;
    search.timeBudgetSeconds = 600;
    const SearchResult result = PipelineSearch(options, search).Run(surface);
    ASSERT_EQ(result.attempts.size(), 2u) << proxy;
    ASSERT_TRUE(result.attempts[0].meshed) << result.attempts[0].message;
    ASSERT_TRUE(result.attempts[0].mapOnProxy) << proxy;
    const bool early = surface.NumberOfTriangles() <= 2 * result.attempts[0].mapTriangles;
    EXPECT_EQ(early, proxy == 1600) << result.attempts[0].mapTriangles << " proxy triangles";
    EXPECT_EQ(result.attempts[1].change, early ? "the map on the surface itself" : "seed 2") << proxy;
    EXPECT_EQ(result.attempts[1].options.mapOnProxy, !early) << proxy;
  }
}

// The L turned 30 degrees about a skew axis: meshed in the frame of its own faces (AxisFrame) it
// passes at once, with every label facing its triangles; its mesh, surface and map come back in
// the input's frame. (An exact polycube meshes in its turned axes too, the map turning it; what
// the frame buys shows on shapes whose faces are not all a polycube's: results.md.)
TEST(PipelineSearch, MeshesATurnedModelInItsOwnAxesAndReturnsItInTheInputsFrame)
{
  TriangleMesh turned = LShape();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(30.0 * 3.14159265358979323846 / 180.0,
    Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  TurnPoints(turn, turned.MutablePoints());
  PipelineOptions options = Quick();
  options.hex.targetHexCount = 3000;
  SearchOptions search;
  search.maximumAttempts = 1;
  const SearchResult result = PipelineSearch(options, search).Run(turned);
  ASSERT_TRUE(result.frame.turned);
  EXPECT_NEAR(result.frame.angleDegrees, 30.0, 1e-3);
  EXPECT_LT((result.frame.rotation * turn - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-5);
  ASSERT_TRUE(result.best.ok) << result.best.message;
  EXPECT_TRUE(result.best.verdict.passed) << result.attempts[0].message;
  EXPECT_EQ(result.best.quality.inverted, 0);
  // Back in the input's frame: the surface is the input (up to rounding), the hexes' and the
  // tets' bounding boxes are the input's.
  ASSERT_EQ(result.best.surface.NumberOfPoints(), turned.NumberOfPoints());
  double surfaceOffset = 0.0;
  for (int v = 0; v < turned.NumberOfPoints(); ++v)
    surfaceOffset = std::max(surfaceOffset, (result.best.surface.Point(v) - turned.Point(v)).norm());
  EXPECT_LT(surfaceOffset, 1e-12);
  auto box = [](const std::vector<Vec3>& points) {
    Eigen::AlignedBox3d b;
    for (const Vec3& p : points) b.extend(p);
    return b;
  };
  const Eigen::AlignedBox3d input = box(turned.Points());
  const double diagonal = input.diagonal().norm();
  for (const std::vector<Vec3>* points : { &result.best.hexes.built.extraction.mesh.points,
         &result.best.deformation.map.mesh.points })
  {
    const Eigen::AlignedBox3d b = box(*points);
    EXPECT_LT((b.min() - input.min()).cwiseAbs().maxCoeff(), 0.01 * diagonal);
    EXPECT_LT((b.max() - input.max()).cwiseAbs().maxCoeff(), 0.01 * diagonal);
  }
  // The labels name the frame's axes: each face's normal, turned into the frame, is its label's
  // direction. In the input's own axes no label is within 30 degrees' worth of any face.
  double worst = 1.0;
  for (int t = 0; t < turned.NumberOfTriangles(); ++t)
    worst = std::min(worst, LabelAlignment(result.frame.rotation * turned.TriangleNormal(t), result.best.optimization.labels[t]));
  EXPECT_GT(worst, 1.0 - 1e-6);
  search.axisFrame = false;
  const SearchResult given = PipelineSearch(options, search).Run(turned);
  EXPECT_FALSE(given.frame.turned);
  double best = -1.0;
  for (int t = 0; t < turned.NumberOfTriangles(); ++t)
    best = std::max(best, LabelAlignment(turned.TriangleNormal(t), given.best.optimization.labels[t]));
  EXPECT_LT(best, 0.99);
}

// MaximumAttempts 1: the given options only.
TEST(PipelineSearch, OneAttemptWhenAskedFor)
{
  PipelineOptions options = Quick();
  options.hex.maximumRelativeHausdorff = -1.0;
  SearchOptions search;
  search.maximumAttempts = 1;
  const SearchResult result = PipelineSearch(options, search).Run(LShape());
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.stopReason, "no more attempts");
  EXPECT_TRUE(result.best.ok);
  EXPECT_FALSE(result.best.verdict.passed);
}

// A budget that is used up during the first attempt stops the running stage: the search ends
// at once, saying so, with no mesh.
TEST(PipelineSearch, EndsWithinItsTimeBudget)
{
  PipelineOptions options = Quick();
  SearchOptions search;
  search.timeBudgetSeconds = 1e-6;
  const SearchResult result = PipelineSearch(options, search).Run(LShape());
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_EQ(result.stopReason, "time budget");
  EXPECT_FALSE(result.best.ok);
  EXPECT_NE(result.best.message.find("time budget"), std::string::npos) << result.best.message;
  EXPECT_LT(result.seconds, 30.0);
}

} // namespace polycube
