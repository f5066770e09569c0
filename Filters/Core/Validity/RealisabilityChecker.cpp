#include "RealisabilityChecker.h"

#include "Labels.h"
#include "UnionFind.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace polycube
{

const RealisabilityReport& RealisabilityChecker::Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  return this->Run(mesh, labels, nullptr);
}

const RealisabilityReport& RealisabilityChecker::Evaluate(
  const TriangleMesh& mesh, const std::vector<int>& labels, const ChartSet& charts)
{
  return this->Run(mesh, labels, &charts);
}

const RealisabilityReport& RealisabilityChecker::Run(
  const TriangleMesh& mesh, const std::vector<int>& input, const ChartSet* givenCharts)
{
  this->ClearReport();
  const std::vector<int>& labels = this->CleanLabels(mesh.NumberOfTriangles(), input);
  if (&labels != &input)
  {
    givenCharts = nullptr; // the caller's charts may group the invalid values differently
  }
  this->CountLabels(labels);
  if (givenCharts)
  {
    this->report.charts = *givenCharts;
  }
  else
  {
    ComputeCharts(mesh, labels, this->report.charts);
  }
  this->CheckChartNeighbours(mesh, labels);
  this->BuildPlaneSets(mesh, labels);
  this->FindFlattenedTriangles(mesh, labels);
  if (this->reportTurningBoundaries)
  {
    this->FindTurningBoundaries(mesh);
  }
  return this->report;
}

int RealisabilityChecker::CountFlattenedTriangles(const TriangleMesh& mesh, const std::vector<int>& input)
{
  this->ClearReport();
  const std::vector<int>& labels = this->CleanLabels(mesh.NumberOfTriangles(), input);
  ComputeCharts(mesh, labels, this->report.charts);
  this->BuildPlaneSets(mesh, labels);
  this->FindFlattenedTriangles(mesh, labels);
  return this->report.flattenedTriangles;
}

void RealisabilityChecker::ClearReport()
{
  RealisabilityReport& r = this->report;
  r.missingLabels = r.oppositeEdges = r.chartsMissingAxis = r.flattenedTriangles = r.invalidLabels = 0;
  r.turningBoundaries = 0;
  r.turningCharts.clear();
  r.turningVertexIds.clear();
  r.turningRetreat.clear();
  r.maximumRetreat = 0.0;
  r.retreatSum = 0.0;
  r.missingLabelIds.clear();
  r.oppositeEdgeIds.clear();
  r.chartsMissingAxisIds.clear();
  r.flattenedTriangleIds.clear();
  r.flattenedTriangleAxis.clear();
}

const std::vector<int>& RealisabilityChecker::CleanLabels(int numberOfTriangles, const std::vector<int>& input)
{
  bool clean = static_cast<int>(input.size()) == numberOfTriangles;
  for (int t = 0; clean && t < numberOfTriangles; ++t)
  {
    clean = IsValidLabel(input[t]);
  }
  if (clean)
  {
    return input;
  }
  // Out-of-range or missing labels become -1 and take part in no rule.
  this->labelBuffer.assign(numberOfTriangles, -1);
  for (int t = 0; t < numberOfTriangles && t < static_cast<int>(input.size()); ++t)
  {
    this->labelBuffer[t] = IsValidLabel(input[t]) ? input[t] : -1;
  }
  return this->labelBuffer;
}

void RealisabilityChecker::CountLabels(const std::vector<int>& labels)
{
  RealisabilityReport& r = this->report;
  bool present[NumberOfLabels] = { false, false, false, false, false, false };
  for (int label : labels)
  {
    if (label < 0)
    {
      ++r.invalidLabels;
    }
    else
    {
      present[label] = true;
    }
  }
  for (int label = 0; label < NumberOfLabels; ++label)
  {
    if (!present[label])
    {
      ++r.missingLabels;
      r.missingLabelIds.push_back(label);
    }
  }
}

