// HexPadding: a padding (pillow) layer inserted into a finished hex mesh, placed in the model's
// space.
//
// Every boundary vertex gets an inner copy; the hexes take the copies and each boundary quad
// spans a new hex to the copies of its corners, so no hex keeps more than one face on the
// boundary. The boundary itself does not move: it is where the smoothing fitted it. The copy of
// a vertex goes inwards by thickness x (its mean hex edge length) along the sum, over the polycube
// labels of its quads, of each label's mean unit normal: one normal on a face, two at a crease
// (so a crease on a smooth part of the surface gets a copy twice as deep, which opens up the
// hex that had two faces on that crease), three at a corner. The labels come from the polycube
// points (HexBoundaryStructure), so the copy of a crease vertex on a flat stretch of the surface
// still counts two normals. Where a copy would invert or flatten a hex that was valid, its offset
// is halved (up to `maximumHalvings` times, then the copy stays at its vertex's offset of
// 1/2^maximumHalvings). The copies' polycube points are their vertices' moved inwards by the
// thickness along the label directions, so the padded mesh has the boundary structure of the
// unpadded one.
#pragma once

#include "HexMesh.h"

#include <string>

namespace polycube
{

struct HexPaddingResult
{
  bool ok = false;
  std::string message;
  int paddingHexes = 0;    ///< hexes added, one per boundary quad
  int shortenedCopies = 0; ///< copies whose offset was halved at least once
  int invertedAfter = 0;   ///< hexes valid before whose copies still invert them
};

class HexPadding
{
public:
  /// Thickness of the layer in mean hex edge lengths at each vertex (default 0.3).
  void SetThickness(double thickness) { this->thickness = thickness; }
  double GetThickness() const { return this->thickness; }

  /// Adds the layer to `mesh` in place. Fails (mesh unchanged) when the mesh has no boundary, or
  /// when a boundary vertex carries opposite labels (the polycube is thinner than one cell there).
  bool Pad(HexMesh& mesh, HexPaddingResult& out) const;

private:
  double thickness = 0.3;
  static constexpr int maximumHalvings = 4;
};

} // namespace polycube
