#include "FacingAwayRepair.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "LabelOptimizerEngine.h"
#include "MeshValidator.h"
#include "PolycubeGenerator.h"
#include "RealisabilityChecker.h"
#include "TestMeshIO.h"
#include "ValidityChecker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

using namespace polycube;

namespace
{
struct Model
{
  TriangleMesh mesh;
  std::vector<int> start;
};

// Models and their graph-cut labelings, loaded once per test executable.
const Model& LoadModel(const std::string& name)
{
  static std::map<std::string, Model> cache;
  auto it = cache.find(name);
  if (it == cache.end())
  {
    Model model;
    EXPECT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, model.mesh));
    EXPECT_TRUE(MeshValidator().CheckAndOrient(model.mesh).IsValid());
    model.start = InitialLabeling::Compute(model.mesh, LabelingOptions()).labels;
    it = cache.emplace(name, std::move(model)).first;
  }
  return it->second;
}

void PrintRun(const std::string& name, const LabelOptimizer::Result& r)
{
  std::printf("%s: %s after %d generations, %lld evaluations, %.2f s, %d triangles changed\n", name.c_str(),
    r.valid ? "valid" : "NOT valid", r.generations, r.evaluations, r.seconds, r.changedTriangles);
  std::printf("  %5s %12s %6s %6s %8s %8s %7s %8s\n", "gen", "fitness", "Ev", "inv", "Ef", "Ec", "charts", "seconds");
  const size_t n = r.history.size();
  for (size_t i = 0; i < n; ++i)
  {
    const LabelOptimizer::GenerationRecord& h = r.history[i];
    if (i < 5 || i + 1 == n || h.generation % 10 == 0)
    {
      std::printf("  %5d %12.4f %6d %6d %8.4f %8.3f %7d %8.2f\n", h.generation, h.best.total, h.best.validityEnergy,
        h.best.invalidityScore, h.best.fidelity, h.best.compactness, h.best.charts, h.seconds);
    }
  }
  std::printf("  result: Ev %d, invalidity %d, Ew %.4f, Ef %.4f (start %.4f), Ec %.3f (start %.3f), charts %d (start %d)\n",
    r.fitness.validityEnergy, r.fitness.invalidityScore, r.fitness.distortion, r.fitness.fidelity,
    r.startFitness.fidelity, r.fitness.compactness, r.startFitness.compactness, r.fitness.charts,
    r.startFitness.charts);
}

LabelOptimizer::Result Optimize(const Model& model, LabelOptimizer::Options options = LabelOptimizer::Options())
{
  if (options.numberOfThreads == 0)
  {
    options.numberOfThreads = 2;
  }
  return LabelOptimizer(options).Run(model.mesh, model.start);
}

// The same search with Ew in the search and without it; both must find a valid labeling.
std::pair<LabelOptimizer::Result, LabelOptimizer::Result> OptimizeWithAndWithoutDistortion(const Model& model)
{
  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  options.distortionInSearch = true;
  std::pair<LabelOptimizer::Result, LabelOptimizer::Result> runs;
  runs.first = Optimize(model, options);
  options.distortionInSearch = false;
  runs.second = Optimize(model, options);
  EXPECT_TRUE(runs.first.valid);
  EXPECT_TRUE(runs.second.valid);
  return runs;
}

// The checker's own verdict on a result (independent of the optimiser's bookkeeping).
void ExpectValidByTheorem(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  ValidityChecker checker;
  const ValidityReport& report = checker.Evaluate(mesh, labels);
  EXPECT_TRUE(report.enhancedValid);
  EXPECT_EQ(report.validityEnergy, 0);
  for (const std::string& f : report.failures)
  {
    ADD_FAILURE() << f;
  }
  // What PolycubeDeformation::Map checks before solving (requireRealisable is on by default).
  RealisabilityChecker realisability;
  const RealisabilityReport& r = realisability.Evaluate(mesh, labels);
  EXPECT_EQ(r.Total(), 0) << "opposite edges " << r.oppositeEdges << ", charts missing an axis "
                          << r.chartsMissingAxis << ", flattened triangles " << r.flattenedTriangles;
}

