#include "TurningBoundaryRepair.h"

#include "Charts.h"
#include "RealisabilityChecker.h"
#include "ValidityChecker.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace polycube
{

int TurningBoundaryRepair::Repair(const TriangleMesh& mesh, std::vector<int>& labels, TurningBoundaryRepairResult* result) const
{
  TurningBoundaryRepairResult info;
  RealisabilityChecker realisability;
  realisability.SetReportTurningBoundaries(true);
  ValidityChecker validity;
  const std::vector<int> original = labels;
  const double meanEdge = mesh.MeanEdgeLength();
  RealisabilityReport current = realisability.Evaluate(mesh, labels);
  info.turningBefore = info.turningAfter = current.turningBoundaries;
  info.retreatSumBefore = info.retreatSumAfter = current.retreatSum;
  for (int round = 0; round < this->maximumRepairs && info.turningAfter > 0; ++round)
  {
    if (round > 0)
    {
      current = realisability.Evaluate(mesh, labels);
    }
    const ChartSet& charts = current.charts;
    const std::vector<ChartBoundaryChain> chains = TraceChartBoundaryChains(mesh, charts);
    // Best candidate: (turning boundaries, retreat sum, changed triangles), where every edge
    // retreating by at most one mean edge length counts as a retreat sum of 0: the smallest
    // relabeling that makes the edges run one way to within the mesh resolution (a larger one
    // flattens more of the surface into the grown chart).
    std::tuple<int, double, int> best(current.turningBoundaries, current.retreatSum, 0);
    std::vector<int> bestLabels;
    for (int k = 0; k < current.turningBoundaries; ++k)
    {
      const std::array<int, 2> pair = current.turningCharts[k];
      for (const ChartBoundaryChain& chain : chains)
      {
        if (chain.chartA != std::min(pair[0], pair[1]) || chain.chartB != std::max(pair[0], pair[1]))
        {
          continue;
        }
        const auto at = std::find(chain.vertices.begin(), chain.vertices.end(), current.turningVertexIds[k]);
        if (at == chain.vertices.end())
        {
          continue;
        }
        const int turning = static_cast<int>(at - chain.vertices.begin());
        const int last = static_cast<int>(chain.vertices.size()) - 1;
        for (int end = 0; end < 2; ++end)
        {
          std::set<int> cornerLabels;
          const int corner = end == 0 ? chain.vertices.front() : chain.vertices.back();
          for (const int* t = mesh.VertexTrianglesBegin(corner); t != mesh.VertexTrianglesEnd(corner); ++t)
          {
            const int c = charts.triangleChart[*t];
            if (c != chain.chartA && c != chain.chartB)
            {
              cornerLabels.insert(charts.chartLabel[c]);
            }
          }
          for (int label : cornerLabels)
          {
            for (int extra = 0; extra <= this->maximumExtra; ++extra)
            {
              const int from = end == 0 ? 0 : std::max(0, turning - extra);
              const int to = end == 0 ? std::min(last, turning + extra) : last;
              std::vector<char> inStrip(mesh.NumberOfPoints(), 0);
              std::vector<int> ring;
              for (int i = from; i <= to; ++i)
              {
                inStrip[chain.vertices[i]] = 1;
                ring.push_back(chain.vertices[i]);
              }
              std::vector<int> trial = labels;
              for (int rings = 1; rings <= this->maximumRings; ++rings)
              {
                // Widen by one ring: every triangle at the current vertices joins the strip.
                std::vector<int> next;
                for (int v : ring)
                {
                  for (const int* t = mesh.VertexTrianglesBegin(v); t != mesh.VertexTrianglesEnd(v); ++t)
                  {
                    trial[*t] = label;
                    for (int w : mesh.Tri(*t))
                    {
                      if (!inStrip[w])
                      {
                        inStrip[w] = 1;
                        next.push_back(w);
                      }
                    }
                  }
                }
                ring = std::move(next);
                ++info.candidatesTried;
                const ValidityReport& v = validity.Evaluate(mesh, trial);
                if (!(this->enhancedValidity ? v.enhancedValid : v.traditionalValid))
                {
                  continue;
                }
                const RealisabilityReport& r = realisability.Evaluate(mesh, trial);
                if (!r.IsRealisable() || r.turningBoundaries >= current.turningBoundaries)
                {
                  continue;
                }
                int changed = 0;
                for (size_t t = 0; t < trial.size(); ++t)
                {
                  changed += trial[t] != labels[t];
                }
                const double retreat = r.maximumRetreat <= meanEdge ? 0.0 : r.retreatSum;
                const std::tuple<int, double, int> score(r.turningBoundaries, retreat, changed);
                if (bestLabels.empty() || score < best)
                {
                  best = score;
                  bestLabels = trial;
                }
              }
            }
          }
        }
      }
    }
    if (bestLabels.empty())
    {
      break;
    }
    labels = std::move(bestLabels);
    ++info.repairs;
    info.turningAfter = std::get<0>(best);
    info.retreatSumAfter = std::get<1>(best);
  }
  for (size_t t = 0; t < labels.size(); ++t)
  {
    info.changedTriangles += labels[t] != original[t];
  }
  if (result)
  {
    *result = info;
  }
  return info.repairs;
}

} // namespace polycube
