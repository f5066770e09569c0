#include "HexSmoother.h"

#include "HexCornerJacobian.h"
#include "HexQuality.h"
#include "Labels.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

namespace
{
Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d d = b - a;
  const double l = d.squaredNorm();
  const double t = l > 0.0 ? std::clamp((p - a).dot(d) / l, 0.0, 1.0) : 0.0;
  return a + t * d;
}

// Marks the vertices of the hexes whose scaled Jacobian is below `threshold`.
void MarkBelow(const HexMesh& mesh, const std::vector<double>& quality, double threshold, std::vector<char>& marked)
{
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (quality[h] < threshold)
      for (int v : mesh.hexes[h]) marked[v] = 1;
  }
}

// Marks the vertices of the inverted hexes (scaled Jacobian <= 0) and of the hexes within `rings`
// vertex rings of them; false when no hex is inverted.
bool MarkAroundInverted(const HexMesh& mesh, const std::vector<double>& quality, int rings, std::vector<char>& marked)
{
  bool any = false;
  for (int h = 0; h < mesh.NumberOfHexes(); ++h)
  {
    if (quality[h] > 0.0) continue;
    any = true;
    for (int v : mesh.hexes[h]) marked[v] = 1;
  }
  for (int r = 0; any && r < rings; ++r)
  {
    std::vector<char> grown = marked;
    for (const Hex& hex : mesh.hexes)
    {
      if (std::any_of(hex.begin(), hex.end(), [&](int v) { return marked[v] != 0; }))
        for (int v : hex) grown[v] = 1;
    }
    marked.swap(grown);
  }
  return any;
}

TriangleClosestPoint SurfaceTree(const TriangleMesh& surface)
{
  TriangleClosestPoint tree;
  tree.Build(surface.Points(), surface.Triangles());
  return tree;
}

std::vector<Eigen::Vector3d> LatticeDirections()
{
  std::vector<Eigen::Vector3d> directions;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if (dx || dy || dz) directions.push_back(Eigen::Vector3d(dx, dy, dz).normalized());
  return directions;
}
} // namespace

HexSmoother::HexSmoother(const HexSmoothing& options, const std::function<bool(double)>& progress,
  int inversionRepairRings, HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels)
  : options(options)
  , progress(progress)
  , inversionRepairRings(inversionRepairRings)
  , mesh(mesh)
  , structure(mesh)
  , initial(mesh.points)
  , useLabels(static_cast<int>(labels.size()) == surface.NumberOfTriangles())
  , surfaceTree(SurfaceTree(surface))
  , guard(options.GetFittingTolerance() > 0.0 && options.GetSmoothBoundary())
  , tolerance(options.GetFittingTolerance() * surface.BoundingBoxDiagonal())
  , fidelity(mesh, this->structure, surface, this->surfaceTree, this->tolerance)
  , directions(LatticeDirections())
  , movedBefore(mesh.NumberOfPoints(), 1)
  , movedNow(mesh.NumberOfPoints(), 0)
{
  if (this->useLabels)
  {
    std::array<std::vector<std::array<int, 3>>, 6> tris;
    for (int t = 0; t < surface.NumberOfTriangles(); ++t)
    {
      if (IsValidLabel(labels[t])) tris[labels[t]].push_back(surface.Tri(t));
    }
    for (int l = 0; l < 6; ++l) this->labelTrees[l].Build(surface.Points(), tris[l]);
  }
}

