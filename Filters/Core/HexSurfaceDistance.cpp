#include "HexSurfaceDistance.h"

#include "TriangleClosestPoint.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

// Each bilinear face as the fan of four triangles around its centre: exact at its corners, edge
// midpoints and centre, and independent of a diagonal choice (on a twisted face the two diagonal
// splits differ by far more than the fan differs from the patch).
void BuildQuadFans(const std::vector<Eigen::Vector3d>& points, const std::vector<Quad>& quads, TriangleClosestPoint& fans)
{
  std::vector<Eigen::Vector3d> withCentres = points;
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(4 * quads.size());
  for (const Quad& q : quads)
  {
    const int centre = static_cast<int>(withCentres.size());
    withCentres.push_back(0.25 * (points[q[0]] + points[q[1]] + points[q[2]] + points[q[3]]));
    for (int k = 0; k < 4; ++k) triangles.push_back({ q[k], q[(k + 1) % 4], centre });
  }
  fans.Build(withCentres, triangles);
}

HexSurfaceDistanceResult ComputeHexSurfaceDistance(const HexMesh& hexes, const TriangleMesh& surface, int n)
{
  n = std::max(1, n);
  HexSurfaceDistanceResult r;
  const std::vector<Quad> quads = hexes.BoundaryQuads();
  if (quads.empty() || surface.NumberOfTriangles() == 0)
  {
    return r;
  }
  TriangleClosestPoint toSurface;
  toSurface.Build(surface.Points(), surface.Triangles());
  TriangleClosestPoint toHex;
  BuildQuadFans(hexes.points, quads, toHex);

  Eigen::Vector3d closest;
  int triangle = 0;
  double sum = 0.0;
  long long count = 0;
  for (const Quad& q : quads)
  {
    const Eigen::Vector3d& a = hexes.points[q[0]];
    const Eigen::Vector3d& b = hexes.points[q[1]];
    const Eigen::Vector3d& c = hexes.points[q[2]];
    const Eigen::Vector3d& d = hexes.points[q[3]];
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; j <= n; ++j)
      {
        const double u = double(i) / n, v = double(j) / n;
        const Eigen::Vector3d p = (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
        const double dist = std::sqrt(toSurface.Closest(p, closest, triangle));
        r.hexToSurfaceMax = std::max(r.hexToSurfaceMax, dist);
        sum += dist;
        ++count;
      }
    }
  }
  r.hexToSurfaceMean = sum / count;
  sum = 0.0;
  count = 0;
  for (const Triangle& t : surface.Triangles())
  {
    const Vec3& a = surface.Point(t[0]);
    const Vec3& b = surface.Point(t[1]);
    const Vec3& c = surface.Point(t[2]);
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        const Vec3 p = a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a);
        const double dist = std::sqrt(toHex.Closest(p, closest, triangle));
        r.surfaceToHexMax = std::max(r.surfaceToHexMax, dist);
        sum += dist;
        ++count;
      }
    }
  }
  r.surfaceToHexMean = sum / count;
  r.hausdorff = std::max(r.hexToSurfaceMax, r.surfaceToHexMax);
  const double diagonal = surface.BoundingBoxDiagonal();
  r.relativeHausdorff = diagonal > 0.0 ? r.hausdorff / diagonal : 0.0;
  return r;
}

} // namespace polycube
