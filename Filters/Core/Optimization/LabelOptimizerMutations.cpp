#include "LabelOptimizerEngine.h"
#include "LabelTransfer.h"

#include "Labels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace polycube
{
namespace optimizer
{

void Engine::MakeChild(Workspace& ws, std::uint64_t generation, int index, const std::vector<Individual>& population,
  Individual& child, int level) const
{
  Random random(this->options.seed, generation, static_cast<std::uint64_t>(index));
  const int size = static_cast<int>(population.size());
  const int parentIndex = SelectRank(random, size);
  const Individual& parent = population[parentIndex];
  child.labels = parent.labels;
  ws.changed.clear();
  if (size >= 2 && random.Uniform() < this->options.crossoverProbability)
  {
    int otherIndex = SelectRank(random, size);
    if (otherIndex == parentIndex)
    {
      otherIndex = (otherIndex + 1) % size;
    }
    this->Crossover(ws, random, child.labels, population[otherIndex].labels);
    child.operators = 1u << static_cast<int>(LabelOptimizer::Operator::Crossover);
  }
  else
  {
    const int mutations = 1 + random.Int(std::max(1, this->options.maximumMutations) + level);
    child.operators = 0;
    for (int m = 0; m < mutations; ++m)
    {
      child.operators |= 1u << static_cast<int>(this->Mutate(ws, random, parent, child.labels, level));
    }
  }
  child.parentValidityTerm = parent.fitness.validityTerm;
  this->CleanUp(ws, child.labels);
  // A few repair rounds, since a relabeled triangle can leave a neighbour flattened. Whether to
  // repair and to go on only needs the flattened-triangle count (children often use all three
  // rounds), so only the labels the rounds end with are evaluated in full: 19 % less time for
  // BenchLabelOptimizer than evaluating before and after the rounds.
  if (this->options.requireRealisable && ws.realisability.CountFlattenedTriangles(this->mesh, child.labels) > 0)
  {
    const int rounds = 3;
    for (int round = 0; round < rounds; ++round)
    {
      this->RepairFlattened(ws.realisability.GetReport(), child.labels);
      if (round + 1 == rounds || ws.realisability.CountFlattenedTriangles(this->mesh, child.labels) == 0)
      {
        break;
      }
    }
  }
  const std::vector<char>& changeable = this->options.changeableTriangles;
  if (static_cast<int>(changeable.size()) == this->nt && this->start)
  {
    for (int t = 0; t < this->nt; ++t)
    {
      if (!changeable[t]) child.labels[t] = (*this->start)[t];
    }
  }
  this->Evaluate(ws, child, false);
}

int Engine::SelectRank(Random& random, int size)
{
  const double u = random.Uniform();
  return std::min(size - 1, static_cast<int>(u * u * size));
}

LabelOptimizer::Operator Engine::Mutate(Workspace& ws, Random& random, const Individual& parent, std::vector<int>& labels,
  int level) const
{
  using Op = LabelOptimizer::Operator;
  const int groups = parent.NumberOfGroups();
  const int maxRadius = std::max(1, this->options.maximumMutationRadius) * (1 + level);
  // Reverting only pays once valid: before, it pulls back into the start's local minimum.
  if (this->start && parent.fitness.valid && random.Uniform() < this->options.revertProbability &&
    this->RevertTowardStart(ws, random, labels))
  {
    return Op::Revert;
  }
  // Drawn only when the move is on, so that the other moves' random streams stay as they were.
  if (this->options.cornerMergeProbability > 0 && parent.fitness.valid && parent.NumberOfMergeableEdges() > 0 &&
    random.Uniform() < this->options.cornerMergeProbability && this->MergeCorners(ws, random, parent, labels))
  {
    return Op::MergeCorners;
  }
  int vertex = -1;
  const Defect* defect = nullptr;
  const double u = random.Uniform();
  if (groups > 0 && u < 0.85)
  {
    const int g = random.Int(groups);
    const int begin = parent.groupStart[g];
    const int end = parent.groupStart[g + 1];
    defect = &parent.defects[begin + random.Int(end - begin)];
    vertex = defect->vertex;
  }
  else if (!parent.turningPoints.empty() && random.Uniform() < 0.5)
  {
    vertex = parent.turningPoints[random.Int(static_cast<int>(parent.turningPoints.size()))];
    // Straighten: relabel a small fan with one of the two labels there.
    int candidates[8];
    const int count = this->CandidateLabels(vertex, labels, candidates);
    this->RelabelRegion(ws, labels, vertex, candidates[random.Int(count)], random.Int(3), -0.2);
    return Op::Straighten;
  }
  else
  {
    vertex = this->RandomBoundaryVertex(random, labels);
  }
  // Charts named by a defect may be dissolved into their neighbours.
  if (defect && defect->triangle >= 0 && labels[defect->triangle] == parent.labels[defect->triangle])
  {
    const double pDissolve =
      defect->kind == DefectKind::ChartDeficit || defect->kind == DefectKind::MissingAxis ? 0.6 : 0.25;
    if (random.Uniform() < pDissolve && this->CollectChart(ws, labels, defect->triangle, this->nt / 20))
    {
      if (random.Uniform() < this->options.graphCutProbability)
      {
        this->CutDissolveChart(ws, labels, std::exp2(2.0 * random.Uniform() - 1.0));
        return Op::DissolveCut;
      }
      this->DissolveChart(ws, labels);
      return Op::DissolveFlood;
    }
  }
  int candidates[8];
  const int count = this->CandidateLabels(vertex, labels, candidates);
  int label = candidates[random.Int(count)];
  if (defect && defect->kind == DefectKind::ShapeDeparture)
  {
    // A part of the shape flattened into a plane that faces away from it: give it the
    // structure a polycube needs there (side charts of the four other labels, a cap), which no
    // single relabeling reaches; otherwise the label closest to the departing triangle's normal.
    if (random.Uniform() < 0.5)
    {
      this->CutOfferingEveryLabel(ws, random, labels, vertex, parent.labels[defect->triangle], maxRadius);
      return Op::EveryLabelCut;
    }
    label = ClosestLabel(this->geometry.normals[defect->triangle]);
  }
  else if (this->options.everyLabelCutProbability > 0 && defect &&
    (defect->kind == DefectKind::LoopCorner || defect->kind == DefectKind::LoopVertex) &&
    random.Uniform() < this->options.everyLabelCutProbability)
  {
    this->CutOfferingEveryLabel(ws, random, labels, vertex, parent.labels[defect->triangle], maxRadius);
    return Op::EveryLabelCut;
  }
  else if (defect && defect->triangle >= 0 && random.Uniform() < 0.3)
  {
    label = parent.labels[defect->triangle]; // grow the chart of the defect
  }
  if (random.Uniform() < this->options.graphCutProbability)
  {
    const int mode = random.Int(3);
    const int radius = 2 + random.Int(maxRadius + 2);
    this->CutAroundVertex(ws, labels, vertex, label, mode, radius, std::exp2(3.0 * random.Uniform() - 1.0));
    return defect ? Op::DefectCut : Op::BoundaryCut;
  }
  const double s = random.Uniform();
  const int radius = static_cast<int>(s * s * maxRadius) + (defect && defect->kind == DefectKind::ErrorVertex ? 0 : 1);
  static const double thresholds[] = { -0.5, 0.0, 0.3 };
  this->RelabelRegion(ws, labels, vertex, label, radius, thresholds[random.Int(3)]);
  return defect ? Op::DefectRelabel : Op::BoundaryRelabel;
}

bool Engine::RevertTowardStart(Workspace& ws, Random& random, std::vector<int>& labels) const
{
  const std::vector<int>& original = *this->start;
  const int offset = random.Int(this->nt);
  int seed = -1;
  for (int i = 0; i < this->nt && seed < 0; ++i)
  {
    const int t = (offset + i) % this->nt;
    seed = labels[t] != original[t] ? t : -1;
  }
  if (seed < 0)
  {
    return false;
  }
  ws.band.assign(1, seed);
  this->GrowBand(ws, random.Int(2 * std::max(1, this->options.maximumMutationRadius) + 1));
  for (int t : ws.band)
  {
    if (labels[t] != original[t])
    {
      labels[t] = original[t];
      ws.changed.push_back(t);
    }
  }
  return true;
}

int Engine::RandomBoundaryVertex(Random& random, const std::vector<int>& labels) const
{
  for (int attempt = 0; attempt < 200; ++attempt)
  {
    const int t = random.Int(this->nt);
    const int k = random.Int(3);
    const int n = this->mesh.TriangleNeighbor(t, k);
    if (n >= 0 && labels[n] != labels[t])
    {
      return this->mesh.Tri(t)[k];
    }
  }
  return this->mesh.Tri(random.Int(this->nt))[0];
}

int Engine::CandidateLabels(int v, const std::vector<int>& labels, int* out) const
{
  int count = 0;
  Vec3 mean = Vec3::Zero();
  auto add = [&](int l) {
    for (int i = 0; i < count; ++i)
    {
      if (out[i] == l)
      {
        return;
      }
    }
    out[count++] = l;
  };
  for (const int* it = this->mesh.VertexTrianglesBegin(v); it != this->mesh.VertexTrianglesEnd(v); ++it)
  {
    if (IsValidLabel(labels[*it]))
    {
      add(labels[*it]);
    }
    mean += this->geometry.areas[*it] * this->geometry.normals[*it];
  }
  if (mean.squaredNorm() > 0)
  {
    add(ClosestLabel(mean));
  }
  return count;
}

void Engine::RelabelRegion(Workspace& ws, std::vector<int>& labels, int v, int label, int radius, double threshold) const
{
  const int stamp = ws.NewStamp(this->nt);
  ws.queue.clear();
  ws.depth.clear();
  for (const int* it = this->mesh.VertexTrianglesBegin(v); it != this->mesh.VertexTrianglesEnd(v); ++it)
  {
    ws.stampOf[*it] = stamp;
    ws.queue.push_back(*it);
    ws.depth.push_back(0);
  }
  const Vec3 d = LabelDirection(label);
  for (size_t head = 0; head < ws.queue.size(); ++head)
  {
    const int t = ws.queue[head];
    const int depth = ws.depth[head];
    if (labels[t] != label && this->geometry.normals[t].dot(d) >= threshold)
    {
      labels[t] = label;
      ws.changed.push_back(t);
    }
    if (depth >= radius)
    {
      continue;
    }
    for (int n : this->mesh.TriangleNeighbors(t))
    {
      if (n >= 0 && ws.stampOf[n] != stamp)
      {
        ws.stampOf[n] = stamp;
        ws.queue.push_back(n);
        ws.depth.push_back(depth + 1);
      }
    }
  }
}

bool Engine::CollectChart(Workspace& ws, const std::vector<int>& labels, int seed, int limit) const
{
  const int stamp = ws.NewStamp(this->nt);
  const int label = labels[seed];
  ws.chartTriangles.assign(1, seed);
  ws.stampOf[seed] = stamp;
  for (size_t head = 0; head < ws.chartTriangles.size(); ++head)
  {
    if (static_cast<int>(ws.chartTriangles.size()) > limit)
    {
      return false;
    }
    for (int n : this->mesh.TriangleNeighbors(ws.chartTriangles[head]))
    {
      if (n >= 0 && ws.stampOf[n] != stamp && labels[n] == label)
      {
        ws.stampOf[n] = stamp;
        ws.chartTriangles.push_back(n);
      }
    }
  }
  return static_cast<int>(ws.chartTriangles.size()) <= limit;
}

void Engine::DissolveChart(Workspace& ws, std::vector<int>& labels) const
{
  const int stamp = ws.stamp;
  const int own = labels[ws.chartTriangles[0]];
  ws.queue.clear();
  ws.region.clear(); // region[i]: the label that queue[i] takes
  for (int t : ws.chartTriangles)
  {
    int best = -1;
    double bestDot = -std::numeric_limits<double>::infinity();
    for (int n : this->mesh.TriangleNeighbors(t))
    {
      if (n >= 0 && ws.stampOf[n] != stamp && labels[n] != own)
      {
        const double dot = this->geometry.normals[t].dot(LabelDirection(labels[n]));
        if (dot > bestDot)
        {
          bestDot = dot;
          best = labels[n];
        }
      }
    }
    if (best >= 0)
    {
      ws.queue.push_back(t);
      ws.region.push_back(best); // label to assign, parallel to queue
    }
  }
  for (size_t head = 0; head < ws.queue.size(); ++head)
  {
    const int t = ws.queue[head];
    const int label = ws.region[head];
    if (labels[t] != own)
    {
      continue; // already taken
    }
    labels[t] = label;
    ws.changed.push_back(t);
    for (int n : this->mesh.TriangleNeighbors(t))
    {
      if (n >= 0 && ws.stampOf[n] == stamp && labels[n] == own)
      {
        ws.queue.push_back(n);
        ws.region.push_back(label);
      }
    }
  }
}

void Engine::GrowBand(Workspace& ws, int radius) const
{
  const int stamp = ws.NewStamp(this->nt);
  ws.depth.assign(ws.band.size(), 0);
  for (int t : ws.band)
  {
    ws.stampOf[t] = stamp;
  }
  for (size_t head = 0; head < ws.band.size(); ++head)
  {
    const int t = ws.band[head];
    const int depth = ws.depth[head];
    if (depth >= radius)
    {
      continue;
    }
    for (int n : this->mesh.TriangleNeighbors(t))
    {
      if (n >= 0 && ws.stampOf[n] != stamp)
      {
        ws.stampOf[n] = stamp;
        ws.band.push_back(n);
        ws.depth.push_back(depth + 1);
      }
    }
  }
}

void Engine::CutBand(Workspace& ws, std::vector<int>& labels, unsigned extraLabels, unsigned excludedLabels, double scale) const
{
  unsigned mask = extraLabels;
  for (int t : ws.band)
  {
    for (int n : this->mesh.TriangleNeighbors(t))
    {
      if (n >= 0 && IsValidLabel(labels[n]))
      {
        mask |= 1u << labels[n];
      }
    }
  }
  mask &= ~excludedLabels;
  ws.bandLabels.resize(ws.band.size());
  for (size_t i = 0; i < ws.band.size(); ++i)
  {
    ws.bandLabels[i] = labels[ws.band[i]];
  }
  if (this->cut.Solve(labels, ws.band, mask, ws.forbidden, scale, ws.cut) == 0)
  {
    return;
  }
  for (size_t i = 0; i < ws.band.size(); ++i)
  {
    if (labels[ws.band[i]] != ws.bandLabels[i])
    {
      ws.changed.push_back(ws.band[i]);
    }
  }
}

void Engine::CutAroundVertex(Workspace& ws, std::vector<int>& labels, int v, int label, int mode, int radius, double scale) const
{
  ws.band.assign(this->mesh.VertexTrianglesBegin(v), this->mesh.VertexTrianglesEnd(v));
  const size_t fan = ws.band.size();
  this->GrowBand(ws, radius);
  ws.forbidden.assign(ws.band.size(), 0);
  const unsigned all = (1u << NumberOfLabels) - 1u;
  for (size_t i = 0; i < ws.band.size(); ++i)
  {
    if (mode == 0 && i < fan)
    {
      ws.forbidden[i] = static_cast<unsigned char>(all & ~(1u << label));
    }
    else if (mode == 1 && ws.depth[i] <= 1)
    {
      ws.forbidden[i] = static_cast<unsigned char>(1u << label);
    }
  }
  this->CutBand(ws, labels, mode == 0 ? 1u << label : 0u, 0u, scale);
}

void Engine::CutOfferingEveryLabel(
  Workspace& ws, Random& random, std::vector<int>& labels, int v, int chartLabel, int maxRadius) const
{
  ws.band.assign(this->mesh.VertexTrianglesBegin(v), this->mesh.VertexTrianglesEnd(v));
  const int rings = 2 + random.Int(maxRadius + 2);
  const int widening = 1 + random.Int(2); // drawn in this order on every compiler
  this->GrowBand(ws, rings * widening);
  ws.forbidden.assign(ws.band.size(), 0);
  const unsigned all = (1u << NumberOfLabels) - 1u;
  const unsigned opposite = IsValidLabel(chartLabel) ? 1u << OppositeLabel(chartLabel) : 0u;
  this->CutBand(ws, labels, all & ~opposite, opposite, std::exp2(2.0 * random.Uniform() - 1.0));
}

void Engine::CutDissolveChart(Workspace& ws, std::vector<int>& labels, double scale) const
{
  const int own = labels[ws.chartTriangles[0]];
  ws.band = ws.chartTriangles;
  this->GrowBand(ws, 2);
  ws.forbidden.assign(ws.band.size(), static_cast<unsigned char>(1u << own));
  this->CutBand(ws, labels, 0u, 1u << own, scale);
}

namespace
{
// Index (0..2) of vertex v in triangle t, or -1.
int CornerIndex(const TriangleMesh& mesh, int t, int v)
{
  const Triangle& tri = mesh.Tri(t);
  return tri[0] == v ? 0 : (tri[1] == v ? 1 : (tri[2] == v ? 2 : -1));
}

// The two triangles of the mesh edge (a, b); false when it has fewer.
bool EdgeTriangles(const TriangleMesh& mesh, int a, int b, int out[2])
{
  int count = 0;
  for (const int* it = mesh.VertexTrianglesBegin(a); it != mesh.VertexTrianglesEnd(a) && count < 2; ++it)
  {
    if (CornerIndex(mesh, *it, b) >= 0)
    {
      out[count++] = *it;
    }
  }
  return count == 2;
}

// Whether every mesh edge of path[0..last] has label a on one side and b on the other.
bool PathSeparates(const TriangleMesh& mesh, const int* path, int last, const std::vector<int>& labels, int a, int b)
{
  for (int i = 0; i < last; ++i)
  {
    int pair[2];
    if (!EdgeTriangles(mesh, path[i], path[i + 1], pair) ||
      std::min(labels[pair[0]], labels[pair[1]]) != std::min(a, b) ||
      std::max(labels[pair[0]], labels[pair[1]]) != std::max(a, b))
    {
      return false;
    }
  }
  return true;
}

// The one label other than a and b around v (-1 when there is none or there are several).
int ThirdLabel(const TriangleMesh& mesh, int v, const std::vector<int>& labels, int a, int b)
{
  int found = -1;
  for (const int* it = mesh.VertexTrianglesBegin(v); it != mesh.VertexTrianglesEnd(v); ++it)
  {
    const int l = labels[*it];
    if (l != a && l != b)
    {
      if (found >= 0 && found != l)
      {
        return -1;
      }
      found = l;
    }
  }
  return found;
}

// The index of the path's vertex nearest its middle whose fan has only labels a and b, at least
// two triangles of each (so that each keeps one after the merge takes one of each); -1 if none.
int MeetingVertex(const TriangleMesh& mesh, const int* path, int last, const std::vector<int>& labels, int a, int b)
{
  for (int offset = 0; offset < last; ++offset)
  {
    const int c = last / 2 + ((offset % 2) ? -(offset + 1) / 2 : offset / 2);
    if (c < 1 || c > last - 1)
    {
      continue;
    }
    int sideA = 0, sideB = 0, others = 0;
    for (const int* it = mesh.VertexTrianglesBegin(path[c]); it != mesh.VertexTrianglesEnd(path[c]); ++it)
    {
      sideA += labels[*it] == a;
      sideB += labels[*it] == b;
      others += labels[*it] != a && labels[*it] != b;
    }
    if (sideA >= 2 && sideB >= 2 && others == 0)
    {
      return c;
    }
  }
  return -1;
}

// At the meeting vertex v, C takes the triangle of `before` (edge to the path's previous vertex)
// on one side and D the triangle of `after` on the other: the side (label a or b) under C that
// leaves a and b the larger sectors, since the classification makes the two sectors nearest a
// half turn the T2 of the V6 (a's and b's, for their loops to keep their count). -1 when
// neither way does.
int SideUnderThirdLabel(const TriangleMesh& mesh, int v, const int before[2], const int after[2],
  const std::vector<int>& labels, int a, int b)
{
  auto angle = [&](int t) { return mesh.CornerAngle(t, CornerIndex(mesh, t, v)); };
  double sectorA = 0.0, sectorB = 0.0;
  for (const int* it = mesh.VertexTrianglesBegin(v); it != mesh.VertexTrianglesEnd(v); ++it)
  {
    (labels[*it] == a ? sectorA : sectorB) += angle(*it);
  }
  auto sideAngle = [&](const int pair[2], int label) {
    return labels[pair[0]] == label ? angle(pair[0]) : angle(pair[1]);
  };
  // Margin of the smaller of a and b over the larger of C and D, either way round.
  auto margin = [&](int underC) {
    const double c = sideAngle(before, underC);
    const double d = sideAngle(after, underC == a ? b : a);
    const double keptA = sectorA - (underC == a ? c : d);
    const double keptB = sectorB - (underC == a ? d : c);
    return std::min(keptA, keptB) - std::max(c, d);
  };
  const double marginA = margin(a), marginB = margin(b);
  if (std::max(marginA, marginB) <= 0.0)
  {
    return -1;
  }
  return marginA >= marginB ? a : b;
}
} // namespace

bool Engine::MergeCorners(Workspace& ws, Random& random, const Individual& parent, std::vector<int>& labels) const
{
  const int k = random.Int(parent.NumberOfMergeableEdges());
  const int* path = parent.mergePaths.data() + parent.mergeStart[k];
  const int last = parent.mergeStart[k + 1] - parent.mergeStart[k] - 1;
  int first[2];
  if (last < 2 || !EdgeTriangles(this->mesh, path[0], path[1], first))
  {
    return false;
  }
  const int labelA = labels[first[0]];
  const int labelB = labels[first[1]];
  if (labelA == labelB || !IsValidLabel(labelA) || !IsValidLabel(labelB) || labelA == OppositeLabel(labelB) ||
    !PathSeparates(this->mesh, path, last, labels, labelA, labelB)) // an earlier mutation may have moved it
  {
    return false;
  }
  const int labelC = ThirdLabel(this->mesh, path[0], labels, labelA, labelB);
  const int labelD = ThirdLabel(this->mesh, path[last], labels, labelA, labelB);
  if (!IsValidLabel(labelC) || !IsValidLabel(labelD) || labelC != OppositeLabel(labelD))
  {
    return false;
  }
  const int m = MeetingVertex(this->mesh, path, last, labels, labelA, labelB);
  int before[2], after[2];
  if (m < 0 || !EdgeTriangles(this->mesh, path[m - 1], path[m], before) ||
    !EdgeTriangles(this->mesh, path[m], path[m + 1], after))
  {
    return false;
  }
  const int sideOfC = SideUnderThirdLabel(this->mesh, path[m], before, after, labels, labelA, labelB);
  if (sideOfC < 0)
  {
    return false;
  }
  const int sideOfD = sideOfC == labelA ? labelB : labelA;
  auto relabel = [&](int t, int label) {
    if (labels[t] != label)
    {
      labels[t] = label;
      ws.changed.push_back(t);
    }
  };
  for (int i = 0; i <= last; ++i)
  {
    const int label = i < m ? labelC : labelD;
    for (const int* it = this->mesh.VertexTrianglesBegin(path[i]); i != m && it != this->mesh.VertexTrianglesEnd(path[i]); ++it)
    {
      if ((labels[*it] == labelA || labels[*it] == labelB) && CornerIndex(this->mesh, *it, path[m]) < 0)
      {
        relabel(*it, label);
      }
    }
  }
  for (int j = 0; j < 2; ++j)
  {
    if (labels[before[j]] == sideOfC)
    {
      relabel(before[j], labelC);
    }
    if (labels[after[j]] == sideOfD)
    {
      relabel(after[j], labelD);
    }
  }
  return true;
}

void Engine::Crossover(Workspace& ws, Random& random, std::vector<int>& labels, const std::vector<int>& other) const
{
  ComputeCharts(this->mesh, labels, ws.charts);
  const int nc = ws.charts.NumberOfCharts();
  ws.region.assign(nc, 0);
  for (int c = 0; c < nc; ++c)
  {
    ws.region[c] = random.Uniform() < 0.5;
  }
  for (int t = 0; t < this->nt; ++t)
  {
    if (ws.region[ws.charts.triangleChart[t]] && labels[t] != other[t])
    {
      labels[t] = other[t];
      ws.changed.push_back(t);
    }
  }
}

void Engine::CleanUp(Workspace& ws, std::vector<int>& labels) const
{
  const int limit = this->options.minimumIslandSize - 1;
  if (limit < 1)
  {
    return;
  }
  for (int pass = 0; pass < 2 && !ws.changed.empty(); ++pass)
  {
    std::vector<int> seeds;
    seeds.swap(ws.changed);
    ws.changed.clear();
    for (int t0 : seeds)
    {
      for (int j = -1; j < 3; ++j)
      {
        const int t = j < 0 ? t0 : this->mesh.TriangleNeighbor(t0, j);
        if (t < 0 || !this->CollectChart(ws, labels, t, limit))
        {
          continue;
        }
        double length[NumberOfLabels] = { 0, 0, 0, 0, 0, 0 };
        for (int c : ws.chartTriangles)
        {
          for (int k = 0; k < 3; ++k)
          {
            const int n = this->mesh.TriangleNeighbor(c, k);
            if (n >= 0 && labels[n] != labels[c] && IsValidLabel(labels[n]))
            {
              length[labels[n]] += this->geometry.edgeLengths[c][k];
            }
          }
        }
        const int best = static_cast<int>(std::max_element(length, length + NumberOfLabels) - length);
        if (length[best] <= 0)
        {
          continue;
        }
        for (int c : ws.chartTriangles)
        {
          labels[c] = best;
          ws.changed.push_back(c);
        }
      }
    }
  }
  ws.changed.clear();
}

void Engine::RepairFlattened(const RealisabilityReport& rr, std::vector<int>& labels) const
{
  RelabelFlattenedTriangles(this->mesh, rr, labels);
}

} // namespace optimizer
} // namespace polycube
