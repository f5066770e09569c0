// SurfacePolycubeMap: a fast surface polycube of a labeling, for the distortion term Ew of the
// I-GA fitness (a fast surface polycube, as in Evocube; Documentation/Method.md).
//
// Per axis d, the vertices of all triangles whose label has axis d must share one d-coordinate
// (they lie on one chart plane): they are merged with a disjoint set, and one unknown remains
// per merged set. The unknowns minimise sum_edges (x_i - x_j - (p_i - p_j)_d)^2 (each edge keeps
// its d-component as well as it can), one sparse SPD solve per axis on the normal equations
// with one vertex anchored to its original coordinate (the mesh is connected, so this fixes the
// translation). Every triangle then lies in its chart's plane; its 2x2 Jacobian between the
// original triangle (in a local frame) and the mapped one (in the plane's frame, oriented by
// the label) gives singular values s1 >= s2 and the distortion
//   (s1/s2 + s2/s1 - 2) + (s1 s2 + 1/(s1 s2) - 2),
// conformal plus area term, capped per triangle. A mapped triangle with det J <= 0 (flipped or
// collapsed onto a line) counts as flipped and gets the cap. Ew is the area-weighted mean.
#pragma once

#include "TriangleMesh.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

namespace polycube
{

class SurfacePolycubeMap
{
public:
  /// Distortion given to a flipped or degenerate triangle, and the cap of any triangle's
  /// distortion (keeps one sliver from dominating the mean).
  double distortionCap = 10.0;

  /// Maps the surface for the labeling (labels 0..5, one per triangle; the mesh must have its
  /// adjacency built and be connected). Returns false when a label is out of range or a solve
  /// fails; the results are then unspecified. Buffers are kept between calls.
  bool Compute(const TriangleMesh& mesh, const std::vector<int>& labels);

  /// Area-weighted mean triangle distortion of the last Compute() (0 for an exact polycube).
  double GetDistortion() const { return this->distortion; }
  /// Number of mapped triangles with det J <= 0.
  int GetNumberOfFlippedTriangles() const { return this->numberOfFlipped; }
  /// Mapped position of every vertex.
  const std::vector<Vec3>& GetPositions() const { return this->positions; }
  /// Distortion of every triangle (capped).
  const std::vector<double>& GetTriangleDistortion() const { return this->triangleDistortion; }

  /// Distortion of one 2x2 Jacobian with singular values s1, s2 (s1 s2 > 0), uncapped.
  static double SingularValueDistortion(double s1, double s2);

private:
  bool SolveAxis(const TriangleMesh& mesh, const std::vector<int>& labels, int axis);
  int Find(int v);
  void OrderVertices(const TriangleMesh& mesh);

  double distortion = 0.0;
  int numberOfFlipped = 0;
  std::vector<Vec3> positions;
  std::vector<double> triangleDistortion;

  // Buffers reused between calls.
  std::vector<int> parent;
  std::vector<int> variable;
  // A fill-reducing elimination order of the mesh's vertices, computed once per mesh: the
  // unknowns of every labeling are numbered by it (merged sets last), so no solve needs an
  // ordering of its own (which cost as much as the factorisation).
  std::vector<int> vertexOrder;
  const TriangleMesh* orderedMesh = nullptr;
  int orderedPoints = -1;
  int orderedTriangles = -1;
  std::vector<int> setSize;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> matrix;
  Eigen::VectorXd rhs;
  Eigen::VectorXd solution;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> solver;
};

} // namespace polycube
