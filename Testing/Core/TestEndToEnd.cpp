// End-to-end tests on the real models: graph cut -> LabelOptimizer -> degenerate-triangle
// repair -> Tetrahedralizer -> PolycubeDeformation::Map -> PolycubeQuantization ->
// HexMeshBuilder (extraction, padding, smoothing) -> scaled Jacobian and Hausdorff distance; plus the repair of
// degenerate triangles and the worst-hex optimisation on their own.
#include "HexExtraction.h"
#include "HexMeshBuilder.h"
#include "Pipeline.h"
#include "PolycubeGenerator.h"
#include "HexQuality.h"
#include "HexSmoothing.h"
#include "HexSurfaceDistance.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "Labels.h"
#include "MeshValidator.h"
#include "PolycubeDeformation.h"
#include "PolycubeQuantization.h"
#include "TestMeshIO.h"
#include "Tetrahedralizer.h"
#include "ValidityChecker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

namespace polycube
{
namespace
{

TriangleMesh ReadModel(const std::string& name)
{
  TriangleMesh mesh;
  EXPECT_TRUE(testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh));
  EXPECT_TRUE(MeshValidator().CheckAndOrient(mesh).IsValid());
  return mesh;
}

std::vector<int> OptimizedLabels(const TriangleMesh& mesh, bool requireRealisable = true)
{
  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  options.requireRealisable = requireRealisable;
  const LabelOptimizer::Result result =
    LabelOptimizer(options).Run(mesh, InitialLabeling::Compute(mesh, LabelingOptions()).labels);
  EXPECT_TRUE(result.valid);
  return result.labels;
}

// The tetrahedraliser as the filter sets it up (EdgeLengthFactor 2.5, MinimumEdgeFraction 0.02).
Tetrahedralizer FilterTetrahedralizer()
{
  Tetrahedralizer tetrahedralizer;
  tetrahedralizer.SetEdgeLengthFactor(2.5);
  tetrahedralizer.SetMinimumEdgeFraction(0.02);
  return tetrahedralizer;
}

// The model with its optimised labeling and degenerate triangles repaired.
void PrepareLabels(const std::string& name, TriangleMesh& mesh, std::vector<int>& labels)
{
  mesh = ReadModel(name);
  labels = OptimizedLabels(mesh);
  ASSERT_GE(PolycubeDeformation::RelabelDegenerateTriangles(mesh, labels), 0);
  ASSERT_GE(PolycubeDeformation::RefineDegenerateTriangles(mesh, labels), 0);
}

// The same, tetrahedralised as the filter does: what PolycubeDeformation::Map is given.
void PrepareMap(const std::string& name, TriangleMesh& mesh, std::vector<int>& labels, TetMesh& tets)
{
  ASSERT_NO_FATAL_FAILURE(PrepareLabels(name, mesh, labels));
  Tetrahedralizer tetrahedralizer = FilterTetrahedralizer();
  ASSERT_TRUE(tetrahedralizer.Tetrahedralize(mesh, tets)) << tetrahedralizer.GetMessage();
}

// An injective map with planar charts.
void ExpectInjective(const PolycubeMapResult& map)
{
  EXPECT_EQ(map.invertedTets, 0);
  EXPECT_EQ(map.flippedBoundaryTriangles, 0);
  EXPECT_LT(map.planarityError, 1e-9);
}

// Quantises the map to about `target` hexes and builds the hex mesh with `builder` (by default
// HexMeshBuilder's defaults: automatic padding, smoothing with surface fitting, as the filter).
void BuildHexes(const TriangleMesh& mesh, const std::vector<int>& labels, const PolycubeMapResult& map, int target,
  HexMeshBuilderResult& built, const HexMeshBuilder& builder = HexMeshBuilder())
{
  QuantizedPolycube quantized;
  PolycubeQuantization quantization;
  quantization.SetTargetHexCount(target);
  ASSERT_TRUE(quantization.Quantize(mesh, map, quantized)) << quantized.message;
  ASSERT_TRUE(builder.Build(map.mesh, map.points, quantized, mesh, labels, built)) << built.message;
}

// Independent count of triangles whose three vertices are joined, through triangles of one
// other axis, into one plane: a flood fill per axis over the triangles of that axis.
int CountDegenerateTriangles(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  const int nv = mesh.NumberOfPoints();
  int count = 0;
  std::vector<std::vector<int>> component(3, std::vector<int>(nv, -1));
  for (int d = 0; d < 3; ++d)
  {
    // vertex -> triangles of axis d, flood over shared vertices.
    std::vector<std::vector<int>> vertexTriangles(nv);
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      if (LabelAxis(labels[t]) == d)
      {
        for (int v : mesh.Tri(t)) vertexTriangles[v].push_back(t);
      }
    }
    int next = 0;
    for (int seed = 0; seed < nv; ++seed)
    {
      if (component[d][seed] >= 0 || vertexTriangles[seed].empty()) continue;
      std::vector<int> stack = { seed };
      component[d][seed] = next;
      while (!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        for (int t : vertexTriangles[v])
        {
          for (int w : mesh.Tri(t))
          {
            if (component[d][w] < 0)
            {
              component[d][w] = next;
              stack.push_back(w);
            }
          }
        }
      }
      ++next;
    }
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = mesh.Tri(t);
    for (int d = 0; d < 3; ++d)
    {
      if (d != LabelAxis(labels[t]) && component[d][tri[0]] >= 0 && component[d][tri[0]] == component[d][tri[1]] &&
        component[d][tri[0]] == component[d][tri[2]])
      {
        ++count;
        break;
      }
    }
  }
  return count;
}

