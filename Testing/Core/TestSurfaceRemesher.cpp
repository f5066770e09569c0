#include "Labels.h"
#include "SurfaceRemesher.h"
#include "TestMeshIO.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>

using polycube::RemeshOptions;
using polycube::RemeshResult;
using polycube::RemeshSurface;
using polycube::TriangleMesh;
using polycube::Vec3;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Closest point on a triangle, written independently of the remesher (barycentric clamping
// through the three edge projections when the plane projection falls outside).
double PointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  const Vec3 q = p - n * (n.dot(p - a) / n2);
  // Barycentric coordinates of the plane projection.
  const double wa = n.dot((b - q).cross(c - q)) / n2;
  const double wb = n.dot((c - q).cross(a - q)) / n2;
  const double wc = 1.0 - wa - wb;
  if (wa >= 0 && wb >= 0 && wc >= 0)
  {
    return (p - q).norm();
  }
  auto segment = [&](const Vec3& s, const Vec3& e) {
    const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
    return (p - (s + t * (e - s))).norm();
  };
  return std::min(segment(a, b), std::min(segment(b, c), segment(c, a)));
}

double DistanceToSurface(const Vec3& p, const TriangleMesh& mesh)
{
  double best = std::numeric_limits<double>::infinity();
  for (const auto& tri : mesh.Triangles())
  {
    best = std::min(best, PointTriangleDistance(p, mesh.Point(tri[0]), mesh.Point(tri[1]), mesh.Point(tri[2])));
  }
  return best;
}

int EulerCharacteristic(const TriangleMesh& mesh)
{
  return mesh.NumberOfPoints() - mesh.NumberOfEdges() + mesh.NumberOfTriangles();
}

bool EveryEdgeHasTwoTriangles(const TriangleMesh& mesh)
{
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (mesh.EdgeValence(e) != 2)
    {
      return false;
    }
  }
  return mesh.NumberOfEdges() > 0;
}

double MinAngleDegrees(const TriangleMesh& mesh)
{
  double minAngle = 180;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      minAngle = std::min(minAngle, mesh.CornerAngle(t, k) * 180.0 / Pi);
    }
  }
  return minAngle;
}

// Vertices with 3 or more edges whose dihedral angle exceeds the given angle, found from the
// output's geometry alone.
std::vector<int> FeatureCorners(const TriangleMesh& mesh, double angleDegrees)
{
  std::vector<int> degree(mesh.NumberOfPoints(), 0);
  const double cosAngle = std::cos(angleDegrees * Pi / 180.0);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const Vec3 n0 = mesh.TriangleNormal(mesh.EdgeTriangle(e, 0));
    const Vec3 n1 = mesh.TriangleNormal(mesh.EdgeTriangle(e, 1));
    if (n0.dot(n1) < cosAngle)
    {
      ++degree[mesh.EdgeVertices(e)[0]];
      ++degree[mesh.EdgeVertices(e)[1]];
    }
  }
  std::vector<int> corners;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (degree[v] >= 3)
    {
      corners.push_back(v);
    }
  }
  return corners;
}

// Fraction of edges with length in [lo, hi].
double FractionOfEdgesWithin(const TriangleMesh& mesh, double lo, double hi)
{
  int inside = 0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const double len = mesh.EdgeLength(e);
    inside += (len >= lo && len <= hi) ? 1 : 0;
  }
  return static_cast<double>(inside) / mesh.NumberOfEdges();
}

