// TurningBoundaryRepair: relabels the surface next to a polycube edge that turns back.
//
// A polycube edge (chart-boundary chain between two corners) is a straight segment along its
// axis in the polycube; when the chain on the surface runs backwards along that axis for more than
// RealisabilityChecker's threshold (a hairpin), the tets between the hairpin and the corner have
// to be turned inside out by any map. The repair grows a chart at the corner end of the edge
// along the hairpin: for each end of the chain and each chart at that corner other than the
// edge's own two, the chain vertices from the corner to `extra` vertices past the turning point,
// widened by `rings` triangle rings, are relabeled to that chart's label. Among the candidates
// that are valid (the theorem, enhanced or traditional) and realisable and have fewer turning
// boundaries, the one with the smallest sum of retreats over all polycube edges wins (then the
// fewest changed triangles): a cheap stand-in for the inverted tets of each candidate's map,
// which it orders alike.
#pragma once

#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct TurningBoundaryRepairResult
{
  int turningBefore = 0, turningAfter = 0;
  int repairs = 0;          ///< accepted relabelings
  int changedTriangles = 0; ///< triangles whose label changed
  int candidatesTried = 0;
  double retreatSumBefore = 0.0, retreatSumAfter = 0.0;
};

class TurningBoundaryRepair
{
public:
  /// Candidates must be valid by the theorem (true, default) or by the traditional criterion.
  void SetEnhancedValidity(bool on) { this->enhancedValidity = on; }
  bool GetEnhancedValidity() const { return this->enhancedValidity; }
  /// Largest strip: chain vertices past the turning point and rings around the strip.
  void SetMaximumExtra(int n) { this->maximumExtra = n; }
  void SetMaximumRings(int n) { this->maximumRings = n; }
  /// Turning boundaries repaired at most (one per round).
  void SetMaximumRepairs(int n) { this->maximumRepairs = n; }

  /// Repairs `labels` in place (mesh adjacency built; the labeling should be valid and
  /// realisable: a repair never makes it otherwise). Returns the number of repairs.
  int Repair(const TriangleMesh& mesh, std::vector<int>& labels, TurningBoundaryRepairResult* result = nullptr) const;

private:
  bool enhancedValidity = true;
  int maximumExtra = 16;
  int maximumRings = 4;
  int maximumRepairs = 4;
};

} // namespace polycube
