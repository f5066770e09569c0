// MeshValidator: checks that a triangle surface is a closed, orientable 2-manifold with finite,
// non-degenerate geometry that bounds one solid -- connected, or an outer shell with cavities:
// shells nested inside it, none inside another -- and fixes what can be fixed without changing
// the shape (inconsistent or inward orientation; cavities' shells face into the cavity). Every
// defect is reported with its count.
#pragma once

#include "TriangleMesh.h"

#include <string>
#include <vector>

namespace polycube
{

struct ValidationReport
{
  int numberOfPoints = 0;
  int numberOfTriangles = 0;
  /// Set by callers that convert from richer formats (quads, polygons, lines, strips).
  int nonTriangleCells = 0;
  int invalidIndices = 0;        // triangle corners referring to no point
  int nonFinitePoints = 0;       // used points with a NaN or infinite coordinate
  int unusedPoints = 0;          // points no triangle uses (a warning, not an error)
  int degenerateTriangles = 0;   // repeated vertex or (near) zero area relative to its edges
  int duplicateTriangles = 0;    // the same three vertices more than once
  int boundaryEdges = 0;         // edges of one triangle: the surface is open
  int coincidentPoints = 0;      // used points at exactly the position of another used point
  int nonManifoldEdges = 0;      // edges of three or more triangles
  int nonManifoldVertices = 0;   // pinched vertices: their triangles form several fans
  int components = 0;            // connected components (shells)
  int cavities = 0;              // inner shells of a solid with cavities (components - 1)
  int inconsistentEdges = 0;     // manifold edges whose triangles disagree on orientation
  bool nonOrientable = false;
  bool reorientedConsistently = false; // inconsistent orientation was repaired
  bool flippedInward = false;          // the whole surface was inward and was flipped
  int eulerCharacteristic = 0;
  int genus = -1; // valid only when the surface passed

  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  bool IsValid() const { return this->errors.empty(); }
  /// All errors joined by "; " (empty when valid).
  std::string ErrorSummary() const;
};

class MeshValidator
{
public:
  /// A triangle is degenerate when twice its area is below this fraction of its longest edge
  /// squared (scale-free, so meshes near 1e-12 and 1e12 are judged alike).
  double DegeneracyTolerance = 1e-12;

  /// Checks the mesh without modifying it (adjacency is built on a copy if missing).
  ValidationReport Check(const TriangleMesh& mesh) const;

  /// Checks the mesh and, if it is otherwise valid, makes its orientation consistent and
  /// outward, reporting what it changed as warnings. Builds the adjacency.
  ValidationReport CheckAndOrient(TriangleMesh& mesh) const;

private:
  ValidationReport Run(TriangleMesh& mesh, bool repair) const;
};

} // namespace polycube