double TotalArea(const TriangleMesh& mesh)
{
  double area = 0.0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t) area += mesh.TriangleArea(t);
  return area;
}

// Labelings optimised for validity alone (requireRealisable off) have such triangles on fandisk
// and spot (Map used to reject them); relabeling plus splitting removes all, keeps the labeling
// valid and the geometry unchanged.
TEST(EndToEnd, DegenerateTrianglesRepaired)
{
  for (const char* name : { "fandisk.obj", "spot.obj" })
  {
    SCOPED_TRACE(name);
    TriangleMesh mesh = ReadModel(name);
    std::vector<int> labels = OptimizedLabels(mesh, false);
    const int before = CountDegenerateTriangles(mesh, labels);
    EXPECT_GT(before, 0);
    const double area = TotalArea(mesh), volume = mesh.SignedVolume();
    const int points = mesh.NumberOfPoints();

    const int relabeled = PolycubeDeformation::RelabelDegenerateTriangles(mesh, labels);
    EXPECT_GT(relabeled, 0);
    ValidityChecker checker;
    EXPECT_TRUE(checker.Evaluate(mesh, labels).enhancedValid);
    const int inserted = PolycubeDeformation::RefineDegenerateTriangles(mesh, labels);
    EXPECT_GE(inserted, 0);
    EXPECT_EQ(mesh.NumberOfPoints(), points + inserted);
    EXPECT_EQ(static_cast<int>(labels.size()), mesh.NumberOfTriangles());
    EXPECT_EQ(CountDegenerateTriangles(mesh, labels), 0);
    EXPECT_TRUE(checker.Evaluate(mesh, labels).enhancedValid);
    EXPECT_TRUE(MeshValidator().Check(mesh).IsValid());
    EXPECT_NEAR(TotalArea(mesh), area, 1e-9 * area);
    EXPECT_NEAR(mesh.SignedVolume(), volume, 1e-9 * std::abs(volume));
  }
}

