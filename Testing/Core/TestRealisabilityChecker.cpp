// RealisabilityChecker against an independent brute force (vertex-level disjoint sets, as
// PolycubeDeformation builds its plane sets) and against PolycubeDeformation::Map's own
// rejections; the chart-boundary chains against the exact polycubes' edges; the turning
// boundary of fandisk.
#include "Charts.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "Labels.h"
#include "MeshValidator.h"
#include "PolycubeDeformation.h"
#include "PolycubeGenerator.h"
#include "RealisabilityChecker.h"
#include "TurningBoundaryRepair.h"
#include "TestMeshIO.h"
#include "Tetrahedralizer.h"
#include "ValidityChecker.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <set>
#include <string>

using namespace polycube;

namespace
{
struct Counts
{
  int missing = 0, opposite = 0, missingAxis = 0, flattened = 0;
};

int Root(std::vector<int>& p, int v)
{
  return p[v] == v ? v : (p[v] = Root(p, p[v]));
}

// The rules written out directly: per mesh edge, per chart from its neighbour set, per
// triangle from vertex-level disjoint sets.
Counts BruteForce(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  Counts c;
  const int nt = mesh.NumberOfTriangles();
  const int nv = mesh.NumberOfPoints();
  std::set<int> present(labels.begin(), labels.end());
  c.missing = NumberOfLabels - static_cast<int>(present.size());
  const ChartSet charts = ComputeCharts(mesh, labels);
  std::vector<std::set<int>> axes(charts.NumberOfCharts());
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int s = mesh.EdgeTriangle(e, 0), t = mesh.EdgeTriangle(e, 1);
    c.opposite += labels[s] == OppositeLabel(labels[t]);
    axes[charts.triangleChart[s]].insert(LabelAxis(labels[t]));
    axes[charts.triangleChart[t]].insert(LabelAxis(labels[s]));
  }
  for (int ch = 0; ch < charts.NumberOfCharts(); ++ch)
  {
    const int a = LabelAxis(charts.chartLabel[ch]);
    c.missingAxis += !(axes[ch].count((a + 1) % 3) && axes[ch].count((a + 2) % 3));
  }
  // Per triangle: flattened on any axis other than its own.
  std::array<std::vector<int>, 3> parents;
  std::array<std::vector<char>, 3> usedBy;
  for (int d = 0; d < 3; ++d)
  {
    parents[d].resize(nv);
    std::iota(parents[d].begin(), parents[d].end(), 0);
    usedBy[d].assign(nv, 0);
  }
  for (int t = 0; t < nt; ++t)
  {
    const int d = LabelAxis(labels[t]);
    const Triangle& tri = mesh.Tri(t);
    parents[d][Root(parents[d], tri[1])] = Root(parents[d], tri[0]);
    parents[d][Root(parents[d], tri[2])] = Root(parents[d], tri[0]);
    usedBy[d][tri[0]] = usedBy[d][tri[1]] = usedBy[d][tri[2]] = 1;
  }
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.Tri(t);
    for (int d = 0; d < 3; ++d)
    {
      std::vector<int>& p = parents[d];
      if (d != LabelAxis(labels[t]) && usedBy[d][tri[0]] && usedBy[d][tri[1]] && usedBy[d][tri[2]] &&
        Root(p, tri[0]) == Root(p, tri[1]) && Root(p, tri[0]) == Root(p, tri[2]))
      {
        ++c.flattened;
        break;
      }
    }
  }
  return c;
}

// Relabels a few random edge-connected patches of a labeling to random labels.
std::vector<int> Perturb(const TriangleMesh& mesh, std::vector<int> labels, unsigned seed)
{
  std::mt19937 rng(seed);
  const int patches = 1 + static_cast<int>(rng() % 4);
  for (int p = 0; p < patches; ++p)
  {
    int t = static_cast<int>(rng() % mesh.NumberOfTriangles());
    const int label = static_cast<int>(rng() % NumberOfLabels);
    const int size = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < size; ++i)
    {
      labels[t] = label;
      t = mesh.TriangleNeighbor(t, static_cast<int>(rng() % 3));
    }
  }
  return labels;
}
} // namespace

