#include "HexSurfaceFidelity.h"

#include "HexSurfaceDistance.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

namespace
{
// The closest point to s of quad q as a fan of four triangles around `centre`.
Eigen::Vector3d ClosestOnFan(
  const Eigen::Vector3d& s, const std::vector<Eigen::Vector3d>& points, const Quad& q, const Eigen::Vector3d& centre)
{
  Eigen::Vector3d p = centre;
  double squared = 1e300;
  for (int e = 0; e < 4; ++e)
  {
    const Eigen::Vector3d onFan = TriangleClosestPoint::ClosestOnTriangle(s, points[q[e]], points[q[(e + 1) % 4]], centre);
    if ((onFan - s).squaredNorm() < squared)
    {
      squared = (onFan - s).squaredNorm();
      p = onFan;
    }
  }
  return p;
}
} // namespace

HexSurfaceFidelity::HexSurfaceFidelity(const HexMesh& mesh, const HexBoundaryStructure& boundary,
  const TriangleMesh& surface, const TriangleClosestPoint& surfaceTree, double tolerance)
  : mesh(mesh)
  , boundary(boundary)
  , surfaceTree(surfaceTree)
  , tolerance(tolerance)
{
  const size_t quadCount = boundary.quads.size();
  this->samples.assign(surface.Points().begin(), surface.Points().end());
  for (const Triangle& t : surface.Triangles())
    this->samples.push_back((surface.Point(t[0]) + surface.Point(t[1]) + surface.Point(t[2])) / 3.0);
  // A surface much finer than the hexes needs no more than ~64 samples per boundary quad (each
  // reassignment queries every sample): keep every k-th.
  const size_t sampleCap = std::max<size_t>(20000, 64 * quadCount);
  if (this->samples.size() > sampleCap)
  {
    const size_t stride = (this->samples.size() + sampleCap - 1) / sampleCap;
    size_t kept = 0;
    for (size_t i = 0; i < this->samples.size(); i += stride) this->samples[kept++] = this->samples[i];
    this->samples.resize(kept);
  }
  this->farOffsets.assign(quadCount + 1, 0);
  this->sampleHint.assign(this->samples.size(), -1);
  // The 4 x 4 parameter grid without its corners (HexSurfaceDistance's first samples), then the
  // centre and the edge midpoints, where a face bulges most and which that grid misses.
  for (int u = 0; u <= 3; ++u)
    for (int w = 0; w <= 3; ++w)
      if (!((u == 0 || u == 3) && (w == 0 || w == 3))) this->facePoints.emplace_back(u / 3.0, w / 3.0);
  for (const auto& middle : { std::pair<double, double>{ 0.5, 0.5 }, { 0.5, 0.0 }, { 1.0, 0.5 }, { 0.5, 1.0 }, { 0.0, 0.5 } })
    this->facePoints.push_back(middle);
  this->pointsPerQuad = static_cast<int>(this->facePoints.size());
  this->pointHint.assign(quadCount * this->pointsPerQuad, -1);
  this->measured.resize(quadCount);
  this->bound.assign(quadCount, 0.0);
}

void HexSurfaceFidelity::AssignSamples()
{
  const std::vector<Quad>& quads = this->boundary.quads;
  // The quads as HexSurfaceDistance measures them.
  TriangleClosestPoint fans;
  BuildQuadFans(this->mesh.points, quads, fans);
  std::vector<int> owner(this->samples.size(), -1);
  std::fill(this->farOffsets.begin(), this->farOffsets.end(), 0);
  const double near = 0.0625 * this->tolerance * this->tolerance;
  Eigen::Vector3d closest;
  for (size_t s = 0; s < this->samples.size(); ++s)
  {
    // A sample still within the quarter tolerance of its last closest fan triangle is not far,
    // and needs no query.
    int& triangle = this->sampleHint[s];
    if (triangle >= 0)
    {
      const auto& t = fans.Corners(triangle);
      if ((TriangleClosestPoint::ClosestOnTriangle(this->samples[s], t[0], t[1], t[2]) - this->samples[s]).squaredNorm() <=
        near)
        continue;
    }
    if (fans.Closest(this->samples[s], closest, triangle) > near)
    {
      owner[s] = triangle / 4;
      ++this->farOffsets[owner[s] + 1];
    }
  }
  for (size_t i = 0; i < quads.size(); ++i) this->farOffsets[i + 1] += this->farOffsets[i];
  this->ownedOffsets.assign(quads.size() + 1, 0);
  for (size_t s = 0; s < this->samples.size(); ++s)
    if (this->sampleHint[s] >= 0) ++this->ownedOffsets[this->sampleHint[s] / 4 + 1];
  for (size_t i = 0; i < quads.size(); ++i) this->ownedOffsets[i + 1] += this->ownedOffsets[i];
  this->ownedSamples.resize(this->ownedOffsets[quads.size()]);
  std::vector<int> next(this->ownedOffsets.begin(), this->ownedOffsets.end() - 1);
  for (size_t s = 0; s < this->samples.size(); ++s)
    if (this->sampleHint[s] >= 0) this->ownedSamples[next[this->sampleHint[s] / 4]++] = static_cast<int>(s);
  this->farSamples.resize(this->farOffsets[quads.size()]);
  std::vector<int> fill(this->farOffsets.begin(), this->farOffsets.end() - 1);
  for (size_t s = 0; s < this->samples.size(); ++s)
    if (owner[s] >= 0) this->farSamples[fill[owner[s]]++] = static_cast<int>(s);
}

