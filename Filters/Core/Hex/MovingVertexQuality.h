// MovingVertexQuality: scaled Jacobians of the hexes around one vertex while only that vertex
// moves, as the smoothing's trial positions need them.
//
// A hex corner's value depends on the corner and its three neighbours, so moving one vertex
// changes 4 of a hex's 8 corner values (and the centre's). Prepare computes the other 4 once;
// each trial position then costs about half a full evaluation. The values are those of
// HexScaledJacobian (HexQuality.h), bit for bit.
#pragma once

#include "HexMesh.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace polycube
{

class MovingVertexQuality
{
public:
  /// Prepares the `count` hexes `hexes` (ids into mesh.hexes, each containing `vertex`) for
  /// trial positions of `vertex`; the other vertices must stay where they are until the next
  /// Prepare.
  void Prepare(const HexMesh& mesh, int vertex, const int* hexes, int count);

  int NumberOfHexes() const { return static_cast<int>(this->prepared.size()); }

  /// Scaled Jacobian of the i-th prepared hex with the vertex at `position`.
  double Evaluate(int i, const Eigen::Vector3d& position) const;

private:
  struct PreparedHex
  {
    std::array<Eigen::Vector3d, 8> corners;
    std::array<Eigen::Vector3d, 12> edge;
    std::array<double, 12> length;
    std::array<signed char, 12> movingSlot; // which of the vertex's 3 edges edge k is, or -1
    int corner = 0;           // the vertex's corner in this hex
    double fixedWorst = 1.0;  // min(1, values of the 4 corners away from it)
    bool fixedCollapsed = false;
  };
  std::vector<PreparedHex> prepared;
};

} // namespace polycube
