// TriangleClosestPoint: closest point on a set of triangles (AABB tree, median splits).
//
// Used to project smoothed hex boundary vertices onto the input surface and to measure the
// Hausdorff distance between the hex boundary and the input surface.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace polycube
{

class TriangleClosestPoint
{
public:
  /// Indexes the triangles (vertex ids into points); copies the geometry.
  void Build(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles);

  /// Closest point to p on the triangles; returns its squared distance and sets `closest` and
  /// `triangle` (-1 and +inf when there are no triangles).
  double Closest(const Eigen::Vector3d& p, Eigen::Vector3d& closest, int& triangle) const;

  /// Closest point on one triangle (a, b, c) to p.
  static Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
    const Eigen::Vector3d& b, const Eigen::Vector3d& c);

  int NumberOfTriangles() const { return static_cast<int>(this->corners.size()); }
  /// The corners of triangle k (as given to Build).
  const std::array<Eigen::Vector3d, 3>& Corners(int k) const { return this->corners[this->slot[k]]; }

private:
  struct Node
  {
    Eigen::Vector3d low, high;
    int left = -1, right = -1; // children, or -1 for a leaf
    int begin = 0, end = 0;    // leaf range in order
  };
  int BuildNode(int begin, int end);

  // Triangle corners in tree order (by id while the tree is built); order[i] is the id of the
  // triangle at position i, slot[id] its position.
  std::vector<std::array<Eigen::Vector3d, 3>> corners;
  std::vector<int> order, slot;
  std::vector<Node> nodes;
};

} // namespace polycube