void HexSurfaceFidelity::Refresh()
{
  this->AssignSamples();
  for (size_t i = 0; i < this->boundary.quads.size(); ++i) this->bound[i] = this->QuadDeviation(static_cast<int>(i));
}

double HexSurfaceFidelity::QuadDeviation(int i, Eigen::Vector3d* from, Eigen::Vector3d* to, double limit, bool decisionOnly)
{
  double worst = 0.0;
  if (this->PatchDeviation(i, worst, from, to, limit, decisionOnly)) return worst;
  return this->SampleDeviation(i, worst, from, to, limit);
}

bool HexSurfaceFidelity::PatchDeviation(
  int i, double& worst, Eigen::Vector3d* from, Eigen::Vector3d* to, double limit, bool decisionOnly)
{
  const Quad& q = this->boundary.quads[i];
  const Eigen::Vector3d& a = this->mesh.points[q[0]];
  const Eigen::Vector3d& b = this->mesh.points[q[1]];
  const Eigen::Vector3d& c = this->mesh.points[q[2]];
  const Eigen::Vector3d& d = this->mesh.points[q[3]];
  MeasuredPatch& patch = this->measured[i];
  if (patch.worst >= 0.0 && patch.corners[0] == a && patch.corners[1] == b && patch.corners[2] == c &&
    patch.corners[3] == d)
  {
    worst = patch.worst;
    if (worst > 0.0)
    {
      if (from) *from = patch.from;
      if (to) *to = patch.to;
    }
    return worst > limit;
  }
  // A point whose last closest triangle is no farther than the running maximum (or, for a
  // yes/no question, than the limit) cannot change the answer: the tree's minimum is at most
  // that triangle's distance.
  int* hints = &this->pointHint[static_cast<size_t>(i) * this->pointsPerQuad];
  const double skipBelow = decisionOnly ? limit : 0.0;
  Eigen::Vector3d closest, worstFrom = a, worstTo = a;
  for (int k = 0; k < this->pointsPerQuad; ++k)
  {
    const Eigen::Vector3d p = BilinearPoint(a, b, c, d, this->facePoints[k].first, this->facePoints[k].second);
    if (hints[k] >= 0)
    {
      const auto& t = this->surfaceTree.Corners(hints[k]);
      const double bound = std::sqrt((TriangleClosestPoint::ClosestOnTriangle(p, t[0], t[1], t[2]) - p).squaredNorm());
      if (bound <= worst || bound <= skipBelow) continue;
    }
    const double distance = std::sqrt(this->surfaceTree.Closest(p, closest, hints[k]));
    if (distance > worst)
    {
      worst = distance;
      worstFrom = p;
      worstTo = closest;
      if (worst > limit)
      {
        if (from) *from = p;
        if (to) *to = closest;
        return true;
      }
    }
  }
  // Points skipped below the limit may hide a larger value: only a full measurement is reused.
  if (!decisionOnly)
  {
    patch.corners = { a, b, c, d };
    patch.worst = worst;
    patch.from = worstFrom;
    patch.to = worstTo;
  }
  if (worst > 0.0)
  {
    if (from) *from = worstFrom;
    if (to) *to = worstTo;
  }
  return false;
}