// Largest fidelity loss accepted per model: realisability costs spot a -Y chart under the
// head and rocker-arm most of its -Y lobes (measured 0.0217 and 0.0759 with the default seed).
double FidelityAllowance(const std::string& name)
{
  return name == "rocker-arm.obj" ? 0.09 : name == "spot.obj" ? 0.03 : 0.01;
}
} // namespace

class RealModel : public ::testing::TestWithParam<const char*>
{
};

TEST_P(RealModel, DefaultRunIsValidByTheTheorem)
{
  const Model& model = LoadModel(GetParam());
  const LabelOptimizer::Result result = Optimize(model);
  PrintRun(GetParam(), result);
  EXPECT_TRUE(result.valid);
  EXPECT_EQ(result.fitness.validityEnergy, 0);
  ExpectValidByTheorem(model.mesh, result.labels);
  // The start fitness and the change count agree with the labelings themselves.
  const LabelOptimizer evaluator;
  EXPECT_EQ(evaluator.Evaluate(model.mesh, model.start).validityEnergy, result.startFitness.validityEnergy);
  int changed = 0;
  for (size_t t = 0; t < model.start.size(); ++t)
  {
    changed += model.start[t] != result.labels[t];
  }
  EXPECT_EQ(changed, result.changedTriangles);
  // Fixing a few defects must not wreck fidelity.
  EXPECT_LT(result.fitness.fidelity, result.startFitness.fidelity + FidelityAllowance(GetParam()));
  EXPECT_EQ(result.fitness.realisabilityDefects, 0);
  ASSERT_FALSE(result.history.empty());
  EXPECT_EQ(result.history.back().generation, result.generations);
}

INSTANTIATE_TEST_SUITE_P(Models, RealModel, ::testing::Values("fandisk.obj", "spot.obj", "mambo_B0.obj", "rocker-arm.obj"),
  [](const ::testing::TestParamInfo<const char*>& info) {
    std::string name = info.param;
    name = name.substr(0, name.find('.'));
    name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
    return name;
  });

// A search for validity that stalls starts again from its best labeling with a new population:
// with a stall limit of a few generations the search on rocker-arm stops invalid, and its
// restarts, each under the same limit, carry it on to a valid labeling.
TEST(LabelOptimizer, StalledSearchRestartsFromItsBestLabeling)
{
  const Model& model = LoadModel("rocker-arm.obj");
  LabelOptimizer::Options options;
  options.invalidStallGenerations = 4;
  options.restartStallGenerations = 4;
  options.restarts = 0;
  const LabelOptimizer::Result stopped = Optimize(model, options);
  PrintRun("rocker-arm, no restarts", stopped);
  EXPECT_FALSE(stopped.valid);
  EXPECT_EQ(stopped.restarts, 0);

  options.restarts = 40;
  const LabelOptimizer::Result restarted = Optimize(model, options);
  PrintRun("rocker-arm, restarts", restarted);
  EXPECT_TRUE(restarted.valid);
  EXPECT_GE(restarted.restarts, 1);
  ExpectValidByTheorem(model.mesh, restarted.labels);
  // One history, generation after generation, through the restarts; the first generations are
  // those of the run without restarts.
  ASSERT_EQ(static_cast<int>(restarted.history.size()), restarted.generations);
  for (int g = 0; g < restarted.generations; ++g)
  {
    EXPECT_EQ(restarted.history[g].generation, g + 1);
  }
  ASSERT_GE(restarted.generations, stopped.generations);
  for (int g = 0; g < stopped.generations; ++g)
  {
    EXPECT_EQ(restarted.history[g].best.total, stopped.history[g].best.total);
  }
}

