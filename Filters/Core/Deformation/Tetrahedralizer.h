// Tetrahedralizer: quality tetrahedral mesh of a closed triangle surface with TetGen 1.5.
//
// Runs TetGen with "pzq<ratio>a<volume>YQ": Y forbids Steiner points on the surface, so the
// boundary of the result is exactly the input triangulation and labels transfer 1:1. TetGen in
// library mode reports fatal errors by throwing an int (1 out of memory, 2 internal error,
// 3 self-intersection, 4 tiny feature, 5 close facets, 10 input error) and those are caught,
// but Debian's libtet 1.5 then frees its pools twice and crashes while unwinding. So a first
// "pdzQ" pass (detect intersecting facets only; it returns normally) rejects self-intersecting
// surfaces before the real run; it is skipped when SurfaceIsCertainlySimple (a fast
// conservative screen) clears the surface, since it costs more than the run itself on large
// surfaces. Other fatal TetGen errors (internal errors, out of memory,
// tiny features) still reach that double free; they cannot be intercepted from a library.
#pragma once

#include "TetMesh.h"
#include "TriangleMesh.h"

#include <string>

namespace polycube
{

class Tetrahedralizer
{
public:
  /// Radius-edge ratio bound (TetGen q); TetGen needs > ~1.1 to terminate reliably.
  void SetQualityRatio(double ratio) { this->qualityRatio = ratio; }
  double GetQualityRatio() const { return this->qualityRatio; }

  /// Maximum tet volume (TetGen a). 0: the volume of a regular tet whose edge is the mean
  /// surface edge length times EdgeLengthFactor.
  void SetMaxVolume(double volume) { this->maxVolume = volume; }
  double GetMaxVolume() const { return this->maxVolume; }

  /// Scales the automatic target edge length (only when MaxVolume is 0).
  void SetEdgeLengthFactor(double factor) { this->edgeLengthFactor = factor; }
  double GetEdgeLengthFactor() const { return this->edgeLengthFactor; }

  /// Lower bound of the automatic target edge length as a fraction of the bounding-box diagonal
  /// (only when MaxVolume is 0; 0, the default, switches it off). On a finely triangulated
  /// surface the interior then keeps its size and the tet count grows like the surface's
  /// triangle count, not like its cube (TetGen grades from the surface inward).
  void SetMinimumEdgeFraction(double fraction) { this->minimumEdgeFraction = fraction; }
  double GetMinimumEdgeFraction() const { return this->minimumEdgeFraction; }

  /// Tetrahedralises a closed, outward-oriented, manifold surface. Returns false with a
  /// message (GetMessage) on bad input or TetGen failure; `out` is then cleared.
  bool Tetrahedralize(const TriangleMesh& surface, TetMesh& out);

  /// Why the last call failed (empty after a success).
  const std::string& GetMessage() const { return this->message; }
  /// The TetGen switches of the last call.
  const std::string& GetSwitches() const { return this->switches; }

private:
  bool Fail(TetMesh& out, const std::string& why);
  /// TetGen's switches for `surface`: "pzq<ratio>a<volume>YQ" with the volume bound of the
  /// settings.
  std::string MakeSwitches(const TriangleMesh& surface) const;

  double qualityRatio = 1.5;
  double maxVolume = 0.0;
  double edgeLengthFactor = 1.0;
  double minimumEdgeFraction = 0.0;
  std::string message;
  std::string switches;
};

} // namespace polycube
