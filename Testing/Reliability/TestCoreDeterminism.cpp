// Determinism of the core: the labeling, the corner classification and the remeshing give
// bit-identical results when run twice, and when run in two threads at once (no hidden shared
// state). Checked on real models, not on exact polycubes, so that ties and rounding matter.
#include "InitialLabeling.h"
#include "MeshValidator.h"
#include "SurfaceRemesher.h"
#include "TestMeshIO.h"
#include "ValidityChecker.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

using namespace polycube;

namespace
{

// Everything a stage outputs, flattened to bytes so that equality is bit for bit.
struct Outcome
{
  std::vector<unsigned char> bytes;
  template <typename T>
  void Add(const T* data, size_t count)
  {
    const auto* p = reinterpret_cast<const unsigned char*>(data);
    this->bytes.insert(this->bytes.end(), p, p + sizeof(T) * count);
  }
  template <typename T>
  void Add(const std::vector<T>& values)
  {
    this->Add(values.data(), values.size());
  }
  void Add(double value) { this->Add(&value, 1); }
};

TriangleMesh Load(const std::string& name)
{
  TriangleMesh mesh;
  EXPECT_TRUE(polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh)) << name;
  const ValidationReport report = MeshValidator().CheckAndOrient(mesh);
  EXPECT_TRUE(report.IsValid()) << report.ErrorSummary();
  return mesh;
}

Outcome LabelAndClassify(const TriangleMesh& mesh)
{
  Outcome o;
  const LabelingResult labeling = InitialLabeling::Compute(mesh, LabelingOptions());
  o.Add(labeling.labels);
  o.Add(labeling.dataEnergy);
  o.Add(labeling.smoothnessEnergy);
  ValidityChecker checker;
  const ValidityReport& r = checker.Evaluate(mesh, labeling.labels);
  o.Add(r.cornerType);
  o.Add(r.cornerConnectivity);
  o.Add(r.turningPoint);
  o.Add(r.charts.triangleChart);
  o.Add(r.validityEnergy);
  o.Add(r.invalidityScore);
  for (const BoundaryLoop& loop : r.loops)
  {
    o.Add(loop.vertices);
  }
  return o;
}

Outcome Remesh(const TriangleMesh& mesh)
{
  Outcome o;
  TriangleMesh remeshed;
  const RemeshResult result = RemeshSurface(mesh, RemeshOptions(), remeshed);
  EXPECT_TRUE(result.ok) << result.message;
  o.Add(remeshed.Points());
  o.Add(remeshed.Triangles());
  o.Add(result.minAngleDegrees);
  o.Add(result.maxDistanceToInput);
  return o;
}

// Runs `stage` twice in a row, then twice concurrently; all four must agree byte for byte.
template <typename Stage>
void ExpectDeterministic(const TriangleMesh& mesh, Stage stage)
{
  const Outcome first = stage(mesh);
  const Outcome second = stage(mesh);
  ASSERT_FALSE(first.bytes.empty());
  EXPECT_TRUE(first.bytes == second.bytes) << "two serial runs differ";
  Outcome a, b;
  std::thread ta([&] { a = stage(mesh); });
  std::thread tb([&] { b = stage(mesh); });
  ta.join();
  tb.join();
  EXPECT_TRUE(a.bytes == first.bytes) << "a concurrent run differs from the serial one";
  EXPECT_TRUE(b.bytes == first.bytes) << "a concurrent run differs from the serial one";
}

} // namespace

TEST(CoreDeterminism, LabelAndClassifyFandisk)
{
  ExpectDeterministic(Load("fandisk.obj"), LabelAndClassify);
}

TEST(CoreDeterminism, LabelAndClassifyRockerArm)
{
  ExpectDeterministic(Load("rocker-arm.obj"), LabelAndClassify);
}

TEST(CoreDeterminism, RemeshCoarseBracket)
{
  ExpectDeterministic(Load("coarse_bracket.stl"), Remesh);
}
