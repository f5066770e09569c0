// TetLocator: point location in a tetrahedral mesh by a uniform grid of tet bounding boxes.
//
// Built for the polycube domain of a map (HexExtraction): the positions are not the TetMesh's
// own, so they are passed separately. Each tet's affine inverse is precomputed so a query costs
// a few dot products per candidate tet.
#pragma once

#include "TetMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace polycube
{

class TetLocator
{
public:
  /// Indexes the tets under the given vertex positions (one per mesh point). Flat or inverted
  /// tets are skipped (they cannot contain a point with well-defined barycentrics).
  void Build(const std::vector<Eigen::Vector3d>& points, const std::vector<Tet>& tets);

  /// The tet containing p: the candidate with the largest minimum barycentric coordinate, if
  /// that is >= -tolerance; else -1. On success `barycentric` holds its coordinates (weights of
  /// the tet's vertices 0..3, summing to 1, not clamped).
  int Locate(const Eigen::Vector3d& p, double tolerance, std::array<double, 4>& barycentric) const;

  /// Number of indexed tets.
  int NumberOfTets() const { return static_cast<int>(this->origin.size()); }

private:
  long long CellIndex(int i, int j, int k) const { return (static_cast<long long>(k) * this->dims[1] + j) * this->dims[0] + i; }

  Eigen::Vector3d low = Eigen::Vector3d::Zero();
  double cellSize = 1.0;
  std::array<int, 3> dims{ 0, 0, 0 };
  std::vector<int> cellOffsets; // CSR rows per grid cell
  std::vector<int> cellTets;
  std::vector<int> tetIds;                   // per indexed tet: id in the input
  std::vector<Eigen::Vector3d> origin;       // p0 of each indexed tet
  std::vector<Eigen::Matrix3d> inverse;      // inverse of [p1-p0 p2-p0 p3-p0]
};

} // namespace polycube