TEST(LabelOptimizer, ChangeableTrianglesBoundTheSearch)
{
  // spot's graph cut is not valid; with only the triangles of x > 0 changeable, every other
  // triangle ends with its start label, and the search still changes some of the others.
  const Model& model = LoadModel("spot.obj");
  LabelOptimizer::Options options;
  options.maximumGenerations = 20;
  const int nt = model.mesh.NumberOfTriangles();
  options.changeableTriangles.assign(nt, 0);
  for (int t = 0; t < nt; ++t)
  {
    options.changeableTriangles[t] = model.mesh.TriangleCentroid(t).x() > 0.0;
  }
  const LabelOptimizer::Result result = Optimize(model, options);
  PrintRun("spot, x > 0 changeable", result);
  int changedInside = 0, changedOutside = 0;
  for (int t = 0; t < nt; ++t)
  {
    (options.changeableTriangles[t] ? changedInside : changedOutside) += result.labels[t] != model.start[t];
  }
  EXPECT_EQ(changedOutside, 0);
  EXPECT_GT(changedInside, 0);
}

TEST(LabelOptimizer, ExactPolycubeLabelingIsReturnedUnchanged)
{
  using namespace polycube::testing::shapes;
  for (const auto& voxels : { Cube(2), LShape(), Staircase(), Ring(), CubeWithTunnel(), FourConnectedV6(), SixConnectedV6() })
  {
    polycube::testing::ExactPolycube shape;
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 2, shape));
    LabelOptimizer::Options options;
    options.numberOfThreads = 2;
    const LabelOptimizer::Result result = LabelOptimizer(options).Run(shape.mesh, shape.labels);
    EXPECT_TRUE(result.valid);
    EXPECT_EQ(result.changedTriangles, 0);
    EXPECT_EQ(result.labels, shape.labels);
    EXPECT_NEAR(result.fitness.fidelity, 0.0, 1e-12);
    EXPECT_LE(result.fitness.distortion, 1e-9);
    EXPECT_GT(result.evaluations, 1); // it searched, and found nothing better
  }
}

// A shape region: a 3x3x1 slab with a one-voxel bump on top, its bump flattened into the top
// chart (every bump triangle labeled +Z: a box, valid, so the search keeps it). With the region
// at the bump and n . d >= 0.5 required there, the bump's sides must get their own charts: the
// search gives the bump back (its 4 side charts), valid, with no shape defect left. At the
// pipeline's n . d >= 0 the flattened sides (n . d = 0) are no defect.
TEST(LabelOptimizer, ShapeRegionGivesAFlattenedBumpItsCharts)
{
  std::vector<polycube::testing::Voxel> voxels;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) voxels.push_back({ x, y, 0 });
  voxels.push_back({ 1, 1, 1 });
  polycube::testing::ExactPolycube shape;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 3, shape));
  std::vector<int> flattened = shape.labels;
  int bumpSides = 0;
  for (int t = 0; t < shape.mesh.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = shape.mesh.Tri(t);
    const Vec3 c = (shape.mesh.Point(tri[0]) + shape.mesh.Point(tri[1]) + shape.mesh.Point(tri[2])) / 3.0;
    if (c.z() > 1.0 + 1e-9 && shape.labels[t] != 4)
    {
      flattened[t] = 4; // +Z
      ++bumpSides;
    }
  }
  ASSERT_EQ(bumpSides, 4 * 3 * 3 * 2);
  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  const LabelOptimizer::Result kept = LabelOptimizer(options).Run(shape.mesh, flattened);
  ASSERT_TRUE(kept.valid);
  EXPECT_EQ(kept.fitness.charts, 6) << "without a region, the box is kept";

  options.shapeRegionPoints = { Vec3(1.5, 1.5, 1.5) };
  options.shapeRegionRadius = 1.0; // the bump's sides and top, not the slab's sides
  options.shapeRegionMinimumAlignment = 0.0;
  EXPECT_EQ(LabelOptimizer(options).Evaluate(shape.mesh, flattened).shapeDefects, 0);
  options.shapeRegionMinimumAlignment = 0.5;
  const LabelOptimizer::Fitness before = LabelOptimizer(options).Evaluate(shape.mesh, flattened);
  EXPECT_EQ(before.shapeDefects, bumpSides);
  EXPECT_FALSE(before.valid);
  const LabelOptimizer::Result result = LabelOptimizer(options).Run(shape.mesh, flattened);
  ASSERT_TRUE(result.valid);
  EXPECT_EQ(result.fitness.shapeDefects, 0);
  EXPECT_EQ(result.fitness.charts, 11) << "the slab's 6, the bump's 4 sides and its top";
  ExpectValidByTheorem(shape.mesh, result.labels);
  EXPECT_GT(result.operators[static_cast<int>(LabelOptimizer::Operator::EveryLabelCut)].children, 0);
}

