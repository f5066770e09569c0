#include "Charts.h"

#include "Labels.h"

#include <algorithm>
#include <deque>
#include <utility>

namespace polycube
{

ChartSet ComputeCharts(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  ChartSet charts;
  ComputeCharts(mesh, labels, charts);
  return charts;
}

void ComputeCharts(const TriangleMesh& mesh, const std::vector<int>& labels, ChartSet& charts)
{
  const int nt = mesh.NumberOfTriangles();
  charts.triangleChart.assign(nt, -1);
  charts.chartLabel.clear();
  charts.chartSize.clear();
  std::vector<int> stack;
  for (int seed = 0; seed < nt; ++seed)
  {
    if (charts.triangleChart[seed] >= 0)
    {
      continue;
    }
    const int chart = charts.NumberOfCharts();
    const int label = labels[seed];
    charts.chartLabel.push_back(label);
    int size = 0;
    charts.triangleChart[seed] = chart;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      ++size;
      for (int n : mesh.TriangleNeighbors(t))
      {
        if (n >= 0 && charts.triangleChart[n] < 0 && labels[n] == label)
        {
          charts.triangleChart[n] = chart;
          stack.push_back(n);
        }
      }
    }
    charts.chartSize.push_back(size);
  }
}

std::vector<ChartBoundaryChain> TraceChartBoundaryChains(const TriangleMesh& surface, const ChartSet& charts)
{
  const int nv = surface.NumberOfPoints();
  const int ne = surface.NumberOfEdges();
  std::vector<char> isBoundary(ne, 0);
  std::vector<int> boundaryDegree(nv, 0);
  for (int e = 0; e < ne; ++e)
  {
    if (surface.EdgeValence(e) == 2 &&
      charts.triangleChart[surface.EdgeTriangle(e, 0)] != charts.triangleChart[surface.EdgeTriangle(e, 1)])
    {
      isBoundary[e] = 1;
      for (int v : surface.EdgeVertices(e))
      {
        ++boundaryDegree[v];
      }
    }
  }
  std::vector<int> offsets(nv + 1, 0);
  for (int v = 0; v < nv; ++v)
  {
    offsets[v + 1] = offsets[v] + boundaryDegree[v];
  }
  std::vector<int> incident(offsets[nv]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (int e = 0; e < ne; ++e)
  {
    if (isBoundary[e])
    {
      for (int v : surface.EdgeVertices(e))
      {
        incident[fill[v]++] = e;
      }
    }
  }
  // A chain passes through a vertex with exactly two boundary edges between the same charts.
  auto chartPair = [&](int e) {
    int a = charts.triangleChart[surface.EdgeTriangle(e, 0)];
    int b = charts.triangleChart[surface.EdgeTriangle(e, 1)];
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  auto passThrough = [&](int v, int e) {
    if (boundaryDegree[v] != 2)
    {
      return -1;
    }
    const int other = incident[offsets[v]] == e ? incident[offsets[v] + 1] : incident[offsets[v]];
    return chartPair(other) == chartPair(e) ? other : -1;
  };
  std::vector<char> visited(ne, 0);
  std::vector<ChartBoundaryChain> chains;
  for (int e0 = 0; e0 < ne; ++e0)
  {
    if (!isBoundary[e0] || visited[e0])
    {
      continue;
    }
    visited[e0] = 1;
    // Walk both ways from e0; `forward` ends at the far end of the chain from EdgeVertices[1].
    std::deque<int> ordered = { surface.EdgeVertices(e0)[0], surface.EdgeVertices(e0)[1] };
    bool closed = false;
    for (int side = 0; side < 2 && !closed; ++side)
    {
      int e = e0;
      int v = side == 0 ? ordered.back() : ordered.front();
      while (true)
      {
        const int next = passThrough(v, e);
        if (next < 0)
        {
          break;
        }
        if (visited[next])
        {
          closed = true;
          break;
        }
        visited[next] = 1;
        const auto& ends = surface.EdgeVertices(next);
        v = ends[0] == v ? ends[1] : ends[0];
        e = next;
        if (side == 0)
        {
          ordered.push_back(v);
        }
        else
        {
          ordered.push_front(v);
        }
      }
    }
    if (closed || ordered.size() < 3)
    {
      continue;
    }
    const auto pair = chartPair(e0);
    const int labelA = charts.chartLabel[pair.first];
    const int labelB = charts.chartLabel[pair.second];
    ChartBoundaryChain chain;
    chain.chartA = pair.first;
    chain.chartB = pair.second;
    chain.axis = IsValidLabel(labelA) && IsValidLabel(labelB) && LabelAxis(labelA) != LabelAxis(labelB)
      ? 3 - LabelAxis(labelA) - LabelAxis(labelB)
      : -1;
    chain.vertices.assign(ordered.begin(), ordered.end());
    chain.arcFraction.assign(chain.vertices.size(), 0.0);
    for (size_t i = 1; i < chain.vertices.size(); ++i)
    {
      chain.arcFraction[i] = chain.arcFraction[i - 1] +
        (surface.Point(chain.vertices[i]) - surface.Point(chain.vertices[i - 1])).norm();
    }
    const double total = chain.arcFraction.back();
    if (!(total > 0.0))
    {
      continue;
    }
    for (double& s : chain.arcFraction)
    {
      s /= total;
    }
    chains.push_back(std::move(chain));
  }
  return chains;
}


} // namespace polycube