// A triangle whose three vertices lie on a chart of another axis and whose edges are all chart
// boundaries: the split inserts its centroid, and the three parts inherit its label.
TEST(EndToEnd, SplitInheritsLabelsAndKeepsPoints)
{
  // Surface of a tetrahedron: triangle 0 is +Z, the three others one +X chart through all four
  // vertices.
  std::vector<Vec3> points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
  std::vector<Triangle> triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  TriangleMesh tet(points, triangles);
  tet.BuildAdjacency();
  std::vector<int> labels = { 4, 0, 0, 0 }; // one +Z triangle, its three neighbours +X
  ASSERT_EQ(CountDegenerateTriangles(tet, labels), 1);
  EXPECT_EQ(PolycubeDeformation::RefineDegenerateTriangles(tet, labels), 1);
  EXPECT_EQ(tet.NumberOfPoints(), 5);
  // Every edge of triangle 0 is a chart boundary: centroid split into three +Z triangles.
  EXPECT_EQ(tet.NumberOfTriangles(), 6);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), 4), 3);
  EXPECT_TRUE((tet.Point(4) - Vec3(1.0 / 3, 1.0 / 3, 0)).norm() < 1e-15);
  EXPECT_EQ(CountDegenerateTriangles(tet, labels), 0);
  EXPECT_NEAR(tet.SignedVolume(), 1.0 / 6.0, 1e-15);
}

// The worst-hex optimisation repairs an inverted hex that the guarded Laplacian cannot move.
TEST(EndToEnd, SmoothingRepairsInvertedHex)
{
  HexMesh mesh;
  const int n = 4;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        mesh.points.emplace_back(i, j, k);
        mesh.polycubePoints.emplace_back(i, j, k);
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        mesh.hexes.push_back({ id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
          id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) });
  // Push interior vertex (2,2,2) past its neighbour (3,3,3): the hexes around it invert.
  mesh.points[id(2, 2, 2)] = Eigen::Vector3d(3.3, 3.2, 3.4);
  ASSERT_GT(ComputeHexQuality(mesh).inverted, 0);
  // Boundary: the cube's own faces (two triangles each).
  std::vector<Vec3> sp = { Vec3(0, 0, 0), Vec3(n, 0, 0), Vec3(n, n, 0), Vec3(0, n, 0), Vec3(0, 0, n), Vec3(n, 0, n),
    Vec3(n, n, n), Vec3(0, n, n) };
  std::vector<Triangle> st = { { 0, 3, 2 }, { 0, 2, 1 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 }, { 0, 5, 4 }, { 3, 7, 6 },
    { 3, 6, 2 }, { 0, 4, 7 }, { 0, 7, 3 }, { 1, 2, 6 }, { 1, 6, 5 } };
  TriangleMesh surface(sp, st);
  surface.BuildAdjacency();

  HexMesh laplacianOnly = mesh;
  HexSmoothing plain;
  plain.SetOptimizationIterations(0);
  plain.Smooth(laplacianOnly, surface, {});
  EXPECT_GT(ComputeHexQuality(laplacianOnly).inverted, 0);

  HexSmoothingResult info;
  HexSmoothing().Smooth(mesh, surface, {}, &info);
  const HexQualityStatistics q = ComputeHexQuality(mesh);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.minimum, 0.5);
  EXPECT_GT(info.optimizedMoves, 0);
  // Boundary vertices stayed on the cube.
  for (const Eigen::Vector3d& p : mesh.points)
  {
    EXPECT_GE(p.minCoeff(), -1e-12);
    EXPECT_LE(p.maxCoeff(), n + 1e-12);
  }
}