HexSmoothingResult HexSmoother::Run()
{
  const HexQualityStatistics before = ComputeHexQuality(this->mesh);
  this->info.minimumBefore = before.minimum;
  this->info.meanBefore = before.mean;
  this->info.faceVertices = this->structure.faceVertices;
  this->info.creaseVertices = this->structure.creaseVertices;
  this->info.cornerVertices = this->structure.cornerVertices;
  this->info.interiorVertices = this->structure.interiorVertices;
  if (this->guard)
  {
    this->SnapCorners();
    this->fidelity.Refresh();
  }
  // The first sweep's threshold is the mesh minimum before the corners were snapped.
  this->LaplacianSweeps(before.minimum);
  this->Fit(false);
  this->OptimizeWorstHexes();
  // With the inversion repair only, which runs only after regular optimisation sweeps.
  if (!this->info.aborted && this->options.GetOptimizationIterations() > 0 &&
    this->options.GetInversionRepairIterations() > 0)
    this->Untangle();
  // The optimisation's repair of inverted hexes may push quads off the surface (it comes before
  // fidelity): a last fitting pass that keeps every incident minimum brings them back.
  if (this->options.GetFinalFitting() && !this->info.aborted)
  {
    if (this->guard) this->fidelity.Refresh();
    this->Fit(true);
  }
  // Last, so that it starts from the finished mesh and can only raise its minimum.
  if (!this->info.aborted && this->options.GetCornerOptimization() && this->guard) this->OptimizeCorners();
  this->KeepGoing(1.0);
  const HexQualityStatistics after = ComputeHexQuality(this->mesh);
  this->info.minimumAfter = after.minimum;
  this->info.meanAfter = after.mean;
  return this->info;
}

HexSmoothingResult HexSmoother::RunCornerPass()
{
  if (this->guard && this->options.GetCornerOptimization())
  {
    this->fidelity.Refresh();
    this->OptimizeCorners();
  }
  const HexQualityStatistics after = ComputeHexQuality(this->mesh);
  this->info.minimumAfter = after.minimum;
  this->info.meanAfter = after.mean;
  return this->info;
}

void HexSmoother::SnapCorners()
{
  // Corners stay where the map put them, which is off the surface where the map is coarse: move
  // each to its closest surface point unless an incident hex would drop below min(its worst
  // before, the quality floor).
  for (int v = 0; v < this->mesh.NumberOfPoints(); ++v)
  {
    if (this->structure.kind[v] != HexVertexKind::Corner) continue;
    const Eigen::Vector3d old = this->mesh.points[v];
    double mean = 0.0;
    const double floor = std::min(this->IncidentQuality(v, mean), this->options.GetFittingQualityFloor());
    int triangle = 0;
    this->surfaceTree.Closest(old, this->mesh.points[v], triangle);
    const double q = this->IncidentQuality(v, mean);
    if (q > 0.0 && q >= floor)
      ++this->info.snappedCorners;
    else
      this->mesh.points[v] = old;
  }
}

void HexSmoother::LaplacianSweeps(double startMinimum)
{
  const int iterations = this->options.GetIterations();
  double threshold = startMinimum;
  for (int sweep = 0; sweep < iterations; ++sweep)
  {
    int accepted = 0;
    for (int v = 0; v < this->mesh.NumberOfPoints(); ++v)
    {
      if (this->IsMovable(v) && this->LaplacianMove(v, threshold)) ++accepted;
    }
    this->info.acceptedMoves += accepted;
    ++this->info.sweeps;
    threshold = ComputeHexQuality(this->mesh).minimum;
    if (this->guard) this->fidelity.Refresh();
    if (!this->KeepGoing(0.15 * (sweep + 1) / iterations)) break;
    if (accepted == 0) break;
  }
}