// The 4-connected V6 of two crossing bars (voxels (0,0,0), (1,0,0) along x below, (0,0,1),
// (0,1,1) along y above) split into two V5: the -Z chart under the upper bar gives a half-voxel
// square at the V6 to the +X chart, so +X and +Y share an edge of 2 mesh edges from (0.5,1,1)
// to (1,1,1), with -Z at one end and +Z at the other. Still valid (the theorem counts two V5
// as one V6). Merging the corners of that edge gives the V6 back, valid, every time.
TEST(LabelOptimizer, MergeCornersTurnsTwoV5IntoTheV6OfCrossingBars)
{
  polycube::testing::ExactPolycube shape;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::FourConnectedV6(), 4, shape));
  std::vector<int> split = shape.labels;
  int moved = 0;
  for (int t = 0; t < shape.mesh.NumberOfTriangles(); ++t)
  {
    const Vec3 c = shape.mesh.TriangleCentroid(t);
    if (shape.labels[t] == 5 && std::abs(c.z() - 1.0) < 1e-9 && c.x() > 0.5 && c.y() < 1.5)
    {
      split[t] = 0; // -Z -> +X
      ++moved;
    }
  }
  ASSERT_EQ(moved, 8);
  ValidityChecker checker;
  const ValidityReport before = checker.Evaluate(shape.mesh, split);
  ASSERT_TRUE(before.enhancedValid);
  ASSERT_EQ(before.nV6, 0);
  ASSERT_EQ(before.nV5, shape.truth.nV5 + 2);

  LabelOptimizer::Options options;
  options.cornerMergeProbability = 1.0;
  const optimizer::Engine engine(shape.mesh, options, &split);
  optimizer::Workspace ws;
  engine.ConfigureChecker(ws);
  optimizer::Individual parent;
  parent.labels = split;
  engine.Evaluate(ws, parent, false);
  // Keep the one edge between the two new V5 (the edge through (0.75, 1, 1)).
  int edge = -1;
  for (int k = 0; k < parent.NumberOfMergeableEdges(); ++k)
  {
    for (int i = parent.mergeStart[k]; i < parent.mergeStart[k + 1]; ++i)
    {
      edge = (shape.mesh.Point(parent.mergePaths[i]) - Vec3(0.75, 1, 1)).norm() < 1e-9 ? k : edge;
    }
  }
  ASSERT_GE(edge, 0);
  parent.mergePaths.assign(parent.mergePaths.begin() + parent.mergeStart[edge], parent.mergePaths.begin() + parent.mergeStart[edge + 1]);
  parent.mergeStart = { 0, static_cast<int>(parent.mergePaths.size()) };
  EXPECT_EQ(parent.mergePaths.size(), 3u);
  for (std::uint64_t draw = 0; draw < 8; ++draw)
  {
    optimizer::Random random(1, 0, draw);
    std::vector<int> merged = split;
    ASSERT_TRUE(engine.MergeCorners(ws, random, parent, merged));
    const ValidityReport after = checker.Evaluate(shape.mesh, merged);
    EXPECT_TRUE(after.enhancedValid) << "draw " << draw << ": " << (after.failures.empty() ? "" : after.failures[0]);
    EXPECT_EQ(after.nV6ByConnectivity[4], 1) << "draw " << draw;
    EXPECT_EQ(after.nV5, shape.truth.nV5) << "draw " << draw;
    EXPECT_EQ(after.nV3, shape.truth.nV3) << "draw " << draw;
    const Vec3 meeting(0.75, 1, 1);
    for (int v = 0; v < shape.mesh.NumberOfPoints(); ++v)
    {
      if (after.cornerType[v] == 6)
      {
        EXPECT_NEAR((shape.mesh.Point(v) - meeting).norm(), 0.0, 1e-9) << "the V6 is the edge's middle vertex";
      }
    }
  }
  // Corners that are no V5 pair, or a V6 already there, offer no edge.
  optimizer::Individual exact;
  exact.labels = shape.labels;
  engine.Evaluate(ws, exact, false);
  for (int k = 0; k < exact.NumberOfMergeableEdges(); ++k)
  {
    for (int i = exact.mergeStart[k]; i < exact.mergeStart[k + 1]; ++i)
    {
      EXPECT_GT((shape.mesh.Point(exact.mergePaths[i]) - Vec3(1, 1, 1)).norm(), 1e-9);
    }
  }
}

