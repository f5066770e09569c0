#include "SurfacePolycubeMap.h"

#include "Labels.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

double SurfacePolycubeMap::SingularValueDistortion(double s1, double s2)
{
  return (s1 / s2 + s2 / s1 - 2.0) + (s1 * s2 + 1.0 / (s1 * s2) - 2.0);
}

int SurfacePolycubeMap::Find(int v)
{
  while (this->parent[v] != v)
  {
    this->parent[v] = this->parent[this->parent[v]];
    v = this->parent[v];
  }
  return v;
}

void SurfacePolycubeMap::OrderVertices(const TriangleMesh& mesh)
{
  const int nv = mesh.NumberOfPoints();
  if (this->orderedMesh == &mesh && this->orderedPoints == nv && this->orderedTriangles == mesh.NumberOfTriangles())
  {
    return;
  }
  std::vector<Eigen::Triplet<double>> pattern;
  pattern.reserve(2 * mesh.NumberOfEdges() + nv);
  for (int v = 0; v < nv; ++v)
  {
    pattern.emplace_back(v, v, 1.0);
  }
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const auto& ev = mesh.EdgeVertices(e);
    pattern.emplace_back(ev[0], ev[1], 1.0);
    pattern.emplace_back(ev[1], ev[0], 1.0);
  }
  Eigen::SparseMatrix<double> graph(nv, nv);
  graph.setFromTriplets(pattern.begin(), pattern.end());
  // AMDOrdering gives the permutation whose k-th index is the vertex eliminated k-th.
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(graph, order);
  this->vertexOrder.assign(order.indices().data(), order.indices().data() + nv);
  this->orderedMesh = &mesh;
  this->orderedPoints = nv;
  this->orderedTriangles = mesh.NumberOfTriangles();
}

bool SurfacePolycubeMap::SolveAxis(const TriangleMesh& mesh, const std::vector<int>& labels, int axis)
{
  const int nv = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  this->parent.resize(nv);
  for (int v = 0; v < nv; ++v)
  {
    this->parent[v] = v;
  }
  for (int t = 0; t < nt; ++t)
  {
    if (LabelAxis(labels[t]) != axis)
    {
      continue;
    }
    const Triangle& tri = mesh.Tri(t);
    const int a = this->Find(tri[0]);
    for (int k = 1; k < 3; ++k)
    {
      const int b = this->Find(tri[k]);
      if (a != b)
      {
        this->parent[b] = a;
      }
    }
  }
  // Variables: one per set, single vertices in the mesh's elimination order, then the merged
  // sets (the chart planes, each coupled to its whole rim, best eliminated last); the set of
  // vertex 0 is the anchor (-1), eliminated from the system.
  this->setSize.assign(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    ++this->setSize[this->Find(v)];
  }
  this->variable.assign(nv, -2);
  const int anchorRoot = this->Find(0);
  this->variable[anchorRoot] = -1;
  int count = 0;
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int v : this->vertexOrder)
    {
      const int root = this->Find(v);
      if (this->variable[root] == -2 && (this->setSize[root] > 1) == (pass == 1))
      {
        this->variable[root] = count++;
      }
    }
  }
  const double anchorValue = mesh.Point(0)[axis];
  if (count > 0)
  {
    this->triplets.clear();
    this->rhs.setZero(count);
    for (int e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      const auto& ev = mesh.EdgeVertices(e);
      const int i = this->variable[this->Find(ev[0])];
      const int j = this->variable[this->Find(ev[1])];
      if (i == j)
      {
        continue; // both ends on one plane: the edge's d-component is 0 whatever the unknowns
      }
      const double delta = mesh.Point(ev[0])[axis] - mesh.Point(ev[1])[axis];
      // (x_i - x_j - delta)^2, with x = anchorValue for the anchor.
      if (i >= 0)
      {
        this->triplets.emplace_back(i, i, 1.0);
        this->rhs[i] += delta + (j < 0 ? anchorValue : 0.0);
      }
      if (j >= 0)
      {
        this->triplets.emplace_back(j, j, 1.0);
        this->rhs[j] += -delta + (i < 0 ? anchorValue : 0.0);
      }
      if (i >= 0 && j >= 0)
      {
        this->triplets.emplace_back(i, j, -1.0);
        this->triplets.emplace_back(j, i, -1.0);
      }
    }
    this->matrix.resize(count, count);
    this->matrix.setFromTriplets(this->triplets.begin(), this->triplets.end());
    this->solver.compute(this->matrix);
    if (this->solver.info() != Eigen::Success)
    {
      return false;
    }
    this->solution = this->solver.solve(this->rhs);
  }
  for (int v = 0; v < nv; ++v)
  {
    const int i = this->variable[this->Find(v)];
    this->positions[v][axis] = i < 0 ? anchorValue : this->solution[i];
  }
  return true;
}

