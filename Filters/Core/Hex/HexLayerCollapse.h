// HexLayerCollapse: removes the sheets of hexes that the quantisation's chain forces between two
// chart planes that lie closer than a cell.
//
// PolycubeQuantization keeps every pair of consecutive distinct plane values of an axis at least
// one integer apart, so that its per-axis remap stays invertible. Two unrelated charts whose
// planes differ by a small fraction of a cell (the soles of two legs, two steps of a staircase
// on different sides of a model) therefore get one layer of grid cells between them, and that
// layer, mapped back, is a sheet of hexes across the whole cross-section that is as thin as the
// planes are close: edges of 1/1000 of the others on spot. Such sheets are what a finer
// quantisation (Protais et al. 2022) merges. Here the extracted grid is collapsed instead: the
// layer between integers k and k+1 of axis d is removed (its hexes deleted, the grid points of
// level k+1 merged into those of level k, every level above shifted down), which is the integer
// polycube in which the two planes share one integer.
//
// A layer is a candidate when its two planes are one integer apart and their continuous distance
// is below MaximumThickness cells (default 0.5: rounding alone would have merged them).
// Candidates are tried thinnest first; a collapse is kept only when
//  - no column of the grid loses a one-cell plate or closes a one-cell gap (the cell of the
//    layer differs from the cells below and above it, which agree),
//  - the mesh stays conforming and its boundary a closed 2-manifold of the same Euler
//    characteristic and number of components (this rejects the layers whose removal would let
//    two charts of opposite orientation meet along an edge or at a vertex),
//  - no more hexes are inverted than before.
// A merged grid point takes the position of the point of the pair that carries more polycube
// labels on the boundary (a crease point over a face point, a boundary point over an interior
// one), the mean of both when they carry as many: the layer is thinner than half a cell, so the
// two are close, and the smoothing that follows places them.
#pragma once

#include "HexMesh.h"
#include "PolycubeQuantization.h"

#include <array>

namespace polycube
{

struct HexLayerCollapseResult
{
  int candidates = 0;                   ///< layers thin enough to be tried
  int collapsed = 0;                    ///< layers removed
  std::array<int, 3> collapsedPerAxis{ 0, 0, 0 };
  int removedHexes = 0;
};

class HexLayerCollapse
{
public:
  /// Continuous distance between the two planes, in cells, below which their layer is tried
  /// (default 0.5).
  void SetMaximumThickness(double cells) { this->maximumThickness = cells; }
  double GetMaximumThickness() const { return this->maximumThickness; }

  /// The layers of `quantized` thin enough to be tried (before the checks on the grid).
  int CountCandidates(const QuantizedPolycube& quantized) const;

  /// Collapses the thin layers of `mesh`, an extracted grid (integer polycubePoints) of
  /// `quantized`, in place.
  void Collapse(HexMesh& mesh, const QuantizedPolycube& quantized, HexLayerCollapseResult& out) const;

private:
  double maximumThickness = 0.5;
};

} // namespace polycube
