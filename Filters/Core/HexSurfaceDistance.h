// HexSurfaceDistance: sampled two-sided (Hausdorff) distance between the boundary quads of a hex
// mesh and a triangle surface.
//
// Hex -> surface: points of a regular (n+1) x (n+1) parameter grid on each boundary quad's
// bilinear patch, to their closest point on the surface triangles. Surface -> hex: barycentric
// grid points (n per edge) of each triangle to the closest point of the quads, each as the fan of
// four triangles around its centre (the bilinear patch to second order, whatever its twist). Both use an AABB tree (TriangleClosestPoint).
#pragma once

#include "HexMesh.h"
#include "TriangleClosestPoint.h"
#include "TriangleMesh.h"

namespace polycube
{

struct HexSurfaceDistanceResult
{
  double hexToSurfaceMax = 0.0, hexToSurfaceMean = 0.0;
  double surfaceToHexMax = 0.0, surfaceToHexMean = 0.0;
  /// max of the two maxima
  double hausdorff = 0.0;
  /// hausdorff / bounding-box diagonal of the surface
  double relativeHausdorff = 0.0;
};

/// Indexes each quad as the fan of four triangles around its centre, for the closest point on
/// the quads; triangle k of quad i's fan is triangle 4 i + k.
void BuildQuadFans(const std::vector<Eigen::Vector3d>& points, const std::vector<Quad>& quads, TriangleClosestPoint& fans);

/// Samples n subdivisions per quad / triangle edge (n >= 1).
HexSurfaceDistanceResult ComputeHexSurfaceDistance(const HexMesh& hexes, const TriangleMesh& surface, int n = 3);

} // namespace polycube