// The core pipeline (the stages' entry points, as the filters call them) on mambo_B0 (19,964
// triangles): a hex mesh without inverted hexes, close to the surface.
TEST(EndToEnd, PipelineMeshesMamboWithinTargets)
{
  PipelineOptions options;
  options.optimization.numberOfThreads = 2;
  options.hex.targetHexCount = 2000;
  const PipelineResult run = Pipeline(options).Run(ReadModel("mambo_B0.obj"));
  ASSERT_TRUE(run.ok) << run.failedStage << ": " << run.message;
  std::vector<std::string> names;
  for (const PipelineStageRecord& stage : run.stages)
  {
    names.push_back(stage.name);
    EXPECT_TRUE(stage.ok) << stage.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{ "input", "label", "optimize", "classify", "deform", "extract" }));
  EXPECT_TRUE(run.optimization.valid);
  EXPECT_TRUE(run.validity.enhancedValid);
  EXPECT_TRUE(run.deformation.mapValid);
  EXPECT_EQ(run.deformation.map.invertedTets, 0);
  const HexMeshBuilderResult& built = run.hexes.built;
  EXPECT_GT(built.extraction.mesh.NumberOfHexes(), 1000);
  EXPECT_EQ(run.quality.inverted, 0);
  EXPECT_GT(run.quality.minimum, 0.5);
  EXPECT_GE(run.quality.mean, 0.85);
  EXPECT_LT(run.hexes.distance.relativeHausdorff, 0.01);
  EXPECT_TRUE(run.verdict.passed);
  EXPECT_TRUE(run.verdict.failures.empty());
  // Most polycube edges follow mambo's sharp edges: the full padding layer only costs quality
  // there (measured: minimum 0.50 with it, 0.89 without); the selective layer pads only the
  // charts with an edge on a smooth part of the surface and beats both (0.94).
  EXPECT_TRUE(built.paddedBuilt);
  EXPECT_LT(built.paddedQuality.minimum, built.unpaddedQuality.minimum);
  ASSERT_TRUE(built.selectiveBuilt);
  EXPECT_GT(built.selection.selectedCharts, 0);
  EXPECT_LT(built.selection.selectedCharts, built.selection.charts);
  EXPECT_GT(built.selectiveQuality.minimum, built.unpaddedQuality.minimum);
  EXPECT_TRUE(built.padded && built.paddedSelectively);
  EXPECT_LT(built.extraction.paddingHexes, 1000);
}

// A surface the pipeline cannot mesh: the run stops at the stage that rejects it, saying why.
TEST(EndToEnd, PipelineNamesTheStageThatFails)
{
  TriangleMesh open = ReadModel("mambo_B0.obj");
  std::vector<Vec3> points(open.NumberOfPoints());
  for (int i = 0; i < open.NumberOfPoints(); ++i)
  {
    points[i] = open.Point(i);
  }
  std::vector<Triangle> triangles;
  for (int t = 1; t < open.NumberOfTriangles(); ++t) // one triangle left out: an open surface
  {
    triangles.push_back(open.Tri(t));
  }
  TriangleMesh holed;
  holed.SetGeometry(std::move(points), std::move(triangles));
  const PipelineResult run = Pipeline().Run(holed);
  EXPECT_FALSE(run.ok);
  EXPECT_EQ(run.failedStage, "input");
  EXPECT_NE(run.message.find("open surface: 3 boundary edges"), std::string::npos) << run.message;
  ASSERT_EQ(run.stages.size(), 1u);
  EXPECT_FALSE(run.stages[0].ok);
}

// fandisk (12,946 triangles). Its I-GA labeling has a polycube edge that turns back (the fillet
// below the fin); TurningBoundaryRepair relabels it, and the map is injective (without the
// repair: 20 inverted tets). Hexes: the polycube edges along the fillet lie on a smooth part of
// the surface, where a hex with two faces on it is flat; the padding layer gives those hexes one
// face each and the automatic mode keeps it. The grown -X chart is a thin strip that 3000 hexes
// resolve coarsely: without the surface fitting of the smoothing the Hausdorff distance is
// 1.2 % of the diagonal there, with it 0.8 %.
// The fandisk map of the I-GA labeling after the turning-boundary repair.
void PrepareFandiskMap(TriangleMesh& mesh, std::vector<int>& labels, PolycubeMapResult& map)
{
  TetMesh tets;
  ASSERT_NO_FATAL_FAILURE(PrepareMap("fandisk.obj", mesh, labels, tets));
  EXPECT_TRUE(PolycubeDeformation().Map(mesh, labels, tets, map)) << map.message;
  ExpectInjective(map);
  ASSERT_FALSE(map.points.empty()) << map.message;
}