TEST(RealisabilityChecker, ExactPolycubesAreRealisable)
{
  using namespace polycube::testing::shapes;
  for (const auto& voxels : { Cube(2), LShape(), Staircase(), Ring(), CubeWithTunnel() })
  {
    polycube::testing::ExactPolycube shape;
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 2, shape));
    RealisabilityChecker checker;
    const RealisabilityReport& r = checker.Evaluate(shape.mesh, shape.labels);
    EXPECT_EQ(r.Total(), 0);
    EXPECT_TRUE(r.IsRealisable());
  }
}

TEST(RealisabilityChecker, OneForeignTriangleOnACubeFace)
{
  polycube::testing::ExactPolycube shape;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(1), 3, shape));
  // A +Z triangle with one +X and two +Z neighbours relabeled -X: one opposite edge, and a
  // one-triangle -X chart bordering only X and Z charts.
  int target = -1;
  for (int t = 0; t < shape.mesh.NumberOfTriangles() && target < 0; ++t)
  {
    int plusX = 0, plusZ = 0;
    for (int n : shape.mesh.TriangleNeighbors(t))
    {
      plusX += shape.labels[n] == 0;
      plusZ += shape.labels[n] == 4;
    }
    target = shape.labels[t] == 4 && plusX == 1 && plusZ == 2 ? t : -1;
  }
  ASSERT_GE(target, 0);
  std::vector<int> labels = shape.labels;
  labels[target] = 1;
  RealisabilityChecker checker;
  const RealisabilityReport& r = checker.Evaluate(shape.mesh, labels);
  EXPECT_EQ(r.oppositeEdges, 1);
  EXPECT_EQ(r.chartsMissingAxis, 1);
  EXPECT_EQ(r.missingLabels, 0);
  ASSERT_EQ(r.oppositeEdgeIds.size(), 1u);
  // All six labels of an exact cube present; removing -Z everywhere leaves one missing.
  std::vector<int> noMinusZ = shape.labels;
  for (int& l : noMinusZ)
  {
    l = l == 5 ? 0 : l;
  }
  EXPECT_EQ(checker.Evaluate(shape.mesh, noMinusZ).missingLabels, 1);
  // Out-of-range labels are counted, not trusted.
  std::vector<int> bad = shape.labels;
  bad[0] = 7;
  EXPECT_EQ(checker.Evaluate(shape.mesh, bad).invalidLabels, 1);
}

TEST(RealisabilityChecker, AgreesWithBruteForceOnRandomPerturbations)
{
  using namespace polycube::testing::shapes;
  RealisabilityChecker checker;
  int withDefects = 0, flattenedSeen = 0;
  for (const auto& voxels : { Cube(2), LShape(), Ring() })
  {
    polycube::testing::ExactPolycube shape;
    ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, 2, shape));
    for (unsigned seed = 0; seed < 60; ++seed)
    {
      const std::vector<int> labels = Perturb(shape.mesh, shape.labels, seed);
      const Counts truth = BruteForce(shape.mesh, labels);
      const RealisabilityReport& r = checker.Evaluate(shape.mesh, labels);
      EXPECT_EQ(r.missingLabels, truth.missing);
      EXPECT_EQ(r.oppositeEdges, truth.opposite);
      EXPECT_EQ(r.chartsMissingAxis, truth.missingAxis);
      EXPECT_EQ(r.flattenedTriangles, truth.flattened) << "seed " << seed;
      // The overload with given charts agrees.
      const ChartSet charts = ComputeCharts(shape.mesh, labels);
      EXPECT_EQ(checker.Evaluate(shape.mesh, labels, charts).Total(), truth.missing + truth.opposite +
          truth.missingAxis + truth.flattened);
      // So does the flattened-only count, with the same triangles and axes.
      const std::vector<int> ids = checker.GetReport().flattenedTriangleIds;
      const std::vector<int> axes = checker.GetReport().flattenedTriangleAxis;
      EXPECT_EQ(checker.CountFlattenedTriangles(shape.mesh, labels), truth.flattened) << "seed " << seed;
      EXPECT_EQ(checker.GetReport().flattenedTriangleIds, ids);
      EXPECT_EQ(checker.GetReport().flattenedTriangleAxis, axes);
      withDefects += truth.missing + truth.opposite + truth.missingAxis + truth.flattened > 0;
      flattenedSeen += truth.flattened > 0;
    }
  }
  // The perturbations exercise the rules.
  EXPECT_GT(withDefects, 100);
  EXPECT_GT(flattenedSeen, 10);
}

