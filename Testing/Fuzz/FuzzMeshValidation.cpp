// Fuzz target (a): a triangle mesh from raw bytes through MeshValidator, and, when the mesh
// passes, through the labeling, the corner classification and the remesher.
//
// Input layout: byte 0 = number of points n; byte 1 = coordinate mode (even: small lattice
// coordinates, int8 / 4, so that closed, coincident and degenerate configurations are likely;
// odd: raw IEEE doubles, so NaN, infinities, denormals and 1e300 appear); then 3n coordinates;
// then triangles as three bytes each, taken modulo n + 2 (so that indices past the last point
// occur) until the input ends.
//
// Checked beyond "no crash, no sanitizer report": Check() leaves the mesh unchanged, Check()
// and CheckAndOrient() agree on validity up to orientation, a valid mesh comes out outward with
// a non-negative genus, and every later stage accepts a valid mesh.
#include "FuzzInput.h"
#include "InitialLabeling.h"
#include "Labels.h"
#include "MeshValidator.h"
#include "SurfaceRemesher.h"
#include "ValidityChecker.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace polycube;

namespace
{
void Require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FuzzMeshValidation: invariant violated: %s\n", what);
    std::abort();
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  polycube_fuzz::FuzzInput in(data, size);
  const int n = in.Byte();
  const bool raw = in.Byte() & 1;
  std::vector<Vec3> points(n);
  for (Vec3& p : points)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[c] = raw ? in.RawDouble() : static_cast<std::int8_t>(in.Byte()) / 4.0;
    }
  }
  std::vector<Triangle> triangles;
  while (in.Remaining() > 0 && triangles.size() < 4096)
  {
    Triangle t;
    for (int& v : t)
    {
      v = in.Byte() % (n + 2);
    }
    triangles.push_back(t);
  }

  const TriangleMesh original(points, triangles);
  MeshValidator validator;
  const ValidationReport checked = validator.Check(original);
  // Bitwise: NaN coordinates never compare equal.
  Require((points.empty() || std::memcmp(original.Points().data(), points.data(), points.size() * sizeof(Vec3)) == 0) &&
      original.Triangles() == triangles,
    "Check() modified the mesh");
  Require(checked.numberOfTriangles == static_cast<int>(triangles.size()), "triangle count");
  Require(checked.IsValid() == checked.errors.empty(), "IsValid");

  TriangleMesh mesh(points, triangles);
  const ValidationReport oriented = validator.CheckAndOrient(mesh);
  // Orientation is the only thing CheckAndOrient may repair.
  const bool onlyOrientation = !checked.IsValid() && oriented.IsValid();
  Require(checked.IsValid() ? oriented.IsValid() : (oriented.IsValid() == onlyOrientation), "Check vs CheckAndOrient");
  if (!oriented.IsValid())
  {
    return 0;
  }
  Require(oriented.genus >= 0, "genus of a valid surface");
  Require(mesh.SignedVolume() > 0, "a valid surface comes out outward");

  LabelingOptions options;
  options.maximumSweeps = 2;
  const LabelingResult labeling = InitialLabeling::Compute(mesh, options);
  Require(labeling.labels.size() == triangles.size(), "one label per triangle");
  for (int label : labeling.labels)
  {
    Require(IsValidLabel(label), "labels are 0..5");
  }
  ValidityChecker checker;
  const ValidityReport& report = checker.Evaluate(mesh, labeling.labels);
  Require(static_cast<int>(report.cornerType.size()) == mesh.NumberOfPoints(), "one corner type per point");
  Require(report.genus == oriented.genus, "classifier and validator agree on the genus");

  RemeshOptions remesh;
  remesh.iterations = 1;
  // A coarse target and a cap keep the work per input small (the default target would make
  // thousands of triangles from a tetrahedron).
  remesh.targetEdgeLength = mesh.BoundingBoxDiagonal() / 8;
  remesh.maxTriangles = 5000;
  TriangleMesh remeshed;
  const RemeshResult result = RemeshSurface(mesh, remesh, remeshed);
  Require(result.ok || !result.message.empty(), "a failed remesh says why");
  if (result.ok)
  {
    const ValidationReport again = validator.Check(remeshed);
    if (!again.IsValid())
    {
      std::fprintf(stderr, "remeshed surface: %s\n", again.ErrorSummary().c_str());
    }
    Require(again.IsValid(), "the remesher's output is a valid surface");
  }
  return 0;
}