// Builds the hexes of `map` at `target` and checks the quality targets (no inverted hex, mean
// scaled Jacobian >= 0.85, relative Hausdorff distance below `maxHausdorff`); returns the distance.
void ExpectHexTargets(const char* model, const TriangleMesh& mesh, const std::vector<int>& labels,
  const PolycubeMapResult& map, int target, double maxHausdorff, double* hausdorff)
{
  HexMeshBuilderResult built;
  ASSERT_NO_FATAL_FAILURE(BuildHexes(mesh, labels, map, target, built));
  const HexMesh& hexes = built.extraction.mesh;
  const HexQualityStatistics q = ComputeHexQuality(hexes);
  const HexSurfaceDistanceResult d = ComputeHexSurfaceDistance(hexes, mesh);
  std::cout << "  " << model << ", target " << target << ": map " << map.invertedTets << " inverted tets; "
            << hexes.NumberOfHexes() << " hexes, SJ min " << q.minimum << " mean " << q.mean << ", Hausdorff "
            << d.relativeHausdorff << ", padded " << built.padded << "; without padding: "
            << built.unpaddedQuality.inverted << " inverted, min " << built.unpaddedQuality.minimum << std::endl;
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.minimum, 0.0);
  EXPECT_GE(q.mean, 0.85);
  EXPECT_LT(d.relativeHausdorff, maxHausdorff);
  *hausdorff = d.relativeHausdorff;
}

// fandisk's map (PrepareFandiskMap) and its hexes at `target` against the quality targets (< 1 %).
struct FandiskRun
{
  TriangleMesh mesh;
  std::vector<int> labels;
  PolycubeMapResult map;
  double hausdorff = 0.0;
};
void ExpectFandiskHexTargets(int target, FandiskRun& run)
{
  ASSERT_NO_FATAL_FAILURE(PrepareFandiskMap(run.mesh, run.labels, run.map));
  ASSERT_NO_FATAL_FAILURE(ExpectHexTargets("fandisk", run.mesh, run.labels, run.map, target, 0.01, &run.hausdorff));
}

TEST(EndToEnd, FandiskMapIsInjectiveAndHexesHaveNoInversion)
{
  FandiskRun run;
  ASSERT_NO_FATAL_FAILURE(ExpectFandiskHexTargets(3000, run));
  const TriangleMesh& mesh = run.mesh;
  const std::vector<int>& labels = run.labels;
  const PolycubeMapResult& map = run.map;
  const double hausdorff = run.hausdorff;
  // The same map without the fidelity guard and fitting: the smoothing alone is farther off.
  HexMeshBuilder unfitted;
  unfitted.Smoother().SetFittingTolerance(0.0);
  HexMeshBuilderResult plain;
  ASSERT_NO_FATAL_FAILURE(BuildHexes(mesh, labels, map, 3000, plain, unfitted));
  const double plainHausdorff = ComputeHexSurfaceDistance(plain.extraction.mesh, mesh).relativeHausdorff;
  std::cout << "  fandisk, target 3000 without fitting: Hausdorff " << plainHausdorff << std::endl;
  EXPECT_GT(plainHausdorff, hausdorff + 0.002);
}

// The same at 12,000 target hexes. (This, the 3000-hex test and spot's are skipped by the
// sanitizer stage, over 13 min each under ASan; Documentation/Reliability.md.)
TEST(EndToEnd, FandiskHexesAt12000)
{
  FandiskRun run;
  ASSERT_NO_FATAL_FAILURE(ExpectFandiskHexTargets(12000, run));
}

