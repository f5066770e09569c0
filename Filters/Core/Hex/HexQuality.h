// HexQuality: scaled Jacobian of hexahedra (VTK order), as Verdict (vtkMeshQuality) defines it.
//
// At each corner the three edges to its neighbours, in right-handed order for a positive hex,
// are normalised; the corner's scaled Jacobian is their determinant. Like Verdict, the centre
// is evaluated too, from the normalised principal axes (each the sum of four parallel edges).
// The hex's value is the minimum of these 9: 1 for a parallelepiped with right angles, <= 0
// when some corner is inverted or flat, 0 when an edge or axis has zero length (Verdict returns
// 1e30 there; here such a hex counts as invalid).
#pragma once

#include "HexMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace polycube
{

/// The 3 neighbours of each hex corner, right-handed for a positively oriented hex.
constexpr int HexCornerNeighbors[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 },
  { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };

/// Scaled Jacobian of a hex from its 8 corner positions.
double HexScaledJacobian(const std::array<Eigen::Vector3d, 8>& corners);

/// Scaled Jacobian of hex h of a mesh.
double HexScaledJacobian(const HexMesh& mesh, int h);

/// Below this scaled Jacobian a hex that is not inverted is degenerate: a corner's three edges
/// are coplanar to rounding (two of them collinear), so its Jacobian there is zero.
constexpr double DegenerateScaledJacobian = 1e-6;

struct HexQualityStatistics
{
  double minimum = 0.0; ///< smallest scaled Jacobian (0 for an empty mesh)
  double mean = 0.0;    ///< mean scaled Jacobian
  int inverted = 0;     ///< hexes with scaled Jacobian <= 0
  int degenerate = 0;   ///< hexes with 0 < scaled Jacobian < DegenerateScaledJacobian
};

/// Scaled Jacobian of every hex (into `perHex` when given) and their statistics.
HexQualityStatistics ComputeHexQuality(const HexMesh& mesh, std::vector<double>* perHex = nullptr);

} // namespace polycube
