// HexPadding: one padding (pillow) layer of hexes at the boundary of a hex mesh.
//
// Every boundary vertex is duplicated: the copy stays where it is (on the surface) and the
// original, still used by the old hexes, is pushed inward along the vertex normal of the boundary
// quads by Thickness x the mean length of its hex edges. Each boundary quad then spans one new
// hex between the pushed quad and its copy. Afterwards no old hex touches the surface, so a hex
// with two or three faces on the surface near a crease (flat after mapping back) becomes interior
// and the new layer has one face on the surface. Where a push inverts a hex, the push of that
// hex's vertices is halved (up to 6 times, then dropped).
#pragma once

#include "HexMesh.h"

namespace polycube
{

struct HexPaddingResult
{
  int boundaryVertices = 0; ///< vertices duplicated
  int addedHexes = 0;       ///< one per boundary quad
  int reducedPushes = 0;    ///< vertices whose push was reduced to avoid inversion
};

class HexPadding
{
public:
  /// Push distance as a fraction of the mean incident hex edge length (default 0.3).
  void SetThickness(double thickness) { this->thickness = thickness; }
  double GetThickness() const { return this->thickness; }

  /// Adds the layer in place. Returns false (mesh unchanged) when the mesh has no boundary.
  bool Pad(HexMesh& mesh, HexPaddingResult* result = nullptr) const;

private:
  double thickness = 0.3;
};

} // namespace polycube