bool SurfacePolycubeMap::Compute(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  const int nt = mesh.NumberOfTriangles();
  if (static_cast<int>(labels.size()) != nt || mesh.NumberOfPoints() == 0)
  {
    return false;
  }
  for (int l : labels)
  {
    if (!IsValidLabel(l))
    {
      return false;
    }
  }
  this->positions.assign(mesh.NumberOfPoints(), Vec3::Zero());
  this->OrderVertices(mesh);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!this->SolveAxis(mesh, labels, axis))
    {
      return false;
    }
  }
  this->triangleDistortion.assign(nt, 0.0);
  this->numberOfFlipped = 0;
  double weighted = 0.0;
  double totalArea = 0.0;
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = mesh.Tri(t);
    const Vec3& p0 = mesh.Point(tri[0]);
    const Vec3 e1 = mesh.Point(tri[1]) - p0;
    const Vec3 e2 = mesh.Point(tri[2]) - p0;
    const double area = 0.5 * e1.cross(e2).norm();
    const double len1 = e1.norm();
    double d = this->distortionCap;
    if (area > 0 && len1 > 0)
    {
      // Original triangle in its own frame: (len1, 0), (e2.u, e2.w); det E = 2 area > 0.
      const Vec3 u = e1 / len1;
      const double ex = e2.dot(u);
      const double ey = 2.0 * area / len1;
      // Mapped triangle in the chart plane, frame (a+1, a+2) right-handed around +d_a.
      const int axis = LabelAxis(labels[t]);
      int c0 = (axis + 1) % 3;
      int c1 = (axis + 2) % 3;
      if (LabelSign(labels[t]) < 0)
      {
        std::swap(c0, c1);
      }
      const Vec3& q0 = this->positions[tri[0]];
      const Vec3 f1 = this->positions[tri[1]] - q0;
      const Vec3 f2 = this->positions[tri[2]] - q0;
      // J = F E^-1 with E = [[len1, ex], [0, ey]].
      const double f1x = f1[c0], f1y = f1[c1], f2x = f2[c0], f2y = f2[c1];
      const double j00 = f1x / len1, j10 = f1y / len1;
      const double j01 = (f2x - j00 * ex) / ey, j11 = (f2y - j10 * ex) / ey;
      const double det = j00 * j11 - j01 * j10;
      if (det > 0)
      {
        // Singular values of a 2x2 matrix from its Frobenius norm and determinant.
        const double frob2 = j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11;
        const double disc = std::sqrt(std::max(0.0, frob2 * frob2 - 4.0 * det * det));
        const double s1 = std::sqrt(0.5 * (frob2 + disc));
        const double s2 = det / s1;
        d = std::min(this->distortionCap, SingularValueDistortion(s1, s2));
      }
      else
      {
        ++this->numberOfFlipped;
      }
    }
    this->triangleDistortion[t] = d;
    weighted += area * d;
    totalArea += area;
  }
  this->distortion = totalArea > 0 ? weighted / totalArea : 0.0;
  return true;
}

} // namespace polycube