bool HexSmoother::LaplacianMove(int v, double threshold)
{
  Eigen::Vector3d average;
  if (!this->NeighbourAverage(v, average)) return false;
  std::vector<Eigen::Vector3d>& points = this->mesh.points;
  const Eigen::Vector3d target = this->Project(v, points[v] + this->options.GetRelaxation() * (average - points[v]));
  const Eigen::Vector3d old = points[v];
  const bool guarded = this->guard && this->structure.kind[v] != HexVertexKind::Interior;
  const VertexAdjacency& incident = this->structure.incidentHexes;
  double oldMin = 1e300, oldSum = 0.0;
  for (int i = incident.offsets[v]; i < incident.offsets[v + 1]; ++i)
  {
    const double q = HexScaledJacobian(this->mesh, incident.ids[i]);
    oldMin = std::min(oldMin, q);
    oldSum += q;
  }
  points[v] = target;
  double newMin = 1e300, newSum = 0.0;
  for (int i = incident.offsets[v]; i < incident.offsets[v + 1] && newMin > 0.0; ++i)
  {
    const double q = HexScaledJacobian(this->mesh, incident.ids[i]);
    newMin = std::min(newMin, q);
    newSum += q;
  }
  // Keep the move if no incident hex drops below the sweep's minimum (nor to <= 0): every hex is
  // >= threshold already, so the mesh minimum cannot decrease. And only if it helps locally: a
  // better worst incident hex or a better incident sum (plain Laplacian moves lower the mean on
  // an already good grid). And, for boundary vertices, if it keeps the surface fidelity.
  bool keep = newMin > 0.0 && newMin >= threshold && (newMin > oldMin || newSum >= oldSum);
  // The Laplacian moves are for quality only: their quads must end within the tolerance, not
  // within max(before, tolerance) as the optimisation allows, or quads already off the surface
  // drift further.
  if (keep && guarded) keep = this->fidelity.WithinDeviation(v, old, this->fidelity.CachedDeviation(v), this->tolerance);
  if (keep)
  {
    if (guarded) this->fidelity.RecordMove(v, old);
    return true;
  }
  points[v] = old;
  ++this->info.rejectedMoves;
  return false;
}

void HexSmoother::Fit(bool final)
{
  // The boundary vertices of quads that deviate more than the tolerance try moves along the
  // worst gap of their quads and along the lattice directions (FitVertex).
  const int iterations = this->options.GetFittingIterations();
  const std::vector<Quad>& quads = this->structure.quads;
  const int n = this->mesh.NumberOfPoints();
  std::fill(this->movedBefore.begin(), this->movedBefore.end(), 1);
  for (int sweep = 0; this->guard && !this->info.aborted && sweep < iterations; ++sweep)
  {
    std::vector<char> far(n, 0);
    for (size_t i = 0; i < quads.size(); ++i)
    {
      if (this->fidelity.QuadBound(static_cast<int>(i)) > this->tolerance)
        for (int v : quads[i]) far[v] = this->structure.kind[v] != HexVertexKind::Interior;
    }
    std::fill(this->movedNow.begin(), this->movedNow.end(), 0);
    int improved = 0;
    for (int v = 0; v < n; ++v)
    {
      if (!far[v] || !this->IsActive(v, this->movedBefore)) continue;
      if (this->FitVertex(v, final))
      {
        this->movedNow[v] = 1;
        ++improved;
        ++(final ? this->info.finalFittedMoves : this->info.fittedMoves);
      }
    }
    ++(final ? this->info.finalFittingSweeps : this->info.fittingSweeps);
    this->fidelity.Refresh();
    std::swap(this->movedBefore, this->movedNow);
    if (!this->KeepGoing(final ? 1.0 : 0.15 + 0.15 * (sweep + 1) / iterations)) break;
    if (improved == 0) break;
  }
}