TEST(LabelOptimizer, SameSeedGivesSameLabelsForAnyThreadCount)
{
  const Model& model = LoadModel("spot.obj");
  LabelOptimizer::Options options;
  options.seed = 42;
  options.numberOfThreads = 1;
  const LabelOptimizer::Result one = Optimize(model, options);
  options.numberOfThreads = 2;
  const LabelOptimizer::Result two = Optimize(model, options);
  const LabelOptimizer::Result again = Optimize(model, options);
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(two.labels, again.labels);
  EXPECT_EQ(one.generations, two.generations);
  EXPECT_EQ(one.evaluations, again.evaluations);
  ASSERT_EQ(one.history.size(), two.history.size());
  for (size_t i = 0; i < one.history.size(); ++i)
  {
    EXPECT_EQ(one.history[i].best.total, two.history[i].best.total);
  }
  // Another seed explores differently.
  options.seed = 43;
  const LabelOptimizer::Result other = Optimize(model, options);
  EXPECT_NE(other.labels, two.labels);
}

// The paper's fitness counts Ew while the population evolves: every valid best individual of the
// history carries its distortion, and the search ends on a lower Ew than one that ignores it
// until the final choice (spot, seed 1: 0.90 against 1.08 when measured).
TEST(LabelOptimizer, DistortionCountsDuringTheSearch)
{
  const Model& model = LoadModel("spot.obj");
  const auto [with, without] = OptimizeWithAndWithoutDistortion(model);
  ASSERT_TRUE(with.valid && without.valid);
  int validGenerations = 0;
  for (const LabelOptimizer::GenerationRecord& record : with.history)
  {
    if (record.best.valid)
    {
      ++validGenerations;
      EXPECT_TRUE(record.best.hasDistortion) << "generation " << record.generation;
      EXPECT_GT(record.best.distortion, 0.0);
    }
  }
  EXPECT_GT(validGenerations, 0);
  for (const LabelOptimizer::GenerationRecord& record : without.history)
  {
    EXPECT_FALSE(record.best.hasDistortion);
  }
  EXPECT_TRUE(with.fitness.hasDistortion);
  EXPECT_LT(with.fitness.distortion, 0.9 * without.fitness.distortion);
  // Ew of the start labeling (invalid here) is reported too.
  EXPECT_FALSE(with.startFitness.valid);
  EXPECT_GT(with.startDistortion, 0.0);
  EXPECT_EQ(with.startDistortion, LabelOptimizer::Distortion(model.mesh, model.start));
  std::printf("spot: Ew %.3f -> %.3f with Ew in the search, %.3f without (%d / %d generations)\n",
    with.startDistortion, with.fitness.distortion, without.fitness.distortion, with.generations, without.generations);
}