// spot (5,856 triangles) at the default 3000 hexes: after the facing-away repair of its
// labeling no hex is inverted (before it: 1 to 2, crease hexes). This set-up's map still has
// inverted tets at the corners of tiny charts (the filter's corner-split retry removes them on
// the product path, CLI.HexTargetsSpot). Without the surface fitting the Hausdorff distance is
// 2.1 %, at the tail (thinner than a hex), which the fitting reaches.
TEST(EndToEnd, SpotHexMeshHasNoInvertedHex)
{
  TriangleMesh mesh;
  std::vector<int> labels;
  TetMesh tets;
  ASSERT_NO_FATAL_FAILURE(PrepareMap("spot.obj", mesh, labels, tets));
  PolycubeMapResult map;
  PolycubeDeformation().Map(mesh, labels, tets, map);
  ASSERT_FALSE(map.points.empty()) << map.message;
  double hausdorff = 0.0;
  ASSERT_NO_FATAL_FAILURE(ExpectHexTargets("spot", mesh, labels, map, 3000, 0.0125, &hausdorff));
}

// spot's first map folds triangles that alone span a chart corner (beside the ears);
// SplitCornerSpanningTriangles, as the deformation filter applies it after a failed map, gives
// those charts interior vertices there. With this set-up 4 + 4 defects become 1 + 0; through the
// filter (CLI.RunSpotMapIsInjective) 2 + 2 become 0 + 0. The first map's refinement stops after
// a few outer iterations instead of all 40, since only triangles at those corners stay flipped;
// as the second map is not valid here, the first is then refined in full and compared, so the
// outcome is the one without the early stop.
TEST(EndToEnd, SpotCornerSplitsReduceTheMapDefects)
{
  TriangleMesh mesh;
  std::vector<int> labels;
  ASSERT_NO_FATAL_FAILURE(PrepareLabels("spot.obj", mesh, labels));
  const int triangles = mesh.NumberOfTriangles();
  Tetrahedralizer tetrahedralizer = FilterTetrahedralizer();
  TetMesh tets;
  ASSERT_TRUE(tetrahedralizer.Tetrahedralize(mesh, tets));
  PolycubeMapResult unsplit;
  PolycubeDeformation().Map(mesh, labels, tets, unsplit);
  const int unsplitDefects = unsplit.invertedTets + unsplit.flippedBoundaryTriangles;
  EXPECT_GT(unsplitDefects, 0);
  EXPECT_EQ(unsplit.untangleIterations, PolycubeDeformation().GetMaxUntangleIterations());

  PolycubeMapResult map;
  TetrahedralizeAndMapRecord record;
  ASSERT_TRUE(PolycubeDeformation().TetrahedralizeAndMap(tetrahedralizer, mesh, labels, map, &record));
  EXPECT_TRUE(record.firstMapStoppedEarly);
  EXPECT_LT(record.firstUntangleIterations, unsplit.untangleIterations / 2);
  EXPECT_EQ(record.firstInvertedTets, unsplit.invertedTets);
  EXPECT_EQ(record.firstFlippedBoundaryTriangles, unsplit.flippedBoundaryTriangles);
  EXPECT_GT(record.cornerSplits, 0);
  EXPECT_EQ(mesh.NumberOfTriangles(), triangles + 2 * record.cornerSplits);
  EXPECT_TRUE(MeshValidator().CheckAndOrient(mesh).IsValid());
  EXPECT_TRUE(ValidityChecker().Evaluate(mesh, labels).enhancedValid);
  EXPECT_LT(map.invertedTets + map.flippedBoundaryTriangles, unsplitDefects);
  EXPECT_EQ(map.flippedBoundaryTriangles, 0);
  EXPECT_LT(map.planarityError, 1e-9);
  std::cout << "  spot: first map " << record.firstInvertedTets << " inverted tets + "
            << record.firstFlippedBoundaryTriangles << " flipped, stopped after " << record.firstUntangleIterations
            << " of " << unsplit.untangleIterations << " outer iterations; " << record.cornerSplits
            << " corner splits; second map " << map.invertedTets << " + " << map.flippedBoundaryTriangles << std::endl;
}