bool HexSmoother::FitVertex(int v, bool final)
{
  std::vector<Eigen::Vector3d>& points = this->mesh.points;
  const Eigen::Vector3d old = points[v];
  Eigen::Vector3d gapFrom = old, gapTo = old;
  double oldMeanDeviation = 0.0;
  const double oldDeviation = this->fidelity.LargestDeviation(v, oldMeanDeviation, gapFrom, gapTo);
  if (oldDeviation <= this->tolerance) return false;
  double unused = 0.0;
  this->PrepareTrials(v);
  const double incidentMinimum = this->TrialQuality(old, unused);
  // Before the optimisation a fitting move may lower an incident hex down to the quality floor;
  // after it (`final`), never below the worst of them before the move, so the minimum stays.
  const double floor = final ? incidentMinimum : std::min(incidentMinimum, this->options.GetFittingQualityFloor());
  // (q > 0 and q >= floor) is q >= max(floor, the smallest positive double).
  const double below = std::max(floor, std::numeric_limits<double>::denorm_min());
  // Score: the largest deviation of v's quads plus a quarter of their mean; a move is kept if
  // it lowers the score and does not raise the largest deviation.
  double bestScore = oldDeviation + 0.25 * oldMeanDeviation;
  Eigen::Vector3d best = old;
  auto tryPosition = [&](const Eigen::Vector3d& p) {
    // Corners slide on the whole surface (Project): where the map put them is no better than
    // their neighbourhood, and the deviation keeps them at sharp corners.
    points[v] = this->Project(v, p);
    double mean = 0.0;
    const double q = this->TrialQuality(points[v], mean, below);
    if (!(q > 0.0 && q >= floor)) return;
    const double target = bestScore - 1e-12 * this->tolerance;
    double score = 0.0, largest = 0.0;
    if (!this->fidelity.FittingScore(v, oldDeviation, target, score, largest)) return;
    if (score < target && largest <= oldDeviation)
    {
      bestScore = score;
      best = points[v];
    }
  };
  // Along the worst gap scaled up too, since a corner moves a quad point by its bilinear weight
  // only.
  const Eigen::Vector3d gap = gapTo - gapFrom;
  for (double f : { 0.5, 1.0, 2.0, 4.0 }) tryPosition(old + f * gap);
  const double edge = this->MeanEdge(v);
  for (double step : { 0.3, 0.1, 0.03 })
  {
    for (const Eigen::Vector3d& d : this->directions) tryPosition(old + step * edge * d);
  }
  points[v] = best;
  if (best == old) return false;
  this->fidelity.ExactDeviation(v);
  return true;
}

void HexSmoother::OptimizeWorstHexes()
{
  // Every movable vertex of a hex below the quality threshold tries a few candidate positions
  // (OptimizeVertex). Only its incident hexes change and their minimum does not drop, so the
  // mesh minimum never decreases. After the regular sweeps, the inversion repair's sweeps work
  // only around the hexes still inverted.
  const int n = this->mesh.NumberOfPoints();
  std::fill(this->movedBefore.begin(), this->movedBefore.end(), 1);
  const int regularSweeps = std::max(0, this->options.GetOptimizationIterations());
  const int allSweeps =
    regularSweeps > 0 ? regularSweeps + std::max(0, this->options.GetInversionRepairIterations()) : 0;
  for (int sweep = 0; !this->info.aborted && sweep < allSweeps; ++sweep)
  {
    ComputeHexQuality(this->mesh, &this->quality);
    std::vector<char> bad(n, 0);
    if (sweep < regularSweeps)
    {
      MarkBelow(this->mesh, this->quality, this->options.GetOptimizationThreshold(), bad);
    }
    else if (!MarkAroundInverted(this->mesh, this->quality, this->inversionRepairRings, bad))
    {
      break; // nothing inverted: the inversion repair is not needed
    }
    else if (sweep == regularSweeps)
    {
      ++this->info.inversionRepairs;
    }
    std::fill(this->movedNow.begin(), this->movedNow.end(), 0);
    int improved = 0;
    for (int v = 0; v < n; ++v)
    {
      if (!bad[v] || !this->IsOptimizable(v) || !this->IsActive(v, this->movedBefore)) continue;
      if (this->OptimizeVertex(v))
      {
        this->movedNow[v] = 1;
        ++improved;
        ++this->info.optimizedMoves;
      }
    }
    ++this->info.optimizationSweeps;
    if (sweep >= regularSweeps) ++this->info.inversionRepairSweeps;
    // Reassigning the surface samples costs a query per sample: every few sweeps (the bounds stay
    // valid for the assignment in between).
    if (this->guard && sweep % 5 == 4) this->fidelity.Refresh();
    std::swap(this->movedBefore, this->movedNow);
    if (!this->KeepGoing(0.3 + 0.7 * (sweep + 1) / regularSweeps)) break;
    if (improved == 0) break;
  }
}

