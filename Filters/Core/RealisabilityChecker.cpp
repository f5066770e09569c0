#include "RealisabilityChecker.h"

#include "Labels.h"

#include <numeric>

namespace polycube
{

int RealisabilityChecker::Find(std::vector<int>& parent, int v) const
{
  while (parent[v] != v)
  {
    parent[v] = parent[parent[v]]; // path halving
    v = parent[v];
  }
  return v;
}

const RealisabilityReport& RealisabilityChecker::Evaluate(const TriangleMesh& mesh, const std::vector<int>& input)
{
  RealisabilityReport& r = this->report;
  const int nt = mesh.NumberOfTriangles();
  const int nv = mesh.NumberOfPoints();
  r.missingLabels = r.oppositeEdges = r.chartsMissingAxis = r.flattenedTriangles = r.invalidLabels = 0;
  r.oppositeEdgeIds.clear();
  r.chartsMissingAxisIds.clear();
  r.flattenedTriangleIds.clear();
  r.flattenedTriangleAxis.clear();

  // Out-of-range or missing labels become -1 and take part in no rule.
  const std::vector<int>* labelsPtr = &input;
  bool clean = static_cast<int>(input.size()) == nt;
  for (int t = 0; clean && t < nt; ++t)
  {
    clean = IsValidLabel(input[t]);
  }
  if (!clean)
  {
    this->labelBuffer.assign(nt, -1);
    for (int t = 0; t < nt && t < static_cast<int>(input.size()); ++t)
    {
      this->labelBuffer[t] = IsValidLabel(input[t]) ? input[t] : -1;
    }
    labelsPtr = &this->labelBuffer;
  }
  const std::vector<int>& labels = *labelsPtr;

  bool present[NumberOfLabels] = { false, false, false, false, false, false };
  for (int t = 0; t < nt; ++t)
  {
    if (labels[t] < 0)
    {
      ++r.invalidLabels;
    }
    else
    {
      present[labels[t]] = true;
    }
  }
  for (bool p : present)
  {
    r.missingLabels += p ? 0 : 1;
  }

  ComputeCharts(mesh, labels, r.charts);
  const int nc = r.charts.NumberOfCharts();
  // Bit a of chartAxes[c]: chart c borders a chart of axis a.
  this->chartAxes.assign(nc, 0);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (mesh.EdgeValence(e) != 2)
    {
      continue;
    }
    const int s = mesh.EdgeTriangle(e, 0);
    const int t = mesh.EdgeTriangle(e, 1);
    const int ls = labels[s];
    const int lt = labels[t];
    if (ls == lt || ls < 0 || lt < 0)
    {
      continue;
    }
    if (lt == OppositeLabel(ls))
    {
      ++r.oppositeEdges;
      r.oppositeEdgeIds.push_back(e);
    }
    this->chartAxes[r.charts.triangleChart[s]] |= static_cast<unsigned char>(1u << LabelAxis(lt));
    this->chartAxes[r.charts.triangleChart[t]] |= static_cast<unsigned char>(1u << LabelAxis(ls));
  }
  for (int c = 0; c < nc; ++c)
  {
    const int l = r.charts.chartLabel[c];
    if (l < 0)
    {
      continue;
    }
    const int axis = LabelAxis(l);
    const unsigned need = (1u << ((axis + 1) % 3)) | (1u << ((axis + 2) % 3));
    if ((this->chartAxes[c] & need) != need)
    {
      ++r.chartsMissingAxis;
      r.chartsMissingAxisIds.push_back(c);
    }
  }

  // Plane sets per axis: the vertices of all triangles of that axis, merged along triangles.
  for (int d = 0; d < 3; ++d)
  {
    std::vector<int>& parent = this->planeParent[d];
    parent.resize(nv);
    std::iota(parent.begin(), parent.end(), 0);
  }
  for (int t = 0; t < nt; ++t)
  {
    if (labels[t] < 0)
    {
      continue;
    }
    std::vector<int>& parent = this->planeParent[LabelAxis(labels[t])];
    const Triangle& tri = mesh.Tri(t);
    const int r0 = this->Find(parent, tri[0]);
    const int r1 = this->Find(parent, tri[1]);
    const int r2 = this->Find(parent, tri[2]);
    parent[r1] = r0;
    parent[this->Find(parent, r2)] = r0;
  }
  // A vertex belongs to a plane set of axis d only if some triangle of axis d uses it; a
  // singleton root of an unused vertex never equals the roots of two other vertices, so the
  // three-way root comparison needs no "used" flag.
  for (int t = 0; t < nt; ++t)
  {
    if (labels[t] < 0)
    {
      continue;
    }
    const Triangle& tri = mesh.Tri(t);
    const int own = LabelAxis(labels[t]);
    for (int d = 0; d < 3; ++d)
    {
      if (d == own)
      {
        continue;
      }
      std::vector<int>& parent = this->planeParent[d];
      const int r0 = this->Find(parent, tri[0]);
      if (r0 == this->Find(parent, tri[1]) && r0 == this->Find(parent, tri[2]))
      {
        ++r.flattenedTriangles;
        r.flattenedTriangleIds.push_back(t);
        r.flattenedTriangleAxis.push_back(d);
        break;
      }
    }
  }
  return r;
}

} // namespace polycube