// The refinement gives up on a map that still has too many inverted tets after
// HopelessCheckIterations outer iterations (the default fraction, 0.5 % of the tets, is for maps
// like a remeshed screw thread's, 2.3 %; spot's map here keeps about 0.02 %, so a fraction below
// that makes it hopeless): it stops there, says so in its message, and fails.
TEST(EndToEnd, HopelessMapStopsAfterFiveIterations)
{
  TriangleMesh mesh;
  std::vector<int> labels;
  TetMesh tets;
  ASSERT_NO_FATAL_FAILURE(PrepareMap("spot.obj", mesh, labels, tets));
  PolycubeMapResult full;
  PolycubeDeformation().Map(mesh, labels, tets, full);
  ASSERT_FALSE(full.ok);
  EXPECT_FALSE(full.stoppedAsHopeless);
  EXPECT_EQ(full.untangleIterations, PolycubeDeformation().GetMaxUntangleIterations());

  PolycubeDeformation strict;
  strict.SetHopelessInvertedFraction(1e-5);
  PolycubeMapResult stopped;
  strict.Map(mesh, labels, tets, stopped);
  EXPECT_FALSE(stopped.ok);
  EXPECT_TRUE(stopped.stoppedAsHopeless);
  EXPECT_EQ(stopped.untangleIterations, PolycubeDeformation::HopelessCheckIterations);
  EXPECT_GT(stopped.invertedTets, 0);
  EXPECT_NE(stopped.message.find("the refinement stopped after 5 iterations"), std::string::npos) << stopped.message;
}

// rocker-arm (20,088 triangles) with its optimised labeling: ARAP leaves chart boundaries that
// turn back beside corners; straightening them (PolycubeMapResult::straightenedEdges) is what
// makes this map injective (without it 10 tets stay inverted).
TEST(EndToEnd, RockerArmMapIsInjectiveAfterStraightening)
{
  TriangleMesh mesh;
  std::vector<int> labels;
  TetMesh tets;
  ASSERT_NO_FATAL_FAILURE(PrepareMap("rocker-arm.obj", mesh, labels, tets));
  PolycubeMapResult map;
  EXPECT_TRUE(PolycubeDeformation().Map(mesh, labels, tets, map)) << map.message;
  ExpectInjective(map);
  EXPECT_GT(map.straightenedEdges, 0);
}

} // namespace
} // namespace polycube

