// HexMesh: a VTK-free all-hex mesh (VTK_HEXAHEDRON node order).
//
// Node order of the unit cube: (0,0,0), (1,0,0), (1,1,0), (0,1,0), then the same four at z = 1
// (0-3 the bottom face, counterclockwise seen from the top, i+4 above i).
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace polycube
{

using Hex = std::array<int, 8>;
using Quad = std::array<int, 4>;

struct HexMesh
{
  /// Vertex positions (the original model's space).
  std::vector<Eigen::Vector3d> points;
  /// Vertex positions in the (integer) polycube: grid coordinates for extracted vertices; padding
  /// copies them to its surface vertices. Smoothing reads the boundary structure (faces, creases,
  /// corners) from them.
  std::vector<Eigen::Vector3d> polycubePoints;
  /// Hexahedra in VTK order.
  std::vector<Hex> hexes;

  int NumberOfPoints() const { return static_cast<int>(this->points.size()); }
  int NumberOfHexes() const { return static_cast<int>(this->hexes.size()); }

  /// The six faces of a hex in VTK order, each outward for a positively oriented hex.
  static constexpr int FaceCorners[6][4] = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 },
    { 0, 3, 2, 1 }, { 4, 5, 6, 7 } };
  /// The twelve edges of a hex.
  static constexpr int EdgeCorners[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 },
    { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

  /// Faces used by exactly one hex, outward (as they appear in that hex). `boundaryHex`, when
  /// given, receives the owning hex of each. Counts faces used by more than two hexes in
  /// `overused` (0 for a conforming mesh) and by exactly two in `interior`.
  std::vector<Quad> BoundaryQuads(std::vector<int>* boundaryHex = nullptr, int* interior = nullptr, int* overused = nullptr) const;
};

/// Point (s, t) in [0,1]^2 of the bilinear patch through the corners a, b, c, d of a quad.
inline Eigen::Vector3d BilinearPoint(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  const Eigen::Vector3d& d, double s, double t)
{
  return (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
}

} // namespace polycube
