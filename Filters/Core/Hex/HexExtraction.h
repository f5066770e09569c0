// HexExtraction: all-hex mesh from a polycube map and its quantisation.
//
// The integer polycube is f(P), P the polycube domain (the tets under their polycube positions)
// and f the per-axis monotone piecewise-linear remap of QuantizedPolycube. Every unit cell of the
// integer grid whose centre c has f^-1(c) inside P becomes a hex (the boundary of P lies on chart
// planes, which f maps onto integers, so the cells tile f(P) exactly). Its corners are shared
// integer grid points (a dense index of grid coordinates, so the mesh is conforming); each
// corner q is mapped back by locating f^-1(q) in P (a uniform grid of tets) and interpolating
// the tet's original positions with the barycentric coordinates. Corners on the boundary lie on
// chart planes exactly: they are located with a tolerance and their barycentrics clamped to
// [0,1], so they land on the boundary faces, which are the input triangles.
// f^-1 is evaluated, not applied to the tet vertices: the composition of an injective map with
// a strictly monotone per-axis map is injective, while remapping only the vertices of tets that
// straddle a plane break is a different, possibly inverted, piecewise-linear map.
#pragma once

#include "HexLayerCollapse.h"
#include "HexMesh.h"
#include "PolycubeQuantization.h"
#include "TetMesh.h"

#include <array>
#include <string>
#include <vector>

namespace polycube
{

struct PolycubeMapResult;

struct HexExtractionResult
{
  /// False when some hex corner could not be located in the polycube domain.
  bool ok = false;
  /// Why ok is false, or a summary.
  std::string message;
  /// The hexes (points in the original space, polycubePoints the integer grid coordinates).
  HexMesh mesh;
  /// Number of integer grid cells tested.
  long long gridCells = 0;
  /// Corners located only with the relaxed tolerance (1e-3) or not at all.
  int relaxedCorners = 0, unlocatedCorners = 0;
  /// Padding layer: hexes added (one per boundary quad), 0 when none; set by HexMeshBuilder, which
  /// adds the layer (HexPadding) after the smoothing.
  int paddingHexes = 0;
  /// Thin layers removed after the extraction (HexLayerCollapse).
  HexLayerCollapseResult layers;
  double seconds = 0.0;
};

class HexExtraction
{
public:
  /// Barycentric tolerance for locating corners (they lie on tet faces on the boundary).
  void SetLocateTolerance(double tolerance) { this->locateTolerance = tolerance; }
  double GetLocateTolerance() const { return this->locateTolerance; }

  /// Extracts the hexes. `mesh` holds the original positions and the tets; `polycubePoints`
  /// (one per mesh point) is the polycube map; `quantized` must be ok. Returns out.ok.
  bool Extract(const TetMesh& mesh, const std::vector<Eigen::Vector3d>& polycubePoints,
    const QuantizedPolycube& quantized, HexExtractionResult& out) const;

  /// Same on a PolycubeDeformation result (its refined mesh and points).
  bool Extract(const PolycubeMapResult& map, const QuantizedPolycube& quantized, HexExtractionResult& out) const;

  /// Remove the sheets of hexes between chart planes closer than half a cell (HexLayerCollapse;
  /// default off).
  void SetCollapseThinLayers(bool collapse) { this->collapseThinLayers = collapse; }
  bool GetCollapseThinLayers() const { return this->collapseThinLayers; }

private:
  double locateTolerance = 1e-7;
  bool collapseThinLayers = false;
};

} // namespace polycube