void HexSmoother::OptimizeCorners()
{
  // The passes before keep the polycube's corners where the map and the snapping put them. Where
  // one lies on a straight crease of the surface (its chart's boundary runs straight on through
  // it while the polycube turns there), its hex has two collinear edges at that corner and no
  // other vertex can open it. Here the vertices of the poor hexes, corners included, try the
  // optimisation's moves once more, the corners projected onto the whole surface (the fidelity
  // guard keeps them at sharp features). A move never lowers its incident minimum, so this pass
  // cannot lower the mesh minimum, whatever the passes before left.
  const int n = this->mesh.NumberOfPoints();
  this->cornersMovable = true;
  std::fill(this->movedBefore.begin(), this->movedBefore.end(), 1);
  for (int sweep = 0; sweep < cornerSweeps; ++sweep)
  {
    ComputeHexQuality(this->mesh, &this->quality);
    std::vector<char> poor(n, 0);
    const VertexAdjacency& incident = this->structure.incidentHexes;
    for (int c = 0; c < n; ++c)
    {
      if (this->structure.kind[c] != HexVertexKind::Corner) continue;
      for (int i = incident.offsets[c]; i < incident.offsets[c + 1]; ++i)
      {
        if (this->quality[incident.ids[i]] >= cornerThreshold) continue;
        for (int v : this->mesh.hexes[incident.ids[i]]) poor[v] = 1;
      }
    }
    std::fill(this->movedNow.begin(), this->movedNow.end(), 0);
    int improved = 0;
    for (int v = 0; v < n; ++v)
    {
      if (!poor[v] || !this->IsOptimizable(v) || !this->IsActive(v, this->movedBefore)) continue;
      if (this->OptimizeVertex(v))
      {
        this->movedNow[v] = 1;
        ++improved;
        ++this->info.cornerPassMoves;
        this->info.movedCorners += this->structure.kind[v] == HexVertexKind::Corner;
      }
    }
    ++this->info.cornerPassSweeps;
    if (sweep % 5 == 4) this->fidelity.Refresh();
    std::swap(this->movedBefore, this->movedNow);
    if (improved == 0) break;
  }
  this->cornersMovable = false;
  this->fidelity.Refresh();
}

void HexSmoother::Untangle()
{
  // The repair's moves may not lower any incident minimum, so a row of flattened hexes next to
  // an inverted one stays: no single vertex can open one hex without closing its neighbour
  // further. Here each vertex around the inverted hexes takes the candidate of least corner
  // energy, whatever the minimum does, so the row can open over several sweeps. The result is
  // kept only when fewer hexes are inverted (or as many, with a higher minimum).
  const HexQualityStatistics before = ComputeHexQuality(this->mesh, &this->quality);
  const int n = this->mesh.NumberOfPoints();
  std::vector<char> region(n, 0);
  if (!MarkAroundInverted(this->mesh, this->quality, this->inversionRepairRings + 1, region)) return;
  const std::vector<Eigen::Vector3d> saved = this->mesh.points;
  std::vector<Eigen::Vector3d>& points = this->mesh.points;
  for (int sweep = 0; sweep < untangleSweeps; ++sweep)
  {
    int moved = 0;
    for (int v = 0; v < n; ++v)
    {
      if (!region[v] || !this->IsOptimizable(v)) continue;
      const Eigen::Vector3d old = points[v];
      double bestEnergy = this->CornerEnergy(v, old);
      if (bestEnergy == 0.0) continue;
      Eigen::Vector3d best = old;
      const double edge = this->MeanEdge(v);
      this->CollectCandidates(v, old, edge, false);
      // Longer steps too: a collapsed edge opens by about an edge length.
      for (double step : { 0.5, 1.0 })
      {
        for (const Eigen::Vector3d& d : this->directions) this->candidates.push_back(old + step * edge * d);
      }
      for (const Eigen::Vector3d& c : this->candidates)
      {
        const Eigen::Vector3d p = this->Project(v, c);
        const double energy = this->CornerEnergy(v, p);
        if (energy < bestEnergy * (1.0 - 1e-9))
        {
          bestEnergy = energy;
          best = p;
        }
      }
      if (best == old) continue;
      points[v] = best;
      ++moved;
    }
    ++this->info.untangleSweeps;
    if (moved == 0) break;
  }
  const HexQualityStatistics after = ComputeHexQuality(this->mesh);
  const bool better =
    after.inverted < before.inverted || (after.inverted == before.inverted && after.minimum > before.minimum);
  if (!better)
  {
    points = saved;
  }
  else
  {
    this->info.untangledHexes = before.inverted - after.inverted;
  }
  if (this->guard) this->fidelity.Refresh();
}

