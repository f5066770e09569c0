// TetMesh: a VTK-free tetrahedral mesh of the volume bounded by a closed triangle surface.
//
// Produced by Tetrahedralizer. The input surface vertices keep their indices (points
// 0 .. numberOfSurfacePoints-1); interior Steiner points follow. Every boundary face is one
// input triangle (TetGen's Y switch), recorded with its input triangle id, so surface labels
// transfer to the volume 1:1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace polycube
{

using Tet = std::array<int, 4>;

struct TetMesh
{
  /// Vertex positions; 0 .. numberOfSurfacePoints-1 are the input surface vertices, unchanged.
  std::vector<Eigen::Vector3d> points;
  /// Tetrahedra, positively oriented: (p1-p0) . ((p2-p0) x (p3-p0)) > 0.
  std::vector<Tet> tets;
  /// Boundary faces, one per input triangle, in input triangle order and orientation (outward).
  std::vector<std::array<int, 3>> boundaryFaces;
  /// Input triangle id of each boundary face (the identity with the current Tetrahedralizer,
  /// kept explicit so other producers may reorder).
  std::vector<int> boundaryFaceTriangle;
  /// The tet that owns each boundary face.
  std::vector<int> boundaryFaceTet;
  /// Number of input surface vertices (they come first in points).
  int numberOfSurfacePoints = 0;

  int NumberOfPoints() const { return static_cast<int>(this->points.size()); }
  int NumberOfTets() const { return static_cast<int>(this->tets.size()); }

  /// Signed volume of tet t in the given positions (positive when positively oriented).
  static double SignedVolume(const std::vector<Eigen::Vector3d>& pts, const Tet& t)
  {
    const Eigen::Vector3d a = pts[t[1]] - pts[t[0]];
    const Eigen::Vector3d b = pts[t[2]] - pts[t[0]];
    const Eigen::Vector3d c = pts[t[3]] - pts[t[0]];
    return a.dot(b.cross(c)) / 6.0;
  }

  /// Signed volume of tet t.
  double TetVolume(int t) const { return SignedVolume(this->points, this->tets[t]); }

  /// Sum of the signed tet volumes.
  double TotalVolume() const
  {
    double v = 0.0;
    for (const Tet& t : this->tets)
    {
      v += SignedVolume(this->points, t);
    }
    return v;
  }
};

} // namespace polycube
