#include "LocalGraphCut.h"

#include "LabelingEnergy.h"
#include "Labels.h"

#include <maxflow/graph.h>

#include <cmath>
#include <utility>

namespace polycube
{

using FlowGraph = maxflow::Graph<double, double, double>;

LocalGraphCut::Scratch::Scratch() = default;
LocalGraphCut::Scratch::~Scratch() = default;

LocalGraphCut::LocalGraphCut(const TriangleMesh& mesh, const Options& options) : mesh(&mesh), options(options)
{
  LabelingWeights weights;
  weights.fidelity = options.fidelity;
  weights.compactness = options.compactness;
  LabelingEnergy energy(mesh, weights);
  this->data = std::move(energy.data);
  const int nt = mesh.NumberOfTriangles();
  this->weight.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->weight[t][k] = mesh.TriangleNeighbor(t, k) < 0 ? 0.0 : energy.edgeWeight[mesh.TriangleEdge(t, k)];
    }
  }
}

double LocalGraphCut::Pair(int a, int b) const
{
  if (a == b)
  {
    return 0.0;
  }
  return (IsValidLabel(a) && b == OppositeLabel(a)) ? this->options.oppositePenalty : 1.0;
}

double LocalGraphCut::BandEnergy(const std::vector<int>& labels, const std::vector<int>& band,
  const std::vector<unsigned char>& forbidden, double compactnessScale, Scratch& scratch) const
{
  const int nt = this->mesh->NumberOfTriangles();
  if (static_cast<int>(scratch.localIndex.size()) != nt)
  {
    scratch.localIndex.assign(nt, -1);
  }
  const int n = static_cast<int>(band.size());
  for (int i = 0; i < n; ++i)
  {
    scratch.localIndex[band[i]] = i;
  }
  double energy = 0.0;
  for (int i = 0; i < n; ++i)
  {
    const int t = band[i];
    const int l = labels[t];
    if (!IsValidLabel(l))
    {
      energy += forbiddenCost;
      continue;
    }
    energy += this->data[t][l];
    if (!forbidden.empty() && (forbidden[i] >> l) & 1u)
    {
      energy += forbiddenCost;
    }
    for (int k = 0; k < 3; ++k)
    {
      const int nb = this->mesh->TriangleNeighbor(t, k);
      if (nb >= 0 && scratch.localIndex[nb] < i)
      {
        energy += compactnessScale * this->weight[t][k] * this->Pair(l, labels[nb]);
      }
    }
  }
  for (int t : band)
  {
    scratch.localIndex[t] = -1;
  }
  return energy;
}

int LocalGraphCut::Solve(std::vector<int>& labels, const std::vector<int>& band, unsigned labelMask,
  const std::vector<unsigned char>& forbidden, double compactnessScale, Scratch& scratch) const
{
  const int nt = this->mesh->NumberOfTriangles();
  const int n = static_cast<int>(band.size());
  if (n == 0)
  {
    return 0;
  }
  if (static_cast<int>(scratch.localIndex.size()) != nt)
  {
    scratch.localIndex.assign(nt, -1);
  }
  if (!scratch.graph || scratch.nodeCapacity < n || scratch.edgeCapacity < 3 * n)
  {
    scratch.nodeCapacity = std::max(n, 2 * scratch.nodeCapacity);
    scratch.edgeCapacity = 3 * scratch.nodeCapacity;
    scratch.graph = std::make_unique<FlowGraph>(scratch.nodeCapacity, scratch.edgeCapacity);
  }
  FlowGraph& graph = *scratch.graph;
  scratch.current.resize(n);
  for (int i = 0; i < n; ++i)
  {
    scratch.localIndex[band[i]] = i;
    scratch.current[i] = labels[band[i]];
  }
  auto unaryCost = [&](int i, int l) {
    if (!IsValidLabel(l))
    {
      return forbiddenCost;
    }
    double c = this->data[band[i]][l];
    if (!forbidden.empty() && (forbidden[i] >> l) & 1u)
    {
      c += forbiddenCost;
    }
    return c;
  };
  // Energy of the band for the labels in scratch.current (the outside read from `labels`).
  auto energyOf = [&](const std::vector<int>& local) {
    double e = 0.0;
    for (int i = 0; i < n; ++i)
    {
      const int t = band[i];
      e += unaryCost(i, local[i]);
      for (int k = 0; k < 3; ++k)
      {
        const int nb = this->mesh->TriangleNeighbor(t, k);
        if (nb < 0)
        {
          continue;
        }
        const int j = scratch.localIndex[nb];
        if (j < 0 || j > i)
        {
          e += compactnessScale * this->weight[t][k] * this->Pair(local[i], j < 0 ? labels[nb] : local[j]);
        }
      }
    }
    return e;
  };
  double energy = energyOf(scratch.current);
  for (int sweep = 0; sweep < this->options.maximumSweeps; ++sweep)
  {
    bool improved = false;
    for (int alpha = 0; alpha < NumberOfLabels; ++alpha)
    {
      if (!((labelMask >> alpha) & 1u))
      {
        continue;
      }
      graph.reset();
      graph.add_node(n);
      for (int i = 0; i < n; ++i)
      {
        const int t = band[i];
        const int li = scratch.current[i];
        double keep = unaryCost(i, li);
        double change = unaryCost(i, alpha);
        for (int k = 0; k < 3; ++k)
        {
          const int nb = this->mesh->TriangleNeighbor(t, k);
          if (nb < 0)
          {
            continue;
          }
          const double w = compactnessScale * this->weight[t][k];
          const int j = scratch.localIndex[nb];
          if (j < 0)
          {
            keep += w * this->Pair(li, labels[nb]);
            change += w * this->Pair(alpha, labels[nb]);
            continue;
          }
          if (j < i)
          {
            continue; // each inner edge once
          }
          const int lj = scratch.current[j];
          // E(keep,keep)=A, E(keep,switch)=B, E(switch,keep)=C, E(switch,switch)=0.
          const double B = w * this->Pair(li, alpha);
          const double C = w * this->Pair(alpha, lj);
          const double A = std::min(w * this->Pair(li, lj), B + C); // truncation keeps it submodular
          // E = A + (C - A) x_i - C x_j + (B + C - A)(1 - x_i) x_j.
          if (C - A > 0)
          {
            change += C - A;
          }
          else
          {
            keep += A - C;
          }
          graph.add_tweights(j, 0, C);
          if (B + C - A > 0)
          {
            graph.add_edge(i, j, B + C - A, 0);
          }
        }
        // Cost of SINK (switch) on the source link, cost of SOURCE (keep) on the sink link.
        graph.add_tweights(i, change, keep);
      }
      graph.maxflow();
      scratch.candidate = scratch.current;
      bool changed = false;
      for (int i = 0; i < n; ++i)
      {
        if (scratch.current[i] != alpha && graph.what_segment(i) == FlowGraph::SINK)
        {
          scratch.candidate[i] = alpha;
          changed = true;
        }
      }
      if (!changed)
      {
        continue;
      }
      const double e = energyOf(scratch.candidate);
      if (e < energy - 1e-9 * (1.0 + std::abs(energy)))
      {
        energy = e;
        scratch.current.swap(scratch.candidate);
        improved = true;
      }
    }
    if (!improved)
    {
      break;
    }
  }
  int changedCount = 0;
  for (int i = 0; i < n; ++i)
  {
    const int t = band[i];
    changedCount += labels[t] != scratch.current[i];
    labels[t] = scratch.current[i];
    scratch.localIndex[t] = -1;
  }
  return changedCount;
}

} // namespace polycube
