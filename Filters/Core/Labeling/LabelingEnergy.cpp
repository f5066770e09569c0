#include "LabelingEnergy.h"

namespace polycube
{

LabelingEnergy::LabelingEnergy(const TriangleMesh& mesh, const LabelingWeights& weights)
{
  const int nt = mesh.NumberOfTriangles();
  this->data.resize(nt);
  std::vector<Vec3> normals(nt);
  double meanArea = 0;
  for (int t = 0; t < nt; ++t)
  {
    normals[t] = mesh.TriangleNormal(t);
    meanArea += mesh.TriangleArea(t);
  }
  meanArea = nt > 0 ? meanArea / nt : 1.0;
  for (int t = 0; t < nt; ++t)
  {
    const double areaWeight = weights.weightByArea && meanArea > 0 ? mesh.TriangleArea(t) / meanArea : 1.0;
    for (int l = 0; l < NumberOfLabels; ++l)
    {
      this->data[t][l] = DataCost(LabelSign(l) * normals[t][LabelAxis(l)], weights.fidelity, areaWeight);
    }
  }
  const double meanLength = weights.weightByEdgeLength ? mesh.MeanEdgeLength() : 1.0;
  this->edgeWeight.assign(mesh.NumberOfEdges(), 0.0);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (mesh.EdgeValence(e) != 2)
    {
      continue;
    }
    const int s = mesh.EdgeTriangle(e, 0);
    const int t = mesh.EdgeTriangle(e, 1);
    double w = SmoothnessWeight(normals[s].dot(normals[t]), weights.compactness);
    if (weights.weightByEdgeLength && meanLength > 0)
    {
      w *= mesh.EdgeLength(e) / meanLength;
    }
    this->edgeWeight[e] = w;
  }
}

} // namespace polycube
