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
//
// Selective padding puts the layer under some boundary quads only (SelectPaddedQuads: the charts
// with a polycube edge on a smooth part of the surface). The layer then ends at convex polycube
// edges: a vertex there is copied along the normals of its padded quads only, so its copy lies
// on the unpadded chart, whose quads take it, and the layer's side faces become boundary quads
// of that chart. A layer cannot end at a concave edge (the unpadded chart would fold into the
// volume), nor at a vertex where an unpadded quad faces along a padded one's axis, so the
// selection is closed over both.
#pragma once

#include "HexMesh.h"

#include <string>
#include <vector>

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

/// Which boundary quads selective padding puts the layer under, and why.
struct HexPaddingSelection
{
  /// One flag per quad of HexMesh::BoundaryQuads() (same order).
  std::vector<char> selected;
  int charts = 0;         ///< connected regions of boundary quads of one label
  int selectedCharts = 0; ///< charts selected (smooth edges, then the closure)
  int smoothCharts = 0;   ///< charts selected for a smooth polycube edge of their own
  int smoothEdgeSegments = 0; ///< boundary edges on a polycube edge where the surface is smooth
  bool All() const { return this->selectedCharts == this->charts; }
  bool None() const { return this->selectedCharts == 0; }
};

/// The charts of the hex mesh's boundary (regions of quads of one polycube label) that have a
/// polycube edge on a smooth part of the surface -- a boundary edge between quads of different
/// labels whose outward normals (in the model's space) are less than `smoothEdgeAngle` degrees
/// apart, where a hex with a face on each is nearly flat -- closed over concave polycube edges
/// and over vertices where an unpadded quad's label shares an axis with a padded one's.
HexPaddingSelection SelectPaddedQuads(const HexMesh& mesh, double smoothEdgeAngle);

class HexPadding
{
public:
  /// Thickness of the layer in mean hex edge lengths at each vertex (default 0.3).
  void SetThickness(double thickness) { this->thickness = thickness; }
  double GetThickness() const { return this->thickness; }

  /// Adds the layer to `mesh` in place. Fails (mesh unchanged) when the mesh has no boundary, or
  /// when a boundary vertex carries opposite labels (the polycube is thinner than one cell there).
  bool Pad(HexMesh& mesh, HexPaddingResult& out) const;
  /// The same under the boundary quads flagged in `selected` only (one flag per quad of
  /// mesh.BoundaryQuads(); a selection closed as SelectPaddedQuads closes it).
  bool Pad(HexMesh& mesh, HexPaddingResult& out, const std::vector<char>& selected) const;

private:
  double thickness = 0.3;
  static constexpr int maximumHalvings = 4;
};

} // namespace polycube
