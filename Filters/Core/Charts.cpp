#include "Charts.h"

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

} // namespace polycube