double HexSmoother::CornerEnergy(int v, const Eigen::Vector3d& p) const
{
  const VertexAdjacency& incident = this->structure.incidentHexes;
  double energy = 0.0;
  std::array<Eigen::Vector3d, 8> corners;
  hexcorner::EdgeVectors edge;
  hexcorner::EdgeLengths length;
  for (int i = incident.offsets[v]; i < incident.offsets[v + 1]; ++i)
  {
    const Hex& hex = this->mesh.hexes[incident.ids[i]];
    for (int k = 0; k < 8; ++k) corners[k] = hex[k] == v ? p : this->mesh.points[hex[k]];
    for (int k = 0; k < 12; ++k) hexcorner::ComputeEdge(corners, k, edge, length);
    for (int c = 0; c < 8; ++c)
    {
      double value = -1.0; // stays -1 for a collapsed corner
      hexcorner::CornerValue(edge, length, c, value);
      const double shortfall = untangleTarget - value;
      if (shortfall > 0.0) energy += shortfall * shortfall;
    }
  }
  return energy;
}

bool HexSmoother::OptimizeVertex(int v)
{
  std::vector<Eigen::Vector3d>& points = this->mesh.points;
  const double edge = this->MeanEdge(v);
  const Eigen::Vector3d old = points[v];
  double oldMean = 0.0;
  this->PrepareTrials(v);
  const double oldMin = this->TrialQuality(old, oldMean);
  // Repairing an inverted hex comes before fidelity.
  const bool boundary = this->guard && this->structure.kind[v] != HexVertexKind::Interior;
  const bool guarded = boundary && oldMin > 0.0;
  const double oldDeviation = guarded ? this->fidelity.DeviationBefore(v) : 0.0;
  const double allowedDeviation = std::max(oldDeviation, this->tolerance);
  // The corner pass leaves the boundary where it is already farther than the tolerance: the
  // guard's measure is a sampling, and there the passes before have used the allowance up.
  if (this->cornersMovable && guarded && oldDeviation > this->tolerance) return false;
  // Score: the incident minimum, then (weighted 0.2) the incident mean, so that raising the worst
  // hex does not flatten its neighbours more than needed; the minimum may not drop.
  double bestScore = oldMin + 0.2 * oldMean;
  Eigen::Vector3d best = old;
  // Around hexes that are only fair (none below 0.5) it is the mean that moves, and the middle
  // step alone does about as well there as all three at a third of the cost.
  const bool fair = oldMin >= 0.5;
  auto tryPosition = [&](const Eigen::Vector3d& p) {
    points[v] = this->Project(v, p);
    double mean = 0.0;
    const double q = this->TrialQuality(points[v], mean, oldMin, bestScore + 1e-9);
    if (q >= oldMin && q + 0.2 * mean > bestScore + 1e-9 &&
      (!guarded || this->fidelity.WithinDeviation(v, old, oldDeviation, allowedDeviation)) &&
      (!this->cornersMovable || !boundary || this->fidelity.SamplesWithin(v, allowedDeviation)))
    {
      bestScore = q + 0.2 * mean;
      best = points[v];
    }
  };
  this->CollectCandidates(v, old, edge, fair);
  if (this->structure.kind[v] == HexVertexKind::Interior || !fair)
  {
    for (const Eigen::Vector3d& c : this->candidates) tryPosition(c);
  }
  else
  {
    // A boundary candidate costs a projection onto the surface (and maybe a deviation check).
    // Around fair hexes, rank them unprojected (the projection moves a short step by a
    // second-order amount) and project the best few; near poor or inverted hexes, where the
    // ranking can mislead, all are projected.
    this->ranked.clear();
    for (size_t c = 0; c < this->candidates.size(); ++c)
    {
      points[v] = this->candidates[c];
      double mean = 0.0;
      const double q = this->TrialQuality(points[v], mean);
      this->ranked.push_back({ q + 0.2 * mean, static_cast<int>(c) });
    }
    const size_t keep = std::min<size_t>(this->ranked.size(), 4);
    std::partial_sort(this->ranked.begin(), this->ranked.begin() + keep, this->ranked.end(),
      [](const std::pair<double, int>& a, const std::pair<double, int>& b) { return a.first > b.first; });
    for (size_t r = 0; r < keep; ++r) tryPosition(this->candidates[this->ranked[r].second]);
  }
  points[v] = best;
  if (best == old) return false;
  if (boundary) this->fidelity.RecordMove(v, old);
  return true;
}

