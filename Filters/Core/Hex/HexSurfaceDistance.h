// HexSurfaceDistance: two-sided (Hausdorff) distance between the boundary quads of a hex mesh
// and a triangle surface, certified to a tolerance.
//
// Hex -> surface: points of each boundary quad's bilinear patch to their closest point on the
// surface triangles. Surface -> hex: points of each triangle to the closest point of the quads,
// each as the fan of four triangles around its centre (the bilinear patch to second order,
// whatever its twist). Both start from a regular grid (n subdivisions per quad / triangle edge),
// then subdivide the grid's pieces where the maximum could still be larger (see
// ComputeHexSurfaceDistance). Both use an AABB tree (TriangleClosestPoint).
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
  /// Where the maxima are: the point of the hex boundary farthest from the surface, the point of
  /// the surface farthest from the hex boundary, and the one of the two that makes the Hausdorff
  /// distance.
  Eigen::Vector3d hexToSurfaceWorst = Eigen::Vector3d::Zero(), surfaceToHexWorst = Eigen::Vector3d::Zero();
  Eigen::Vector3d hausdorffPoint = Eigen::Vector3d::Zero();
  /// max of the two maxima
  double hausdorff = 0.0;
  /// hausdorff / bounding-box diagonal of the surface
  double relativeHausdorff = 0.0;
  /// Per hex: the largest distance found on its boundary faces, to the surface or from the surface
  /// points whose closest face it is (0 for interior hexes); its maximum is `hausdorff`.
  std::vector<double> hexDeviation;
  /// The true maxima exceed the ones reported by at most this (0 when only sampled).
  double certifiedTolerance = 0.0;
  /// certifiedTolerance / bounding-box diagonal of the surface
  double relativeCertifiedTolerance = 0.0;
  /// True when the certification reached the requested tolerance (false when only sampled or
  /// when its split budget ran out first; certifiedTolerance then says how far it got).
  bool certified = false;
};

/// Indexes each quad as the fan of four triangles around its centre, for the closest point on
/// the quads; triangle k of quad i's fan is triangle 4 i + k.
void BuildQuadFans(const std::vector<Eigen::Vector3d>& points, const std::vector<Quad>& quads, TriangleClosestPoint& fans);

/// Samples n subdivisions per quad / triangle edge (n >= 1; the means are over these samples).
/// With relativeTolerance > 0 the maxima are then certified: pieces of the grid where the
/// distance could exceed the largest found by more than relativeTolerance x the diagonal are
/// subdivided until none can (the distance is 1-Lipschitz, so its maximum over a piece is at most
/// the largest corner value plus a multiple of the piece's diameter). relativeTolerance 0 keeps
/// the plain samples, which miss a bulge between them (a long edge's midpoint, for n = 3).
HexSurfaceDistanceResult ComputeHexSurfaceDistance(
  const HexMesh& hexes, const TriangleMesh& surface, int n = 3, double relativeTolerance = 1e-4);

} // namespace polycube