// On a surface of more than twice distortionProxyTriangles, Ew during the search is that of the
// coarse remeshing; the labeling returned carries the exact Ew of its own triangles, and the
// search still ends on a lower Ew than one that ignores it (fandisk, seed 1: 0.291 against 0.344
// when measured).
TEST(LabelOptimizer, CoarseDistortionSteersTheSearchAndTheResultGetsTheExactOne)
{
  const Model& model = LoadModel("fandisk.obj");
  ASSERT_GT(model.mesh.NumberOfTriangles(), 2 * LabelOptimizer::Options().distortionProxyTriangles);
  const auto [coarse, without] = OptimizeWithAndWithoutDistortion(model);
  ASSERT_TRUE(coarse.valid && without.valid);
  int coarseGenerations = 0;
  for (const LabelOptimizer::GenerationRecord& record : coarse.history)
  {
    coarseGenerations += record.best.valid && record.best.hasDistortion && record.best.coarseDistortion;
  }
  EXPECT_GT(coarseGenerations, 0);
  EXPECT_TRUE(coarse.fitness.hasDistortion);
  EXPECT_FALSE(coarse.fitness.coarseDistortion);
  EXPECT_EQ(coarse.fitness.distortion, LabelOptimizer::Distortion(model.mesh, coarse.labels));
  EXPECT_LT(coarse.fitness.distortion, 0.95 * without.fitness.distortion);
  // The stop rule reads the fitness without Ew: not many more generations than without it.
  EXPECT_LE(coarse.generations, 2 * without.generations);
  std::printf("fandisk: Ew %.3f with the coarse Ew in the search (%d generations), %.3f without (%d)\n",
    coarse.fitness.distortion, coarse.generations, without.fitness.distortion, without.generations);
}

// Every child is counted for each kind of variation it came from; on spot (its graph cut has
// Ev 24) the defect-aimed mutations lower the validity term of some children.
TEST(LabelOptimizer, OperatorRecordsAccountForEveryChild)
{
  const Model& model = LoadModel("spot.obj");
  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  const LabelOptimizer::Result result = Optimize(model, options);
  ASSERT_EQ(result.operators.size(), static_cast<size_t>(LabelOptimizer::Operator::Count));
  const long long children = result.evaluations - 1; // the start is evaluated too
  long long counted = 0, kept = 0;
  for (const LabelOptimizer::OperatorRecord& r : result.operators)
  {
    EXPECT_LE(r.survived, r.children);
    EXPECT_LE(r.validityDrops, r.children);
    EXPECT_LE(r.bestValidityDrops, r.children);
    counted += r.children;
    kept += r.survived;
  }
  EXPECT_GE(counted, children);
  EXPECT_LE(counted, children * (options.maximumMutations + options.maximumEscalation));
  EXPECT_GT(kept, 0);
  EXPECT_LE(kept, static_cast<long long>(result.generations) * options.populationSize);
  auto record = [&](LabelOptimizer::Operator op) { return result.operators[static_cast<int>(op)]; };
  EXPECT_GT(record(LabelOptimizer::Operator::Crossover).children, 0);
  EXPECT_GT(record(LabelOptimizer::Operator::DefectCut).validityDrops +
      record(LabelOptimizer::Operator::DefectRelabel).validityDrops,
    0);
  EXPECT_EQ(record(LabelOptimizer::Operator::Revert).validityDrops, 0) << "reverting runs on valid parents only";
}

TEST(LabelOptimizer, LabelingWeightsReachTheLocalGraphCut)
{
  const Model& model = LoadModel("fandisk.obj");
  LabelOptimizer::Options options;
  options.maximumGenerations = 4;
  options.graphCutProbability = 1.0;
  const LabelOptimizer::Result defaults = Optimize(model, options);
  // InitialLabeling's weights are the defaults.
  options.labelingFidelity = LabelingOptions().fidelity;
  options.labelingCompactness = LabelingOptions().compactness;
  const LabelOptimizer::Result same = Optimize(model, options);
  EXPECT_EQ(same.labels, defaults.labels);
  // Re-solved bands with a much stiffer smoothness term come out otherwise.
  options.labelingCompactness = 20.0;
  const LabelOptimizer::Result stiff = Optimize(model, options);
  EXPECT_NE(stiff.labels, defaults.labels);
}

TEST(LabelOptimizer, TraditionalModeAgainstTheTheorem)
{
  for (const char* name : { "fandisk.obj", "spot.obj" })
  {
    const Model& model = LoadModel(name);
    LabelOptimizer::Options options;
    options.validityMode = LabelOptimizer::ValidityMode::Traditional;
    const LabelOptimizer::Result traditional = Optimize(model, options);
    PrintRun(std::string(name) + " (traditional)", traditional);
    EXPECT_TRUE(traditional.valid);
    ValidityChecker checker;
    const ValidityReport& report = checker.Evaluate(model.mesh, traditional.labels);
    EXPECT_TRUE(report.traditionalValid);
    EXPECT_EQ(report.invalidityScore, 0);
    const LabelOptimizer::Result enhanced = Optimize(model);
    std::printf("%s: changed triangles enhanced %d, traditional %d; fidelity enhanced %.4f, traditional %.4f; "
                "Ev of the traditional result %d\n",
      name, enhanced.changedTriangles, traditional.changedTriangles, enhanced.fitness.fidelity,
      traditional.fitness.fidelity, report.validityEnergy);
  }
}

