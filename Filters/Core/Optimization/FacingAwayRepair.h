// FacingAwayRepair: relabels clusters of triangles whose label faces away from their normal.
//
// A triangle with n . d < 0 (d its label direction) has to be turned over by the map. The I-GA's
// fidelity term weighs it linearly, so a cluster of such triangles survives when removing it
// costs compactness, and the hexes over it may come out inverted. Each cluster of at least
// `minimumClusterSize` edge-connected facing-away triangles is relabeled to the label closest to
// most of its normals, grown by up to `maximumRings` rings of triangles of the same labels as
// their grown neighbours; the first candidate that is valid (the theorem, enhanced or traditional),
// realisable and adds no turning polycube edge is kept, else the cluster stays.
#pragma once

#include "TriangleMesh.h"

#include <vector>

namespace polycube
{

struct FacingAwayRepairResult
{
  int clusters = 0;         ///< clusters of at least the minimum size
  int repaired = 0;         ///< clusters relabeled
  int changedTriangles = 0; ///< triangles whose label changed
  int facingAwayBefore = 0, facingAwayAfter = 0; ///< triangles with n . d < 0
};

class FacingAwayRepair
{
public:
  /// Candidates must be valid by the theorem (true, default) or by the traditional criterion.
  void SetEnhancedValidity(bool on) { this->enhancedValidity = on; }
  bool GetEnhancedValidity() const { return this->enhancedValidity; }
  /// Smallest cluster considered (default 5 triangles).
  void SetMinimumClusterSize(int n) { this->minimumClusterSize = n; }
  int GetMinimumClusterSize() const { return this->minimumClusterSize; }
  /// Rings the relabeled region may grow by (default 6).
  void SetMaximumRings(int n) { this->maximumRings = n; }
  int GetMaximumRings() const { return this->maximumRings; }

  /// Repairs `labels` in place (mesh adjacency built; the labeling should be valid and
  /// realisable: a repair never makes it otherwise). Returns the number of clusters relabeled.
  int Repair(const TriangleMesh& mesh, std::vector<int>& labels, FacingAwayRepairResult* result = nullptr) const;

private:
  bool enhancedValidity = true;
  int minimumClusterSize = 5;
  int maximumRings = 6;
};

} // namespace polycube
