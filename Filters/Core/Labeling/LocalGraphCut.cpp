#include "LocalGraphCut.h"
#include "MaxFlowErrors.h"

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

// One call of Solve: the band, its constraints and the call's compactness scale, and the energy
// and the expansion moves written against them. Band triangle i is band[i]; its current label is
// scratch.current[i], the labels outside the band are read from `labels`.
class LocalGraphCut::BandSolver
{
public:
  BandSolver(const LocalGraphCut& cut, const std::vector<int>& labels, const std::vector<int>& band,
    const std::vector<unsigned char>& forbidden, double compactnessScale, Scratch& scratch)
    : cut(cut), mesh(*cut.mesh), labels(labels), band(band), forbidden(forbidden), compactnessScale(compactnessScale),
      scratch(scratch), n(static_cast<int>(band.size()))
  {
  }

  /// Data cost of label l on band triangle i, with the forbidden-label charge.
  double UnaryCost(int i, int l) const
  {
    if (!IsValidLabel(l))
    {
      return forbiddenCost;
    }
    double c = this->cut.data[this->band[i]][l];
    if (!this->forbidden.empty() && (this->forbidden[i] >> l) & 1u)
    {
      c += forbiddenCost;
    }
    return c;
  }

  /// Energy of the band labeled `local` (indexed like the band).
  double Energy(const std::vector<int>& local) const
  {
    double e = 0.0;
    for (int i = 0; i < this->n; ++i)
    {
      const int t = this->band[i];
      e += this->UnaryCost(i, local[i]);
      for (int k = 0; k < 3; ++k)
      {
        const int nb = this->mesh.TriangleNeighbor(t, k);
        if (nb < 0)
        {
          continue;
        }
        const int j = this->scratch.localIndex[nb];
        if (j < 0 || j > i)
        {
          const int neighbourLabel = j < 0 ? this->labels[nb] : local[j];
          e += this->compactnessScale * this->cut.weight[t][k] * this->cut.Pair(local[i], neighbourLabel);
        }
      }
    }
    return e;
  }

  /// One alpha-expansion move from scratch.current into scratch.candidate; returns whether any
  /// label changed. Node in the SINK segment = switch to alpha.
  bool ExpansionMove(int alpha)
  {
    FlowGraph& graph = *this->scratch.graph;
    graph.reset();
    graph.add_node(this->n);
    for (int i = 0; i < this->n; ++i)
    {
      this->AddTriangleTerms(graph, i, alpha);
    }
    graph.maxflow();
    this->scratch.candidate = this->scratch.current;
    bool changed = false;
    for (int i = 0; i < this->n; ++i)
    {
      if (this->scratch.current[i] != alpha && graph.what_segment(i) == FlowGraph::SINK)
      {
        this->scratch.candidate[i] = alpha;
        changed = true;
      }
    }
    return changed;
  }

private:
  // The unary terms of band triangle i (its edges to fixed triangles included) and its edges to
  // later band triangles (each inner edge once).
  void AddTriangleTerms(FlowGraph& graph, int i, int alpha) const
  {
    const int t = this->band[i];
    const int li = this->scratch.current[i];
    double keep = this->UnaryCost(i, li);
    double change = this->UnaryCost(i, alpha);
    for (int k = 0; k < 3; ++k)
    {
      const int nb = this->mesh.TriangleNeighbor(t, k);
      if (nb < 0)
      {
        continue;
      }
      const double w = this->compactnessScale * this->cut.weight[t][k];
      const int j = this->scratch.localIndex[nb];
      if (j < 0)
      {
        keep += w * this->cut.Pair(li, this->labels[nb]);
        change += w * this->cut.Pair(alpha, this->labels[nb]);
        continue;
      }
      if (j < i)
      {
        continue;
      }
      const int lj = this->scratch.current[j];
      // E(keep,keep)=A, E(keep,switch)=B, E(switch,keep)=C, E(switch,switch)=0.
      const double B = w * this->cut.Pair(li, alpha);
      const double C = w * this->cut.Pair(alpha, lj);
      const double A = std::min(w * this->cut.Pair(li, lj), B + C); // truncation keeps it submodular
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

  const LocalGraphCut& cut;
  const TriangleMesh& mesh;
  const std::vector<int>& labels;
  const std::vector<int>& band;
  const std::vector<unsigned char>& forbidden;
  const double compactnessScale;
  Scratch& scratch;
  const int n;
};

int LocalGraphCut::Solve(std::vector<int>& labels, const std::vector<int>& band, unsigned labelMask,
  const std::vector<unsigned char>& forbidden, double compactnessScale, Scratch& scratch) const
{
  const int n = static_cast<int>(band.size());
  if (n == 0)
  {
    return 0;
  }
  this->PrepareScratch(n, scratch);
  scratch.current.resize(n);
  for (int i = 0; i < n; ++i)
  {
    scratch.localIndex[band[i]] = i;
    scratch.current[i] = labels[band[i]];
  }
  BandSolver solver(*this, labels, band, forbidden, compactnessScale, scratch);
  double energy = solver.Energy(scratch.current);
  for (int sweep = 0; sweep < this->options.maximumSweeps; ++sweep)
  {
    bool improved = false;
    for (int alpha = 0; alpha < NumberOfLabels; ++alpha)
    {
      if (!((labelMask >> alpha) & 1u) || !solver.ExpansionMove(alpha))
      {
        continue;
      }
      const double e = solver.Energy(scratch.candidate);
      // Guard against round-off: accept only strict decreases.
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

void LocalGraphCut::PrepareScratch(int bandSize, Scratch& scratch) const
{
  const int nt = this->mesh->NumberOfTriangles();
  if (static_cast<int>(scratch.localIndex.size()) != nt)
  {
    scratch.localIndex.assign(nt, -1);
  }
  // A band has at most 3 inner edges per triangle; grow by doubling so that calls of growing
  // size do not reallocate every time.
  if (!scratch.graph || scratch.nodeCapacity < bandSize || scratch.edgeCapacity < 3 * bandSize)
  {
    scratch.nodeCapacity = std::max(bandSize, 2 * scratch.nodeCapacity);
    scratch.edgeCapacity = 3 * scratch.nodeCapacity;
    scratch.graph = std::make_unique<FlowGraph>(scratch.nodeCapacity, scratch.edgeCapacity, ThrowMaxFlowError);
  }
}

} // namespace polycube
