#include "InitialLabeling.h"
#include "MaxFlowErrors.h"

#include "LabelingEnergy.h"
#include "Labels.h"

#include <maxflow/graph.h>

#include <cmath>
#include <utility>

namespace polycube
{
namespace
{

using FlowGraph = maxflow::Graph<double, double, double>;

// The energy terms in the layout the expansion moves read: data costs per triangle, the
// manifold edges with their weights in one list.
struct EnergyTerms
{
  std::vector<std::array<double, NumberOfLabels>> data;
  std::vector<std::array<int, 2>> edgeTriangles; // manifold edges only
  std::vector<double> edgeWeight;
};

EnergyTerms BuildTerms(const TriangleMesh& mesh, const LabelingOptions& options)
{
  LabelingEnergy energy(mesh, options.Weights());
  EnergyTerms terms;
  terms.data = std::move(energy.data);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (mesh.EdgeValence(e) == 2)
    {
      terms.edgeTriangles.push_back({ mesh.EdgeTriangle(e, 0), mesh.EdgeTriangle(e, 1) });
      terms.edgeWeight.push_back(energy.edgeWeight[e]);
    }
  }
  return terms;
}

void Evaluate(const EnergyTerms& terms, const std::vector<int>& labels, double& data, double& smooth)
{
  data = 0;
  smooth = 0;
  for (size_t t = 0; t < terms.data.size(); ++t)
  {
    data += terms.data[t][labels[t]];
  }
  for (size_t e = 0; e < terms.edgeWeight.size(); ++e)
  {
    if (labels[terms.edgeTriangles[e][0]] != labels[terms.edgeTriangles[e][1]])
    {
      smooth += terms.edgeWeight[e];
    }
  }
}

// One alpha-expansion move: every triangle keeps its label or switches to alpha, whichever the
// minimum cut prefers. Node in the SINK segment = switch to alpha.
bool ExpandLabel(const EnergyTerms& terms, int alpha, std::vector<int>& labels, FlowGraph& graph)
{
  const int nt = static_cast<int>(labels.size());
  graph.reset();
  graph.add_node(nt);
  for (int t = 0; t < nt; ++t)
  {
    // Cost of SINK (switch) goes on the source link, cost of SOURCE (keep) on the sink link.
    graph.add_tweights(t, terms.data[t][alpha], terms.data[t][labels[t]]);
  }
  for (size_t e = 0; e < terms.edgeWeight.size(); ++e)
  {
    const int i = terms.edgeTriangles[e][0];
    const int j = terms.edgeTriangles[e][1];
    const double w = terms.edgeWeight[e];
    const int li = labels[i];
    const int lj = labels[j];
    // E(keep,keep)=A, E(keep,switch)=B, E(switch,keep)=C, E(switch,switch)=D=0.
    const double A = li != lj ? w : 0.0;
    const double B = li != alpha ? w : 0.0;
    const double C = alpha != lj ? w : 0.0;
    // E = A + (C - A) x_i + (D - C) x_j + (B + C - A - D)(1 - x_i) x_j; the last is >= 0 (metric).
    const double pairwise = B + C - A;
    if (C - A > 0)
    {
      graph.add_tweights(i, C - A, 0);
    }
    else
    {
      graph.add_tweights(i, 0, A - C);
    }
    // (D - C) x_j = -C x_j <= 0: cost C on keeping j.
    graph.add_tweights(j, 0, C);
    if (pairwise > 0)
    {
      graph.add_edge(i, j, pairwise, 0);
    }
  }
  graph.maxflow();
  bool changed = false;
  for (int t = 0; t < nt; ++t)
  {
    if (labels[t] != alpha && graph.what_segment(t) == FlowGraph::SINK)
    {
      labels[t] = alpha;
      changed = true;
    }
  }
  return changed;
}

} // namespace

LabelingResult InitialLabeling::Compute(const TriangleMesh& mesh, const LabelingOptions& options)
{
  const int nt = mesh.NumberOfTriangles();
  LabelingResult result;
  result.labels.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    const Vec3 n = mesh.TriangleNormal(t);
    result.labels[t] = ClosestLabel(n);
  }
  const EnergyTerms terms = BuildTerms(mesh, options);
  if (options.method == LabelingOptions::Method::GraphCut && nt > 0)
  {
    FlowGraph graph(nt, static_cast<int>(terms.edgeWeight.size()), ThrowMaxFlowError);
    double data = 0, smooth = 0;
    Evaluate(terms, result.labels, data, smooth);
    double energy = data + smooth;
    for (int sweep = 0; sweep < options.maximumSweeps; ++sweep)
    {
      bool improved = false;
      for (int alpha = 0; alpha < NumberOfLabels; ++alpha)
      {
        std::vector<int> candidate = result.labels;
        ++result.expansionMoves;
        if (!ExpandLabel(terms, alpha, candidate, graph))
        {
          continue;
        }
        Evaluate(terms, candidate, data, smooth);
        // Guard against round-off: accept only strict decreases.
        if (data + smooth < energy - 1e-9 * (1.0 + std::abs(energy)))
        {
          energy = data + smooth;
          result.labels.swap(candidate);
          improved = true;
        }
      }
      ++result.sweeps;
      if (!improved)
      {
        break;
      }
    }
  }
  Evaluate(terms, result.labels, result.dataEnergy, result.smoothnessEnergy);
  return result;
}

void InitialLabeling::EvaluateEnergy(const TriangleMesh& mesh, const LabelingOptions& options,
  const std::vector<int>& labels, double& dataEnergy, double& smoothnessEnergy)
{
  Evaluate(BuildTerms(mesh, options), labels, dataEnergy, smoothnessEnergy);
}

bool InitialLabeling::ExpansionMove(const TriangleMesh& mesh, const LabelingOptions& options,
  int alpha, std::vector<int>& labels)
{
  const EnergyTerms terms = BuildTerms(mesh, options);
  FlowGraph graph(mesh.NumberOfTriangles(), static_cast<int>(terms.edgeWeight.size()), ThrowMaxFlowError);
  return ExpandLabel(terms, alpha, labels, graph);
}

} // namespace polycube
