// The deformation stage's entry point: a labeled closed surface in, a tetrahedral polycube map
// out, with the stage's acceptance rules inside -- the labeling must be valid by the theorem
// (unless told otherwise), triangles the map would flatten are relabeled or split first, and a
// map whose only defects are a few inverted tets and flipped boundary triangles is passed on,
// flagged, because the hex stage's smoothing can still make a valid mesh from it.
//
// The VTK filter (vtkPolycubeDeformation), the pipeline, the benchmarks and the end-to-end tests
// all call RunDeformation.
#pragma once

#include "PolycubeDeformation.h"
#include "TriangleMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

struct DeformationOptions
{
  // Tetrahedralisation (TetGen).
  /// Radius-edge quality bound q.
  double qualityRatio = 1.5;
  /// Maximum tet volume; 0 uses a regular tet whose edge is the mean surface edge length times
  /// edgeLengthFactor.
  double maximumTetVolume = 0.0;
  /// Scales the automatic tet size (when maximumTetVolume is 0): interior tets this many mean
  /// surface edges long keep real models at tens of thousands of tets.
  double edgeLengthFactor = 2.5;
  /// Lower bound of the automatic tet size as a fraction of the bounding-box diagonal (0: none):
  /// a finely triangulated surface keeps a coarse interior, so the tet count grows like the
  /// triangle count instead of its 3/2 power.
  double minimumEdgeFraction = 0.02;

  // The map.
  /// As-rigid-as-possible iterations at most.
  int maximumArapIterations = 50;
  /// Outer iterations of the foldover-free refinement at most.
  int maximumUntangleIterations = 40;
  /// Weight of the volume term of the refinement energy, 0..1.
  double volumeWeight = 0.5;
  /// Weight of the in-plane term that keeps boundary triangles from folding inside their chart
  /// plane, 0..1.
  double boundaryWeight = 0.5;
  /// Start the refinement's quasi-Newton steps from the inverse of the mesh Laplacian instead of
  /// the identity (fewer iterations to a better-converged map).
  bool preconditionedRefinement = true;
  /// Worker threads (per-tet loops; with 2 or more, one per axis for the solves).
  int numberOfThreads = 2;

  // Acceptance.
  /// A map whose only defects are inverted tets and flipped boundary triangles, at most this
  /// fraction of the tets, is passed on with mapValid = false; more fails. 0 accepts only
  /// injective maps.
  double maximumDefectFraction = 0.001;
  /// Refuse labelings that fail the validity theorem. Off lets the map try anyway; it then fails
  /// where charts collapse.
  bool requireValidLabeling = true;
};

struct DeformationResult
{
  /// False when the stage failed; `message` says why, in the model's terms.
  bool ok = false;
  bool aborted = false;
  std::string message;
  /// What the stage repaired or accepted on the way (a user should read them).
  std::vector<std::string> warnings;

  /// The surface and labels the map was built on: the input's, with the triangles the map would
  /// flatten relabeled or split (then finer than the input).
  TriangleMesh surface;
  std::vector<int> labels;
  /// Points 0..surface.NumberOfPoints()-1 of map.mesh are the surface's vertices.
  PolycubeMapResult map;
  TetrahedralizeAndMapRecord record;
  /// The map inverts no tet and flips no boundary triangle (false for a map passed on within
  /// maximumDefectFraction).
  bool mapValid = false;
  int relabeledTriangles = 0;
  int insertedSurfacePoints = 0;
};

/// Tetrahedralises the closed, outward, labeled surface and maps it to its polycube. `progress`
/// (may be empty) gets values in [0,1]; returning false aborts.
DeformationResult RunDeformation(const TriangleMesh& surface, const std::vector<int>& labels,
  const DeformationOptions& options, const std::function<bool(double)>& progress = {});

} // namespace polycube
