// PolycubeQuantization: integer plane values for a polycube map (the integer polycube).
//
// Per axis d, the distinct chart plane values p_0 < ... < p_{n-1} (values closer than
// 1e-9 x the polycube bbox diagonal are one plane) get integers k_0 < ... < k_{n-1}.
//
// Constraints. A chart perpendicular to d' that touches planes a < b of axis d needs k_a + 1 <= k_b
// or it degenerates. Keeping every pair of consecutive distinct planes at least 1 apart
// (k_{i+1} >= k_i + 1, a chain, the longest-path solution of which is k_i = i) implies all of
// these chart constraints, and it is what keeps the per-axis remap f_d (piecewise linear
// through (p_i, k_i)) strictly monotone, hence invertible: HexExtraction evaluates the exact
// continuous composition f^-1 at integer points instead of remapping tet vertices (remapping only
// the vertices of a tet that straddles a plane break is not the continuous map and can invert
// the tet). Merging planes that no chart separates would collapse a slab of the volume and make
// f^-1 multi-valued; that finer quantisation (Protais et al. 2022) is not done here.
//
// Rounding and repair. Targets are the scaled plane offsets y_i = s (p_i - p_0). The repair is
// the least-squares fit of k_i - i to y_i - i under monotonicity (pool-adjacent-violators),
// rounded: rounding keeps a non-decreasing sequence non-decreasing, so k stays strictly
// increasing, and the sizes stay as close to the continuous ones as the chain allows.
//
// Scale rule. The scale s in polycube units comes from one of (first set wins):
//  - SetScale(h): h hexes per unit length of the original model;
//  - SetTargetHexSize(a): hexes of edge a in original units (h = 1/a);
//  - SetTargetHexCount(N) (default 3000): h = cbrt(N / V_original).
// The polycube is scaled relative to the model by lambda = cbrt(V_polycube / V_original), so
// s = h / lambda and the hex count is about h^3 V_original.
//
// Keep-extents mode (SetKeepExtents(true)) fixes k_{n-1} - k_0 = max(1, round(s (p_{n-1} - p_0)))
// per axis (the box, and so the hex budget, stays). If an axis has more planes than that extent
// has integers, the quantisation fails and names the charts that cannot be realised (the charts
// thinner than half a hex along that axis, or those on the two closest planes) and the smallest
// scale that realises them.
#pragma once

#include "Charts.h"
#include "TriangleMesh.h"

#include <array>
#include <string>
#include <vector>

namespace polycube
{

struct PolycubeMapResult;

struct QuantizedPolycube
{
  /// False when some chart cannot be realised (keep-extents mode) or the input is bad.
  bool ok = false;
  /// Why ok is false, or a summary.
  std::string message;
  /// Scale in polycube units (hexes per polycube unit length before rounding).
  double polycubeScale = 0.0;
  /// Scale in hexes per original unit length.
  double scale = 0.0;
  /// Per axis: the distinct plane values, increasing.
  std::array<std::vector<double>, 3> planes;
  /// Per axis: the integer of each plane, strictly increasing.
  std::array<std::vector<int>, 3> integers;
  /// Plane index (into planes[axis of the chart's label]) of every chart.
  std::vector<int> chartPlaneIndex;
  /// Per axis d: for every chart not perpendicular to d, the indices (into planes[d]) of the
  /// lowest and highest plane it touches; its integers must stay at least one apart.
  std::array<std::vector<std::array<int, 2>>, 3> chartSpans;
  /// Charts that cannot be realised (keep-extents mode failures).
  std::vector<int> unrealisableCharts;
  /// Smallest scale (hexes per original unit) that realises every chart, when ok is false.
  double suggestedScale = 0.0;
  /// Max over planes of |k_i - s (p_i - p_0) - k_0| (how far the repair moved a plane).
  double maxShift = 0.0;

  /// Integer-space coordinate of a polycube coordinate along `axis` (piecewise linear, monotone;
  /// linear beyond the end planes with the slope of the end interval).
  double ToInteger(int axis, double value) const;
  /// Inverse of ToInteger. Exact at the integers: FromInteger(d, k_i) == p_i.
  double FromInteger(int axis, double value) const;
  /// Number of integer cells between the end planes of every axis.
  std::array<int, 3> Extents() const;
};

class PolycubeQuantization
{
public:
  /// Hexes per unit length of the original model (> 0; overrides size and count).
  void SetScale(double hexesPerUnit) { this->scale = hexesPerUnit; }
  double GetScale() const { return this->scale; }
  /// Hex edge length in original units (> 0; used when no scale is set).
  void SetTargetHexSize(double size) { this->targetHexSize = size; }
  double GetTargetHexSize() const { return this->targetHexSize; }
  /// Approximate hex count (used when neither scale nor size is set).
  void SetTargetHexCount(int count) { this->targetHexCount = count; }
  int GetTargetHexCount() const { return this->targetHexCount; }
  /// Keep the rounded box extents per axis and fail when the planes do not fit (see above).
  void SetKeepExtents(bool keep) { this->keepExtents = keep; }
  bool GetKeepExtents() const { return this->keepExtents; }

  /// Quantises the charts of `surface` (its adjacency built) under the polycube positions
  /// `polycubePoints` (indexed like the surface points; more entries are ignored). Every chart
  /// must be exactly planar there. Returns out.ok.
  bool Quantize(const TriangleMesh& surface, const ChartSet& charts, const std::vector<Vec3>& polycubePoints,
    QuantizedPolycube& out) const;

  /// Same on the result of PolycubeDeformation::Map (its charts and points) for that surface.
  bool Quantize(const TriangleMesh& surface, const PolycubeMapResult& map, QuantizedPolycube& out) const;

private:
  double scale = 0.0;
  double targetHexSize = 0.0;
  int targetHexCount = 3000;
  bool keepExtents = false;
};

} // namespace polycube