void HexSmoother::CollectCandidates(int v, const Eigen::Vector3d& old, double edge, bool fair)
{
  // Towards the neighbour average (the way out of a fold), then the lattice directions.
  this->candidates.clear();
  Eigen::Vector3d average;
  if (this->NeighbourAverage(v, average))
  {
    for (double f : { 1.0, 0.5, 0.25 }) this->candidates.push_back(old + f * (average - old));
  }
  for (double step : { 0.2, 0.05, 0.01 })
  {
    if (fair && step != 0.05) continue;
    for (const Eigen::Vector3d& d : this->directions) this->candidates.push_back(old + step * edge * d);
  }
}

bool HexSmoother::KeepGoing(double fraction)
{
  if (this->progress && !this->info.aborted && !this->progress(std::min(1.0, fraction))) this->info.aborted = true;
  return !this->info.aborted;
}

bool HexSmoother::IsMovable(int v) const
{
  const HexVertexKind k = this->structure.kind[v];
  if (k == HexVertexKind::Corner) return false;
  return k == HexVertexKind::Interior ? this->options.GetSmoothInterior() : this->options.GetSmoothBoundary();
}

bool HexSmoother::IsOptimizable(int v) const
{
  if (this->structure.kind[v] == HexVertexKind::Corner) return this->cornersMovable;
  return this->IsMovable(v);
}

bool HexSmoother::NeighbourAverage(int v, Eigen::Vector3d& average) const
{
  const VertexAdjacency& neighbours = this->structure.SmoothingNeighbours(v);
  if (neighbours.offsets[v + 1] == neighbours.offsets[v]) return false;
  average = Eigen::Vector3d::Zero();
  for (int i = neighbours.offsets[v]; i < neighbours.offsets[v + 1]; ++i) average += this->mesh.points[neighbours.ids[i]];
  average /= double(neighbours.offsets[v + 1] - neighbours.offsets[v]);
  return true;
}