void RealisabilityChecker::CheckChartNeighbours(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  RealisabilityReport& r = this->report;
  const std::vector<int>& chartOf = r.charts.triangleChart;
  const int nc = r.charts.NumberOfCharts();
  // Bit a of chartAxes[c]: chart c borders a chart of axis a.
  this->chartAxes.assign(nc, 0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int ls = labels[t];
    if (ls < 0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int n = mesh.TriangleNeighbor(t, k);
      if (n < t) // each edge once; -1 for non-manifold edges
      {
        continue;
      }
      const int lt = labels[n];
      if (lt == ls || lt < 0)
      {
        continue;
      }
      if (lt == OppositeLabel(ls))
      {
        ++r.oppositeEdges;
        r.oppositeEdgeIds.push_back(mesh.TriangleEdge(t, k));
      }
      this->chartAxes[chartOf[t]] |= static_cast<unsigned char>(1u << LabelAxis(lt));
      this->chartAxes[chartOf[n]] |= static_cast<unsigned char>(1u << LabelAxis(ls));
    }
  }
  std::sort(r.oppositeEdgeIds.begin(), r.oppositeEdgeIds.end());
  for (int c = 0; c < nc; ++c)
  {
    const int l = r.charts.chartLabel[c];
    if (!IsValidLabel(l))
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
}

void RealisabilityChecker::BuildPlaneSets(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  // Charts of one axis sharing a vertex are merged (their vertices get one coordinate along the
  // axis); a vertex's set per axis is that of any chart of the axis on it.
  const std::vector<int>& chartOf = this->report.charts.triangleChart;
  this->chartParent.resize(this->report.charts.NumberOfCharts());
  std::iota(this->chartParent.begin(), this->chartParent.end(), 0);
  for (int d = 0; d < 3; ++d)
  {
    this->planeSets[d].assign(mesh.NumberOfPoints(), -1);
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (labels[t] < 0)
    {
      continue;
    }
    std::vector<int>& onVertex = this->planeSets[LabelAxis(labels[t])];
    const int c = chartOf[t];
    for (const int v : mesh.Tri(t))
    {
      if (onVertex[v] < 0)
      {
        onVertex[v] = c;
      }
      else if (onVertex[v] != c)
      {
        const int a = FindRoot(this->chartParent, onVertex[v]);
        const int b = FindRoot(this->chartParent, c);
        if (a != b)
        {
          this->chartParent[b] = a;
        }
      }
    }
  }
  for (int d = 0; d < 3; ++d)
  {
    for (int& c : this->planeSets[d])
    {
      c = c < 0 ? -1 : FindRoot(this->chartParent, c);
    }
  }
}

void RealisabilityChecker::FindFlattenedTriangles(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  RealisabilityReport& r = this->report;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (labels[t] < 0)
    {
      continue;
    }
    const Triangle& tri = mesh.Tri(t);
    const int own = LabelAxis(labels[t]);
    for (int d = 0; d < 3; ++d)
    {
      const std::vector<int>& set = this->planeSets[d];
      const int s0 = set[tri[0]];
      if (d != own && s0 >= 0 && s0 == set[tri[1]] && s0 == set[tri[2]])
      {
        ++r.flattenedTriangles;
        r.flattenedTriangleIds.push_back(t);
        r.flattenedTriangleAxis.push_back(d);
        break;
      }
    }
  }
}

void RealisabilityChecker::FindTurningBoundaries(const TriangleMesh& mesh)
{
  RealisabilityReport& r = this->report;
  const double allowedRetreat = std::max(2.0 * mesh.MeanEdgeLength(), 0.005 * mesh.BoundingBoxDiagonal());
  for (const ChartBoundaryChain& chain : TraceChartBoundaryChains(mesh, r.charts))
  {
    if (chain.axis < 0)
    {
      continue;
    }
    // The retreat is measured against the direction from the chain's first to its last vertex.
    const int d = chain.axis;
    const double sign = mesh.Point(chain.vertices.back())[d] >= mesh.Point(chain.vertices.front())[d] ? 1.0 : -1.0;
    double furthest = -std::numeric_limits<double>::infinity();
    double retreat = 0.0;
    int where = -1;
    for (int v : chain.vertices)
    {
      const double c = sign * mesh.Point(v)[d];
      furthest = std::max(furthest, c);
      if (furthest - c > retreat)
      {
        retreat = furthest - c;
        where = v;
      }
    }
    r.maximumRetreat = std::max(r.maximumRetreat, retreat);
    r.retreatSum += retreat;
    if (retreat > allowedRetreat)
    {
      ++r.turningBoundaries;
      r.turningCharts.push_back({ chain.chartA, chain.chartB });
      r.turningVertexIds.push_back(where);
      r.turningRetreat.push_back(retreat);
    }
  }
}

} // namespace polycube