TriangleMesh MakeBox(const Vec3& lo, const Vec3& hi)
{
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
  {
    p.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  }
  // Two outward triangles per face.
  std::vector<polycube::Triangle> t = { { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 },
    { 1, 5, 4 }, { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  TriangleMesh mesh(p, t);
  mesh.BuildAdjacency();
  return mesh;
}

void PrintResult(const char* name, const RemeshResult& r, double seconds)
{
  std::cout << name << ": " << r.inputTriangles << " -> " << r.outputTriangles << " triangles, L "
            << r.targetEdgeLength << ", mean edge " << r.meanEdgeLength << ", min angle " << r.minAngleDegrees
            << " deg, feature edges " << r.featureEdges << ", corners " << r.cornerVertices
            << ", max distance " << r.maxDistanceToInput << ", " << seconds * 1e3 << " ms" << std::endl;
}

RemeshResult TimedRemesh(const char* name, const TriangleMesh& input, const RemeshOptions& options, TriangleMesh& output)
{
  const auto start = std::chrono::steady_clock::now();
  RemeshResult r = RemeshSurface(input, options, output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintResult(name, r, seconds);
  return r;
}
} // namespace

TEST(SurfaceRemesher, CoarseBracketBecomesIsotropicAndKeepsFeatures)
{
  TriangleMesh input;
  ASSERT_TRUE(polycube::testing::ReadSTL(POLYCUBE_DATA_DIR "/coarse_bracket.stl", input));
  input.BuildAdjacency();
  ASSERT_EQ(input.NumberOfTriangles(), 184);
  ASSERT_EQ(FeatureCorners(input, 40).size(), 18u); // the file is what the test assumes

  TriangleMesh output;
  const RemeshResult r = TimedRemesh("coarse_bracket", input, RemeshOptions(), output);
  ASSERT_TRUE(r.ok) << r.message;
  const double diagonal = input.BoundingBoxDiagonal();
  EXPECT_NEAR(r.targetEdgeLength, diagonal / 50, 1e-12); // automatic rule: coarse input
  EXPECT_GT(output.NumberOfTriangles(), 10 * input.NumberOfTriangles());

  EXPECT_TRUE(EveryEdgeHasTwoTriangles(output));
  EXPECT_EQ(EulerCharacteristic(output), EulerCharacteristic(input));
  EXPECT_NEAR(output.SignedVolume(), input.SignedVolume(), 0.005 * std::abs(input.SignedVolume()));
  EXPECT_GT(input.SignedVolume(), 0);

  double maxDistance = 0;
  for (const Vec3& p : output.Points())
  {
    maxDistance = std::max(maxDistance, DistanceToSurface(p, input));
  }
  EXPECT_LT(maxDistance, 1e-6 * diagonal);

  const double minAngle = MinAngleDegrees(output);
  EXPECT_NEAR(minAngle, r.minAngleDegrees, 1e-9);
  EXPECT_GT(minAngle, 20.0);
  EXPECT_GT(FractionOfEdgesWithin(output, 0.5 * r.targetEdgeLength, 2 * r.targetEdgeLength), 0.95);

  // Sharp features kept exactly: every triangle lies in a face of the polycube.
  double worst = 1;
  for (int t = 0; t < output.NumberOfTriangles(); ++t)
  {
    const Vec3 n = output.TriangleNormal(t);
    worst = std::min(worst, std::abs(n.dot(polycube::LabelDirection(polycube::ClosestLabel(n)))));
  }
  EXPECT_GT(worst, 1 - 1e-9);
  const std::vector<int> corners = FeatureCorners(output, 40);
  EXPECT_EQ(corners.size(), 18u);
  EXPECT_EQ(r.cornerVertices, 18);
  // The corners sit exactly on input corners.
  const std::vector<int> inputCorners = FeatureCorners(input, 40);
  for (int c : corners)
  {
    double best = std::numeric_limits<double>::infinity();
    for (int ic : inputCorners)
    {
      best = std::min(best, (output.Point(c) - input.Point(ic)).norm());
    }
    EXPECT_EQ(best, 0.0);
  }
}

TEST(SurfaceRemesher, FandiskStaysCloseAndWellShaped)
{
  TriangleMesh input;
  ASSERT_TRUE(polycube::testing::ReadOBJ(POLYCUBE_DATA_DIR "/fandisk.obj", input));
  input.BuildAdjacency();
  RemeshOptions options;
  options.targetEdgeLength = input.MeanEdgeLength();
  TriangleMesh output;
  const auto start = std::chrono::steady_clock::now();
  const RemeshResult r = RemeshSurface(input, options, output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintResult("fandisk", r, seconds);
  ASSERT_TRUE(r.ok) << r.message;

  EXPECT_TRUE(EveryEdgeHasTwoTriangles(output));
  EXPECT_EQ(EulerCharacteristic(output), EulerCharacteristic(input));
  EXPECT_NEAR(output.SignedVolume(), input.SignedVolume(), 0.005 * std::abs(input.SignedVolume()));
  const double diagonal = input.BoundingBoxDiagonal();
  // Both directions of the Hausdorff distance, on a sample of the vertices.
  double outToIn = 0, inToOut = 0;
  for (int v = 0; v < output.NumberOfPoints(); v += 7)
  {
    outToIn = std::max(outToIn, DistanceToSurface(output.Point(v), input));
  }
  for (int v = 0; v < input.NumberOfPoints(); v += 7)
  {
    inToOut = std::max(inToOut, DistanceToSurface(input.Point(v), output));
  }
  std::cout << "fandisk: sampled distance output->input " << outToIn / diagonal << " diag, input->output "
            << inToOut / diagonal << " diag" << std::endl;
  EXPECT_LT(outToIn, 1e-6 * diagonal);
  EXPECT_LT(inToOut, 0.005 * diagonal);
  EXPECT_GT(MinAngleDegrees(output), 15.0);
  EXPECT_GT(FractionOfEdgesWithin(output, 0.5 * options.targetEdgeLength, 2 * options.targetEdgeLength), 0.95);
  // A generous bound for a Release build on a shared machine (measured well below 1 s).
  EXPECT_LT(seconds, 3.0);
}

TEST(SurfaceRemesher, CubeIsRefinedAndKeepsItsCorners)
{
  const TriangleMesh input = MakeBox(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  RemeshOptions options;
  options.targetEdgeLength = 0.1;
  TriangleMesh output;
  const RemeshResult r = TimedRemesh("cube", input, options, output);
  ASSERT_TRUE(r.ok) << r.message;
  // 24 units of area covered by triangles of side about 0.1 (sqrt(3)/4 0.01 each).
  EXPECT_GT(output.NumberOfTriangles(), 4000);
  EXPECT_LT(output.NumberOfTriangles(), 8000);
  EXPECT_TRUE(EveryEdgeHasTwoTriangles(output));
  EXPECT_EQ(EulerCharacteristic(output), 2);
  EXPECT_NEAR(output.SignedVolume(), 8.0, 1e-9);
  for (int t = 0; t < output.NumberOfTriangles(); ++t)
  {
    const Vec3 n = output.TriangleNormal(t);
    ASSERT_GT(std::abs(n.dot(polycube::LabelDirection(polycube::ClosestLabel(n)))), 1 - 1e-9) << "triangle " << t;
  }
  const std::vector<int> corners = FeatureCorners(output, 40);
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_EQ(r.cornerVertices, 8);
  // 12 edges of length 2, each split into pieces within [0.75 L, 4/3 L].
  EXPECT_GE(r.featureEdges, 12 * 15);
  EXPECT_LE(r.featureEdges, 12 * 27);
  for (int c : corners)
  {
    for (int d = 0; d < 3; ++d)
    {
      EXPECT_EQ(std::abs(output.Point(c)[d]), 1.0);
    }
  }
  EXPECT_GT(MinAngleDegrees(output), 30.0);
}

TEST(SurfaceRemesher, RefineOnlyModeKeepsInputVertices)
{
  const TriangleMesh input = MakeBox(Vec3(0, 0, 0), Vec3(3, 2, 1));
  RemeshOptions options;
  options.targetEdgeLength = 0.25;
  options.collapseShortEdges = false;
  TriangleMesh output;
  const RemeshResult r = TimedRemesh("box refine-only", input, options, output);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(EveryEdgeHasTwoTriangles(output));
  EXPECT_NEAR(output.SignedVolume(), 6.0, 1e-9);
  EXPECT_EQ(r.cornerVertices, 8);
  // Every input vertex survives at its place.
  for (const Vec3& p : input.Points())
  {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& q : output.Points())
    {
      best = std::min(best, (p - q).norm());
    }
    EXPECT_EQ(best, 0.0);
  }
  EXPECT_GT(MinAngleDegrees(output), 20.0);
}

TEST(SurfaceRemesher, BadOptionsAndInputsFailWithAMessage)
{
  const TriangleMesh cube = MakeBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  TriangleMesh output;
  auto expectFailure = [&](const TriangleMesh& input, const RemeshOptions& options) {
    const RemeshResult r = RemeshSurface(input, options, output);
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(output.NumberOfTriangles(), 0);
  };
  RemeshOptions options;
  options.targetEdgeLength = std::nan("");
  expectFailure(cube, options);
  options.targetEdgeLength = -1;
  expectFailure(cube, options);
  options.targetEdgeLength = std::numeric_limits<double>::infinity();
  expectFailure(cube, options);
  options.targetEdgeLength = 1e-5; // about 10^10 triangles
  expectFailure(cube, options);
  options = RemeshOptions();
  options.featureAngleDegrees = std::nan("");
  expectFailure(cube, options);
  options.featureAngleDegrees = 180;
  expectFailure(cube, options);
  options = RemeshOptions();
  options.iterations = -1;
  expectFailure(cube, options);

  // All points at one place: the automatic L is 0.
  TriangleMesh collapsed = cube;
  for (Vec3& p : collapsed.MutablePoints())
  {
    p = Vec3(1, 2, 3);
  }
  expectFailure(collapsed, RemeshOptions());

  // Open surface: the cube without one triangle.
  std::vector<polycube::Triangle> open(cube.Triangles().begin(), cube.Triangles().end() - 1);
  TriangleMesh openMesh(cube.Points(), open);
  openMesh.BuildAdjacency();
  expectFailure(openMesh, RemeshOptions());

  // No adjacency.
  TriangleMesh noAdjacency(cube.Points(), cube.Triangles());
  expectFailure(noAdjacency, RemeshOptions());

  // Inconsistent orientation: one triangle reversed.
  std::vector<polycube::Triangle> flipped = cube.Triangles();
  std::swap(flipped[0][1], flipped[0][2]);
  TriangleMesh flippedMesh(cube.Points(), flipped);
  flippedMesh.BuildAdjacency();
  expectFailure(flippedMesh, RemeshOptions());
}

TEST(SurfaceRemesher, GenusOneOrganicModelWithPrunedFeatureNoise)
{
  TriangleMesh input;
  ASSERT_TRUE(polycube::testing::ReadOBJ(POLYCUBE_DATA_DIR "/rocker-arm.obj", input));
  input.BuildAdjacency();
  ASSERT_EQ(EulerCharacteristic(input), 0);
  RemeshOptions options;
  options.targetEdgeLength = input.MeanEdgeLength();
  TriangleMesh pruned, kept;
  const RemeshResult r = TimedRemesh("rocker-arm pruned", input, options, pruned);
  options.pruneFeatureLength = 0;
  const RemeshResult all = TimedRemesh("rocker-arm all features", input, options, kept);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_TRUE(all.ok) << all.message;
  for (const TriangleMesh* mesh : { &pruned, &kept })
  {
    EXPECT_TRUE(EveryEdgeHasTwoTriangles(*mesh));
    EXPECT_EQ(EulerCharacteristic(*mesh), 0);
    EXPECT_NEAR(mesh->SignedVolume(), input.SignedVolume(), 0.005 * std::abs(input.SignedVolume()));
  }
  // Noise creases on the organic surface end freely; dropping the short ones frees their ends.
  EXPECT_LT(r.cornerVertices, all.cornerVertices);
  EXPECT_LT(r.featureEdges, all.featureEdges);
  EXPECT_GE(r.minAngleDegrees, all.minAngleDegrees);
}
