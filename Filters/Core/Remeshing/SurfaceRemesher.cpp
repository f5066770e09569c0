// RemeshSurface: checks the input and the options, chooses the target edge length, runs the
// remeshing rounds on a WorkMesh (RemeshWorkMesh.h) over the input's feature graph
// (RemeshInputSurface.h), and validates and measures the result.
#include "SurfaceRemesher.h"

#include "RemeshInputSurface.h"
#include "RemeshWorkMesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace polycube
{
namespace
{

using remeshing::InputSurface;
using remeshing::Pi;
using remeshing::WorkMesh;

/// Euler characteristic V - E + F of a mesh with adjacency.
int EulerCharacteristic(const TriangleMesh& mesh)
{
  return mesh.NumberOfPoints() - mesh.NumberOfEdges() + mesh.NumberOfTriangles();
}

// Why `input` or `options` cannot be remeshed, or empty when they can; `totalArea` is then the
// input's area.
std::string CheckInput(const TriangleMesh& input, const RemeshOptions& options, double& totalArea)
{
  if (!input.HasAdjacency())
  {
    return "The input mesh has no adjacency: call BuildAdjacency() first.";
  }
  if (input.NumberOfTriangles() < 4)
  {
    return "The input surface has fewer than 4 triangles and cannot be closed.";
  }
  if (!std::isfinite(options.featureAngleDegrees) || options.featureAngleDegrees <= 0 ||
    options.featureAngleDegrees >= 180)
  {
    return "The feature angle must lie strictly between 0 and 180 degrees.";
  }
  if (options.iterations < 0)
  {
    return "The number of iterations must not be negative.";
  }
  if (!std::isfinite(options.pruneFeatureLength) || options.pruneFeatureLength < 0)
  {
    return "The dangling-feature pruning length must be a finite, non-negative number.";
  }
  if (!std::isfinite(options.targetEdgeLength) || options.targetEdgeLength < 0)
  {
    return "The target edge length must be a finite, non-negative number (0 chooses it automatically).";
  }
  for (const Vec3& p : input.Points())
  {
    if (!p.allFinite())
    {
      return "The input surface has a point with a non-finite coordinate.";
    }
  }
  totalArea = 0;
  for (int t = 0; t < input.NumberOfTriangles(); ++t)
  {
    const double a = input.TriangleArea(t);
    if (!(a > 0))
    {
      return "The input surface has a degenerate (zero-area) triangle: " + std::to_string(t) + ".";
    }
    totalArea += a;
  }
  return std::string();
}

// The split / collapse / flip / smooth rounds, then a final polish: flips that raise the
// smallest angle of nearly flat pairs, one more smoothing of the improved connectivity, and
// those flips again.
void RunRounds(WorkMesh& mesh, const RemeshOptions& options, double L)
{
  const double high = 4.0 / 3.0 * L;
  const double low = 4.0 / 5.0 * L;
  // Flips must not bend the surface by more than this, unless it was bent that much already.
  const double flipNormalCos = std::cos(20.0 * Pi / 180.0);
  for (int iteration = 0; iteration < options.iterations; ++iteration)
  {
    mesh.SplitLongEdges(high);
    if (options.collapseShortEdges)
    {
      mesh.CollapseShortEdges(low, high);
    }
    mesh.FlipTowardTargetValences(flipNormalCos);
    mesh.SmoothAndProject();
  }
  const double flatCos = std::cos(5.0 * Pi / 180.0);
  if (options.iterations > 0)
  {
    mesh.FlipTowardLargerAngles(flatCos);
    mesh.SmoothAndProject();
    mesh.FlipTowardLargerAngles(flatCos);
  }
}

// Why `output` is not a valid remesh of `input` (an internal error), or empty when it is;
// `minAngle` is then its smallest interior angle.
std::string CheckOutput(const TriangleMesh& input, const TriangleMesh& output, double& minAngle)
{
  for (int e = 0; e < output.NumberOfEdges(); ++e)
  {
    if (output.EdgeValence(e) != 2)
    {
      return "Internal error: the remeshed surface has an edge shared by " + std::to_string(output.EdgeValence(e)) +
        " triangles.";
    }
  }
  if (EulerCharacteristic(output) != EulerCharacteristic(input))
  {
    return "Internal error: remeshing changed the Euler characteristic from " +
      std::to_string(EulerCharacteristic(input)) + " to " + std::to_string(EulerCharacteristic(output)) + ".";
  }
  if ((output.SignedVolume() > 0) != (input.SignedVolume() > 0))
  {
    return "Internal error: remeshing reversed the orientation of the surface.";
  }
  minAngle = Pi;
  for (int t = 0; t < output.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      minAngle = std::min(minAngle, output.CornerAngle(t, k));
    }
  }
  if (!(minAngle > 0))
  {
    return "Internal error: the remeshed surface has a degenerate triangle.";
  }
  return std::string();
}

} // namespace

double EdgeLengthForTriangles(double area, int triangles)
{
  return std::sqrt(4.0 * area / (std::sqrt(3.0) * triangles));
}

RemeshResult RemeshSurface(const TriangleMesh& input, const RemeshOptions& options, TriangleMesh& output)
{
  RemeshResult result;
  output.SetGeometry({}, {});
  result.inputTriangles = input.NumberOfTriangles();
  auto fail = [&](const std::string& message) {
    result.ok = false;
    result.message = message;
    output.SetGeometry({}, {});
    return result;
  };

  double totalArea = 0;
  std::string message = CheckInput(input, options, totalArea);
  if (!message.empty())
  {
    return fail(message);
  }
  double L = options.targetEdgeLength;
  if (L == 0)
  {
    L = std::min(input.MeanEdgeLength(), input.BoundingBoxDiagonal() / 50.0);
  }
  if (!(L > 0) || !std::isfinite(L))
  {
    return fail("The automatic target edge length is not positive (the input has no extent).");
  }
  result.targetEdgeLength = L;
  // An equilateral triangle of side L covers sqrt(3)/4 L^2.
  const double expectedTriangles = totalArea / (std::sqrt(3.0) / 4.0 * L * L);
  if (expectedTriangles > options.maxTriangles)
  {
    std::ostringstream s;
    s << "The target edge length " << L << " would give about " << static_cast<long long>(expectedTriangles)
      << " triangles, more than the limit of " << options.maxTriangles << ".";
    return fail(s.str());
  }

  InputSurface surface;
  surface.Build(input, options.featureAngleDegrees, options.pruneFeatureLength * L);
  WorkMesh mesh;
  if (!mesh.Build(input, surface, message))
  {
    return fail(message);
  }
  RunRounds(mesh, options, L);
  mesh.CopyTo(output);

  // Validate before handing the result out.
  double minAngle = Pi;
  message = CheckOutput(input, output, minAngle);
  if (!message.empty())
  {
    return fail(message);
  }
  result.ok = true;
  result.outputTriangles = output.NumberOfTriangles();
  result.minAngleDegrees = minAngle * 180.0 / Pi;
  result.meanEdgeLength = output.MeanEdgeLength();
  result.featureEdges = mesh.CountFeatureEdges();
  result.cornerVertices = mesh.CountCorners();
  for (const Vec3& p : output.Points())
  {
    result.maxDistanceToInput = std::max(result.maxDistanceToInput, (surface.ClosestOnPatch(p, -1) - p).norm());
  }
  return result;
}

} // namespace polycube