Eigen::Vector3d HexSmoother::Project(int v, const Eigen::Vector3d& target) const
{
  const HexVertexKind k = this->structure.kind[v];
  if (k == HexVertexKind::Face)
  {
    const int label = this->structure.faceLabel[v];
    const TriangleClosestPoint& tree =
      this->useLabels && this->labelTrees[label].NumberOfTriangles() > 0 ? this->labelTrees[label] : this->surfaceTree;
    Eigen::Vector3d closest;
    int triangle = 0;
    tree.Closest(target, closest, triangle);
    return closest;
  }
  if (k == HexVertexKind::Crease)
  {
    const VertexAdjacency& crease = this->structure.creaseNeighbours;
    const int a = crease.ids[crease.offsets[v]], b = crease.ids[crease.offsets[v] + 1];
    const Eigen::Vector3d pa = ClosestOnSegment(target, this->initial[a], this->initial[v]);
    const Eigen::Vector3d pb = ClosestOnSegment(target, this->initial[v], this->initial[b]);
    const Eigen::Vector3d& onLine = (pa - target).squaredNorm() < (pb - target).squaredNorm() ? pa : pb;
    if (!this->guard) return onLine;
    // The polyline is a chord of the surface where the crease is curved: back onto it.
    Eigen::Vector3d closest;
    int triangle = 0;
    this->surfaceTree.Closest(onLine, closest, triangle);
    return closest;
  }
  if (k == HexVertexKind::Corner)
  {
    Eigen::Vector3d closest;
    int triangle = 0;
    this->surfaceTree.Closest(target, closest, triangle);
    return closest;
  }
  return target;
}

double HexSmoother::IncidentQuality(int v, double& mean) const
{
  const VertexAdjacency& incident = this->structure.incidentHexes;
  double q = 1e300;
  mean = 0.0;
  for (int i = incident.offsets[v]; i < incident.offsets[v + 1]; ++i)
  {
    const double h = HexScaledJacobian(this->mesh, incident.ids[i]);
    q = std::min(q, h == 0.0 ? -2.0 : h);
    mean += h;
  }
  mean /= std::max(1, incident.Count(v));
  return q;
}

void HexSmoother::PrepareTrials(int v)
{
  const VertexAdjacency& incident = this->structure.incidentHexes;
  this->trials.Prepare(this->mesh, v, incident.ids.data() + incident.offsets[v], incident.Count(v));
}

double HexSmoother::TrialQuality(const Eigen::Vector3d& p, double& mean, double below, double beat) const
{
  double q = 1e300;
  mean = 0.0;
  const int m = this->trials.NumberOfHexes();
  for (int i = 0; i < m; ++i)
  {
    const double h = this->trials.Evaluate(i, p);
    const double counted = h == 0.0 ? -2.0 : h;
    // A scaled Jacobian is at most 1; the margins are far above the rounding of the sums.
    if (counted < below || std::min(q, counted) + 0.2 * (mean + h + (m - 1 - i) * (1.0 + 1e-12)) / m + 1e-12 <= beat)
    {
      mean = 0.0;
      return noBound;
    }
    q = std::min(q, counted);
    mean += h;
  }
  mean /= std::max(1, m);
  return q;
}

double HexSmoother::MeanEdge(int v) const
{
  const VertexAdjacency& neighbours = this->structure.hexNeighbours;
  double edge = 0.0;
  for (int i = neighbours.offsets[v]; i < neighbours.offsets[v + 1]; ++i)
    edge += (this->mesh.points[neighbours.ids[i]] - this->mesh.points[v]).norm();
  return edge / std::max(1, neighbours.Count(v));
}

bool HexSmoother::IsActive(int v, const std::vector<char>& moved) const
{
  if (moved[v]) return true;
  const VertexAdjacency& neighbours = this->structure.hexNeighbours;
  for (int i = neighbours.offsets[v]; i < neighbours.offsets[v + 1]; ++i)
    if (moved[neighbours.ids[i]]) return true;
  return false;
}

} // namespace polycube