TEST(LabelOptimizer, ProgressCallbackCanAbort)
{
  const Model& model = LoadModel("fandisk.obj");
  LabelOptimizer optimizer;
  int calls = 0;
  optimizer.SetProgressCallback([&calls](double fraction) {
    EXPECT_GT(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 2;
  });
  const LabelOptimizer::Result result = optimizer.Run(model.mesh, model.start);
  EXPECT_TRUE(result.aborted);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(result.generations, 2);
  EXPECT_EQ(static_cast<int>(result.labels.size()), model.mesh.NumberOfTriangles());
}

TEST(LabelOptimizer, WrongSizedStartIsReturnedAsIs)
{
  const Model& model = LoadModel("spot.obj");
  const std::vector<int> shortStart(10, 0);
  const LabelOptimizer::Result result = LabelOptimizer().Run(model.mesh, shortStart);
  EXPECT_EQ(result.labels, shortStart);
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.evaluations, 0);
}

namespace polycube
{
namespace
{
// spot's I-GA labeling keeps a cluster of -Z triangles facing -Y near (0, 0.11, -0.36) (and one of +Z
// triangles under the chin that no valid relabeling removes). FacingAwayRepair relabels the
// first, the labeling stays valid and realisable, and the optimiser does the same by default.
TEST(FacingAwayRepair, RelabelsSpotsFacingAwayCluster)
{
  const Model& spot = LoadModel("spot.obj");
  LabelOptimizer::Options options;
  options.numberOfThreads = 2;
  options.repairFacingAway = false;
  const LabelOptimizer::Result without = LabelOptimizer(options).Run(spot.mesh, spot.start);
  ASSERT_TRUE(without.valid);
  std::vector<int> labels = without.labels;
  FacingAwayRepairResult repaired;
  EXPECT_GE(FacingAwayRepair().Repair(spot.mesh, labels, &repaired), 1);
  EXPECT_GE(repaired.clusters, 2);
  EXPECT_GE(repaired.repaired, 1);
  EXPECT_LT(repaired.facingAwayAfter, repaired.facingAwayBefore);
  EXPECT_GT(repaired.changedTriangles, 0);
  EXPECT_TRUE(ValidityChecker().Evaluate(spot.mesh, labels).enhancedValid);
  EXPECT_TRUE(RealisabilityChecker().Evaluate(spot.mesh, labels).IsRealisable());
  options.repairFacingAway = true;
  const LabelOptimizer::Result with = LabelOptimizer(options).Run(spot.mesh, spot.start);
  EXPECT_TRUE(with.valid);
  EXPECT_EQ(with.labels, labels);
  EXPECT_EQ(with.facingAwayClustersRepaired, repaired.repaired);
  std::printf("spot: %d facing-away triangles before, %d after; %d of %d clusters relabeled (%d triangles)\n",
    repaired.facingAwayBefore, repaired.facingAwayAfter, repaired.repaired, repaired.clusters,
    repaired.changedTriangles);
}

// No facing-away cluster on an exact polycube: nothing changes.
TEST(FacingAwayRepair, ExactPolycubeIsUnchanged)
{
  polycube::testing::ExactPolycube exact;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::LShape(), 2, exact));
  std::vector<int> labels = exact.labels;
  FacingAwayRepairResult repaired;
  EXPECT_EQ(FacingAwayRepair().Repair(exact.mesh, labels, &repaired), 0);
  EXPECT_EQ(repaired.facingAwayBefore, 0);
  EXPECT_EQ(labels, exact.labels);
}
} // namespace
} // namespace polycube