namespace polycube
{
// A solid with a cavity (a 3x3x3 block without its middle voxel): one solid, two shells. The
// pipeline labels both, leaves the cavity out of the tets, maps both shells to polycubes and
// fills only the solid with hexes.
TEST(EndToEnd, PipelineMeshesASolidWithACavity)
{
  testing::ExactPolycube outer, inner;
  // Fine enough triangles for the distance of the exact flat faces to be certified.
  ASSERT_TRUE(testing::MakeVoxelPolycube(testing::shapes::Cube(3), 6, outer));
  ASSERT_TRUE(testing::MakeVoxelPolycube({ { 1, 1, 1 } }, 6, inner));
  PipelineOptions options;
  options.optimization.numberOfThreads = 2;
  options.hex.targetHexCount = 3000;
  const PipelineResult run = Pipeline(options).Run(testing::CombineShells(outer.mesh, inner.mesh));
  ASSERT_TRUE(run.ok) << run.failedStage << ": " << run.message;
  EXPECT_EQ(run.validation.cavities, 1);
  EXPECT_TRUE(run.validity.enhancedValid);
  EXPECT_TRUE(run.verdict.passed) << (run.verdict.failures.empty() ? "" : run.verdict.failures[0]);
  // No tet and no hex in the cavity [1,2]^3; the hexes fill the 26 voxels of the solid.
  const TetMesh& tets = run.deformation.map.mesh;
  int tetsInCavity = 0;
  for (const Tet& t : tets.tets)
  {
    const Vec3 c = (tets.points[t[0]] + tets.points[t[1]] + tets.points[t[2]] + tets.points[t[3]]) / 4.0;
    tetsInCavity += (c.array() > 1.0).all() && (c.array() < 2.0).all();
  }
  EXPECT_EQ(tetsInCavity, 0);
  const HexMesh& hexes = run.hexes.built.extraction.mesh;
  double volume = 0.0;
  int hexesInCavity = 0;
  for (int h = 0; h < hexes.NumberOfHexes(); ++h)
  {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 8; ++k)
    {
      c += hexes.points[hexes.hexes[h][k]] / 8.0;
    }
    hexesInCavity += (c.array() > 1.0).all() && (c.array() < 2.0).all();
    // Six tets around the diagonal from corner 0 to corner 6 (VTK order).
    const int fan[6][2] = { { 1, 2 }, { 2, 3 }, { 3, 7 }, { 7, 4 }, { 4, 5 }, { 5, 1 } };
    const Vec3& a = hexes.points[hexes.hexes[h][0]];
    const Vec3& d = hexes.points[hexes.hexes[h][6]];
    for (const auto& f : fan)
    {
      const Vec3& b = hexes.points[hexes.hexes[h][f[0]]];
      const Vec3& e = hexes.points[hexes.hexes[h][f[1]]];
      volume += (b - a).cross(e - a).dot(d - a) / 6.0;
    }
  }
  EXPECT_EQ(hexesInCavity, 0);
  EXPECT_NEAR(volume, 26.0, 0.26);
}
} // namespace polycube

namespace polycube
{

TEST(EndToEnd, LargeSurfaceIsMappedOnTheProxyAndMeshedOnTheSurface)
{
  // A smooth, displaced staircase of 7,200 triangles, searched on a proxy of about 900: the map
  // is built on the proxy, the hexes are fitted to and measured against the surface itself.
  testing::ExactPolycube shape;
  ASSERT_TRUE(testing::MakeVoxelPolycube(testing::shapes::Staircase(), 10, shape));
  testing::DisplaceSmoothly(shape.mesh, 0.2, 5);
  PipelineOptions options;
  options.optimization.numberOfThreads = 2;
  options.optimization.proxyTriangles = 900;
  options.hex.targetHexCount = 2000;
  const PipelineResult run = Pipeline(options).Run(shape.mesh);
  ASSERT_TRUE(run.ok) << run.failedStage << ": " << run.message;
  EXPECT_TRUE(run.mapOnProxy);
  EXPECT_EQ(run.deformation.surface.NumberOfTriangles(), run.optimization.proxyTriangles);
  EXPECT_EQ(run.quality.inverted, 0);
  std::cout << "proxy " << run.optimization.proxyTriangles << " triangles, " << run.hexes.built.extraction.mesh.NumberOfHexes() << " hexes, Hausdorff bound "
            << run.hexes.hausdorffBound << (run.hexes.distance.certified ? " (certified)" : "") << "\n";
  EXPECT_LT(run.hexes.hausdorffBound, 0.01);
  // Measured against the surface: its far side from the proxy's flat facets is within reach.
  const HexSurfaceDistanceResult toSurface = ComputeHexSurfaceDistance(run.hexes.built.extraction.mesh, run.surface);
  EXPECT_NEAR(toSurface.relativeHausdorff, run.hexes.distance.relativeHausdorff, 1e-9);

  options.mapOnProxy = false;
  const PipelineResult onSurface = Pipeline(options).Run(shape.mesh);
  ASSERT_TRUE(onSurface.ok) << onSurface.failedStage << ": " << onSurface.message;
  EXPECT_FALSE(onSurface.mapOnProxy);
  EXPECT_EQ(onSurface.deformation.surface.NumberOfTriangles(), shape.mesh.NumberOfTriangles());
}

} // namespace polycube