double HexSurfaceFidelity::SampleDeviation(
  int i, double worst, Eigen::Vector3d* from, Eigen::Vector3d* to, double limit) const
{
  const Quad& q = this->boundary.quads[i];
  const std::vector<Eigen::Vector3d>& points = this->mesh.points;
  const Eigen::Vector3d centre = 0.25 * (points[q[0]] + points[q[1]] + points[q[2]] + points[q[3]]);
  for (int k = this->farOffsets[i]; k < this->farOffsets[i + 1]; ++k)
  {
    const Eigen::Vector3d& s = this->samples[this->farSamples[k]];
    const Eigen::Vector3d p = ClosestOnFan(s, points, q, centre);
    const double distance = std::sqrt((p - s).squaredNorm());
    if (distance > worst)
    {
      worst = distance;
      if (from) *from = p;
      if (to) *to = s;
      if (worst > limit) return worst;
    }
  }
  return worst;
}

bool HexSurfaceFidelity::DeviationWithin(int v, double allowed)
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k)
    if (this->QuadDeviation(around.ids[k], nullptr, nullptr, allowed, true) > allowed) return false;
  return true;
}

double HexSurfaceFidelity::CachedDeviation(int v) const
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  double worst = 0.0;
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k) worst = std::max(worst, this->bound[around.ids[k]]);
  return worst;
}

double HexSurfaceFidelity::ExactDeviation(int v)
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  double worst = 0.0;
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k)
  {
    this->bound[around.ids[k]] = this->QuadDeviation(around.ids[k]);
    worst = std::max(worst, this->bound[around.ids[k]]);
  }
  return worst;
}

double HexSurfaceFidelity::DeviationBefore(int v)
{
  const double cached = this->CachedDeviation(v);
  return cached <= this->tolerance ? cached : this->ExactDeviation(v);
}

bool HexSurfaceFidelity::WithinDeviation(int v, const Eigen::Vector3d& old, double before, double allowed)
{
  // A corner moving by d moves every point of its quads by at most d.
  if (before + (this->mesh.points[v] - old).norm() <= allowed) return true;
  return this->DeviationWithin(v, allowed);
}

bool HexSurfaceFidelity::SamplesWithin(int v, double allowed) const
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  const std::vector<Eigen::Vector3d>& points = this->mesh.points;
  const double allowedSquared = allowed * allowed;
  auto near = [&](const Eigen::Vector3d& s) {
    for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k)
    {
      const Quad& q = this->boundary.quads[around.ids[k]];
      const Eigen::Vector3d centre = 0.25 * (points[q[0]] + points[q[1]] + points[q[2]] + points[q[3]]);
      if ((ClosestOnFan(s, points, q, centre) - s).squaredNorm() <= allowedSquared) return true;
    }
    return false;
  };
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k)
  {
    const int quad = around.ids[k];
    for (int j = this->ownedOffsets[quad]; j < this->ownedOffsets[quad + 1]; ++j)
      if (!near(this->samples[this->ownedSamples[j]])) return false;
  }
  return true;
}

void HexSurfaceFidelity::RecordMove(int v, const Eigen::Vector3d& old)
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  const double d = (this->mesh.points[v] - old).norm();
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k) this->bound[around.ids[k]] += d;
}

double HexSurfaceFidelity::LargestDeviation(int v, double& mean, Eigen::Vector3d& gapFrom, Eigen::Vector3d& gapTo)
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  double largest = 0.0, sum = 0.0;
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k)
  {
    Eigen::Vector3d from = this->mesh.points[v], to = this->mesh.points[v];
    const double deviation = this->QuadDeviation(around.ids[k], &from, &to);
    sum += deviation;
    if (deviation > largest)
    {
      largest = deviation;
      gapFrom = from;
      gapTo = to;
    }
  }
  mean = sum / std::max(1, around.Count(v));
  return largest;
}

bool HexSurfaceFidelity::FittingScore(int v, double largestAllowed, double target, double& score, double& largest)
{
  const VertexAdjacency& around = this->boundary.vertexQuads;
  const int m = std::max(1, around.Count(v));
  const double margin = 1e-9 * this->tolerance;
  double deviation = 0.0, sum = 0.0;
  for (int k = around.offsets[v]; k < around.offsets[v + 1]; ++k)
  {
    // Smallest d with max(deviation, d) + 0.25 (sum + d) / m >= target.
    const double atCurrent = deviation + 0.25 * (sum + deviation) / m;
    const double scoreLimit =
      atCurrent >= target ? 4.0 * m * (target - deviation) - sum : (target - 0.25 * sum / m) / (1.0 + 0.25 / m);
    const double limit = std::min(largestAllowed, scoreLimit + margin);
    const double d = this->QuadDeviation(around.ids[k], nullptr, nullptr, limit);
    if (d > limit) return false;
    deviation = std::max(deviation, d);
    sum += d;
  }
  score = deviation + 0.25 * (sum / m);
  largest = deviation;
  return true;
}

} // namespace polycube