TEST(RealisabilityChecker, DefectsAreWhatTheDeformationRejects)
{
  polycube::testing::ExactPolycube shape;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::LShape(), 2, shape));
  Tetrahedralizer tetrahedralizer;
  TetMesh tets;
  ASSERT_TRUE(tetrahedralizer.Tetrahedralize(shape.mesh, tets));
  PolycubeDeformation deformation;
  deformation.SetNumberOfThreads(1);
  RealisabilityChecker checker;
  int rejected = 0;
  for (unsigned seed = 0; seed < 40; ++seed)
  {
    const std::vector<int> labels = Perturb(shape.mesh, shape.labels, 1000 + seed);
    const RealisabilityReport& r = checker.Evaluate(shape.mesh, labels);
    if (r.IsRealisable())
    {
      continue; // Map would run its full solve: not a check of the rejection rules
    }
    PolycubeMapResult result;
    EXPECT_FALSE(deformation.Map(shape.mesh, labels, tets, result));
    const std::string& m = result.message;
    const bool earlyRejection = m.find("invalid labeling") != std::string::npos ||
      m.find("would degenerate") != std::string::npos;
    EXPECT_TRUE(earlyRejection) << m;
    ++rejected;
  }
  EXPECT_GT(rejected, 20);
}

namespace polycube
{
namespace
{
// On exact polycubes the chart-boundary chains are the polycube edges: axis-parallel, corners at
// both ends and nowhere inside, lengths summing to the crease length, and none turns back.
TEST(ChartBoundaryChains, AreThePolycubeEdgesOfExactPolycubes)
{
  using namespace polycube::testing::shapes;
  std::vector<std::vector<polycube::testing::Voxel>> shapes = { Cube(2), LShape(), Plus(), Staircase(), Ring(),
    CubeWithTunnel(), SixConnectedV6(), FourConnectedV6() };
  for (unsigned seed = 1; seed <= 10; ++seed)
  {
    shapes.push_back(polycube::testing::RandomVoxelUnion(seed, 8, 4));
  }
  int tested = 0;
  for (const auto& voxels : shapes)
  {
    polycube::testing::ExactPolycube shape;
    if (!polycube::testing::MakeVoxelPolycube(voxels, 2, shape))
    {
      continue; // non-manifold random union
    }
    ++tested;
    const ChartSet charts = ComputeCharts(shape.mesh, shape.labels);
    double total = 0.0;
    for (const ChartBoundaryChain& chain : TraceChartBoundaryChains(shape.mesh, charts))
    {
      ASSERT_GE(chain.axis, 0);
      EXPECT_NE(LabelAxis(charts.chartLabel[chain.chartA]), chain.axis);
      EXPECT_NE(LabelAxis(charts.chartLabel[chain.chartB]), chain.axis);
      EXPECT_GT(shape.truth.cornerType[chain.vertices.front()], 0);
      EXPECT_GT(shape.truth.cornerType[chain.vertices.back()], 0);
      const Vec3& first = shape.mesh.Point(chain.vertices.front());
      for (size_t i = 1; i + 1 < chain.vertices.size(); ++i)
      {
        EXPECT_EQ(shape.truth.cornerType[chain.vertices[i]], 0);
      }
      for (size_t i = 0; i < chain.vertices.size(); ++i)
      {
        const Vec3& p = shape.mesh.Point(chain.vertices[i]);
        for (int d = 0; d < 3; ++d)
        {
          if (d != chain.axis)
          {
            EXPECT_EQ(p[d], first[d]);
          }
        }
        EXPECT_NEAR(chain.arcFraction[i],
          std::abs(p[chain.axis] - first[chain.axis]) /
            std::abs(shape.mesh.Point(chain.vertices.back())[chain.axis] - first[chain.axis]),
          1e-12);
      }
      total += std::abs(shape.mesh.Point(chain.vertices.back())[chain.axis] - first[chain.axis]);
    }
    EXPECT_NEAR(total, shape.truth.numberOfCreaseEdges, 1e-9);
    RealisabilityChecker checker;
    checker.SetReportTurningBoundaries(true);
    EXPECT_EQ(checker.Evaluate(shape.mesh, shape.labels).turningBoundaries, 0);
  }
  EXPECT_GE(tested, 12);
}

// The I-GA alone leaves fandisk one polycube edge that turns back beside a small -X chart (the
// hairpin that made its map fold: 20 inverted tets); mambo_B0's has none. TurningBoundaryRepair
// (on by default in the optimiser) grows the -X chart along the hairpin: no edge turns back any
// more, the labeling stays valid and realisable, and fewer than 200 triangles change.
TEST(RealisabilityChecker, FindsAndRepairsTheTurningBoundaryOfFandisk)
{
  for (const std::string name : { "fandisk.obj", "mambo_B0.obj" })
  {
    TriangleMesh mesh;
    ASSERT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh));
    ASSERT_TRUE(MeshValidator().CheckAndOrient(mesh).IsValid());
    LabelOptimizer::Options options;
    options.numberOfThreads = 2;
    options.repairTurningBoundaries = false;
    const std::vector<int> start = InitialLabeling::Compute(mesh, LabelingOptions()).labels;
    const LabelOptimizer::Result result = LabelOptimizer(options).Run(mesh, start);
    ASSERT_TRUE(result.valid);
    RealisabilityChecker checker;
    checker.SetReportTurningBoundaries(true);
    const RealisabilityReport& r = checker.Evaluate(mesh, result.labels);
    EXPECT_EQ(r.Total(), 0) << name;
    EXPECT_LE(r.maximumRetreat, r.retreatSum);
    if (name == "fandisk.obj")
    {
      ASSERT_EQ(r.turningBoundaries, 1);
      EXPECT_NEAR(r.turningRetreat[0], 0.51, 0.05);
      EXPECT_NEAR(r.maximumRetreat, r.turningRetreat[0], 1e-12);
      const Vec3& p = mesh.Point(r.turningVertexIds[0]);
      EXPECT_LT((p - Vec3(1.5, 15.9, -0.8)).norm(), 0.5);
    }
    else
    {
      EXPECT_EQ(r.turningBoundaries, 0);
    }
    // The repair, on its own and inside the optimiser (same labeling: the run is deterministic).
    std::vector<int> labels = result.labels;
    TurningBoundaryRepairResult repaired;
    const int repairs = TurningBoundaryRepair().Repair(mesh, labels, &repaired);
    options.repairTurningBoundaries = true;
    const LabelOptimizer::Result withRepair = LabelOptimizer(options).Run(mesh, start);
    EXPECT_TRUE(withRepair.valid);
    EXPECT_EQ(withRepair.labels, labels);
    EXPECT_EQ(withRepair.turningBoundariesAfter, repaired.turningAfter);
    EXPECT_EQ(withRepair.repairedTriangles, repaired.changedTriangles);
    const RealisabilityReport& after = checker.Evaluate(mesh, labels);
    EXPECT_EQ(after.Total(), 0) << name;
    EXPECT_EQ(after.turningBoundaries, 0) << name;
    EXPECT_TRUE(ValidityChecker().Evaluate(mesh, labels).enhancedValid) << name;
    if (name == "fandisk.obj")
    {
      EXPECT_EQ(repairs, 1);
      EXPECT_EQ(repaired.turningBefore, 1);
      EXPECT_GT(repaired.changedTriangles, 0);
      EXPECT_LT(repaired.changedTriangles, 200);
      EXPECT_LE(after.maximumRetreat, mesh.MeanEdgeLength());
    }
    else
    {
      EXPECT_EQ(repairs, 0);
      EXPECT_EQ(labels, result.labels);
    }
  }
}
} // namespace
} // namespace polycube
