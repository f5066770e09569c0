#include "Charts.h"
#include "InitialLabeling.h"
#include "Labels.h"
#include "MeshValidator.h"
#include "TestMeshIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace polycube;

namespace
{
TriangleMesh LoadValid(const std::string& name)
{
  TriangleMesh mesh;
  EXPECT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh));
  EXPECT_TRUE(MeshValidator().CheckAndOrient(mesh).IsValid());
  return mesh;
}

// A small closed mesh: an octahedron with one face split, 10 triangles.
TriangleMesh SmallMesh()
{
  std::vector<Vec3> p = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 },
    { 0.3, 0.35, 0.4 } };
  std::vector<Triangle> t = { { 0, 2, 6 }, { 2, 4, 6 }, { 4, 0, 6 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 },
    { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  TriangleMesh mesh(p, t);
  mesh.BuildAdjacency();
  return mesh;
}
} // namespace

TEST(InitialLabeling, ExpansionMoveIsTheBestOfAllExpansionMoves)
{
  // Brute force over all 2^10 subsets that switch to alpha, from random starting labelings.
  TriangleMesh mesh = SmallMesh();
  LabelingOptions options;
  options.compactness = 4.0; // make smoothness matter
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<int> start(mesh.NumberOfTriangles());
    for (int& l : start)
    {
      l = static_cast<int>(random() % 6);
    }
    for (int alpha = 0; alpha < NumberOfLabels; ++alpha)
    {
      double best = 1e300;
      for (int mask = 0; mask < (1 << mesh.NumberOfTriangles()); ++mask)
      {
        std::vector<int> candidate = start;
        for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
        {
          if (mask & (1 << t))
          {
            candidate[t] = alpha;
          }
        }
        double d, s;
        InitialLabeling::EvaluateEnergy(mesh, options, candidate, d, s);
        best = std::min(best, d + s);
      }
      std::vector<int> moved = start;
      InitialLabeling::ExpansionMove(mesh, options, alpha, moved);
      double d, s;
      InitialLabeling::EvaluateEnergy(mesh, options, moved, d, s);
      EXPECT_NEAR(d + s, best, 1e-9 * (1 + best)) << "trial " << trial << " alpha " << alpha;
    }
  }
}

TEST(InitialLabeling, GraphCutBeatsClosestAxisOnRealModels)
{
  for (const char* name : { "fandisk.obj", "rocker-arm.obj", "spot.obj", "mambo_B0.obj" })
  {
    TriangleMesh mesh = LoadValid(name);
    LabelingOptions closestOptions;
    closestOptions.method = LabelingOptions::Method::ClosestAxis;
    LabelingResult closest = InitialLabeling::Compute(mesh, closestOptions);
    LabelingResult cut = InitialLabeling::Compute(mesh, LabelingOptions());

    const int closestCharts = ComputeCharts(mesh, closest.labels).NumberOfCharts();
    const int cutCharts = ComputeCharts(mesh, cut.labels).NumberOfCharts();
    // fandisk and mambo_B0 are CAD parts whose closest-axis labeling has no noise charts
    // (mambo_B0's is already the 10-chart polycube): there the cut may only smooth boundaries.
    const bool noisy = std::string(name) == "rocker-arm.obj" || std::string(name) == "spot.obj";
    if (noisy)
    {
      EXPECT_LT(cutCharts, closestCharts) << name;
    }
    else
    {
      EXPECT_LE(cutCharts, closestCharts) << name;
    }
    EXPECT_LT(cut.TotalEnergy(), closest.TotalEnergy()) << name;

    int against = 0, within45 = 0;
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const double c = mesh.TriangleNormal(t).dot(LabelDirection(cut.labels[t]));
      against += c < 0;
      within45 += c >= std::cos(M_PI / 4);
    }
    EXPECT_EQ(against, 0) << name;
    const double fraction = double(within45) / mesh.NumberOfTriangles();
    EXPECT_GT(fraction, 0.85) << name;
    std::printf("%-15s %6d triangles: charts closest-axis %5d, graph cut %4d; within 45 deg %.4f; against %d; "
                "sweeps %d\n",
      name, mesh.NumberOfTriangles(), closestCharts, cutCharts, fraction, against, cut.sweeps);
  }
}

TEST(InitialLabeling, ClosestAxisIsTheNormalLabel)
{
  TriangleMesh mesh = LoadValid("spot.obj");
  LabelingOptions options;
  options.method = LabelingOptions::Method::ClosestAxis;
  LabelingResult r = InitialLabeling::Compute(mesh, options);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    EXPECT_EQ(r.labels[t], ClosestLabel(mesh.TriangleNormal(t)));
  }
  double d, s;
  InitialLabeling::EvaluateEnergy(mesh, options, r.labels, d, s);
  EXPECT_DOUBLE_EQ(d, r.dataEnergy);
  EXPECT_DOUBLE_EQ(s, r.smoothnessEnergy);
}

TEST(InitialLabeling, CompactnessReducesCharts)
{
  TriangleMesh mesh = LoadValid("spot.obj");
  LabelingOptions low, high;
  low.compactness = 0.2;
  high.compactness = 5.0;
  const int lowCharts = ComputeCharts(mesh, InitialLabeling::Compute(mesh, low).labels).NumberOfCharts();
  const int highCharts = ComputeCharts(mesh, InitialLabeling::Compute(mesh, high).labels).NumberOfCharts();
  EXPECT_LT(highCharts, lowCharts);
}

#include "PolycubeGenerator.h"

TEST(InitialLabeling, ExactPolycubesAreLabeledByTheirFaceNormals)
{
  namespace shapes = polycube::testing::shapes;
  const std::vector<std::vector<polycube::testing::Voxel>> all = { shapes::Cube(2), shapes::LShape(), shapes::Plus(),
    shapes::Staircase(), shapes::Ring(), shapes::DoubleRing(), shapes::CubeWithTunnel(), shapes::SixConnectedV6(),
    shapes::FourConnectedV6() };
  int checked = 0;
  for (size_t s = 0; s < all.size(); ++s)
  {
    for (int subdivisions : { 1, 3 })
    {
      polycube::testing::ExactPolycube exact;
      ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(all[s], subdivisions, exact)) << s;
      for (auto method : { LabelingOptions::Method::GraphCut, LabelingOptions::Method::ClosestAxis })
      {
        LabelingOptions options;
        options.method = method;
        const LabelingResult r = InitialLabeling::Compute(exact.mesh, options);
        EXPECT_EQ(r.labels, exact.labels) << "shape " << s << " subdivisions " << subdivisions;
        ++checked;
      }
    }
  }
  // Seeded random unions as well.
  for (unsigned seed = 1; seed <= 30; ++seed)
  {
    polycube::testing::ExactPolycube exact;
    if (!polycube::testing::MakeVoxelPolycube(polycube::testing::RandomVoxelUnion(seed, 12, 4), 2, exact))
    {
      continue;
    }
    EXPECT_EQ(InitialLabeling::Compute(exact.mesh, LabelingOptions()).labels, exact.labels) << "seed " << seed;
    ++checked;
  }
  EXPECT_GT(checked, 45);
}
