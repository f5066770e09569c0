#include "AxisFrame.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace polycube
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The area vectors of the triangles (area times unit normal). The surface is not checked yet:
// triangles with a vertex index out of range, degenerate or not finite ones are left out.
std::vector<Vec3> AreaVectors(const TriangleMesh& surface)
{
  std::vector<Vec3> vectors;
  vectors.reserve(surface.NumberOfTriangles());
  const int n = surface.NumberOfPoints();
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = surface.Tri(t);
    if (std::any_of(tri.begin(), tri.end(), [n](int v) { return v < 0 || v >= n; })) continue;
    const Vec3 a = surface.TriangleAreaVector(t);
    if (a.allFinite() && a.squaredNorm() > 0.0) vectors.push_back(a);
  }
  return vectors;
}

// The area vectors summed per direction bin (a cube map of 16 x 16 cells per face): the energy
// of the sums is within a few per cent of the triangles' and costs the same at any triangle
// count, so the global sampling follows the shape, not the tessellation.
std::vector<Vec3> BinnedAreaVectors(const std::vector<Vec3>& vectors)
{
  constexpr int cells = 16;
  std::vector<Vec3> bins(6 * cells * cells, Vec3::Zero());
  for (const Vec3& a : vectors)
  {
    int axis = 0;
    for (int d = 1; d < 3; ++d)
      if (std::abs(a[d]) > std::abs(a[axis])) axis = d;
    const double major = std::abs(a[axis]);
    auto cell = [&](int d) {
      const double u = a[d] / major; // in [-1, 1]
      return std::clamp(static_cast<int>((u + 1.0) * 0.5 * cells), 0, cells - 1);
    };
    const int face = 2 * axis + (a[axis] < 0.0 ? 1 : 0);
    bins[(face * cells + cell((axis + 1) % 3)) * cells + cell((axis + 2) % 3)] += a;
  }
  bins.erase(std::remove_if(bins.begin(), bins.end(), [](const Vec3& b) { return b.squaredNorm() == 0.0; }), bins.end());
  return bins;
}

double TotalArea(const std::vector<Vec3>& vectors)
{
  double area = 0.0;
  for (const Vec3& a : vectors) area += a.norm();
  return area;
}

double SumOfL1(const std::vector<Vec3>& vectors, const Eigen::Matrix3d& rotation)
{
  double sum = 0.0;
  for (const Vec3& a : vectors) sum += (rotation * a).lpNorm<1>();
  return sum;
}

// Uniform rotations: the super-Fibonacci spirals (Alexa, "Super-Fibonacci Spirals: Fast,
// Low-Discrepancy Sampling of SO(3)", CVPR 2022). Deterministic, so is the frame.
std::vector<Eigen::Matrix3d> SampledRotations(int count)
{
  const double phi = std::sqrt(2.0);
  const double psi = 1.533751168755204288118041;
  std::vector<Eigen::Matrix3d> rotations;
  rotations.reserve(count);
  for (int i = 0; i < count; ++i)
  {
    const double s = i + 0.5;
    const double t = s / count;
    const double r = std::sqrt(t), rr = std::sqrt(1.0 - t);
    const double alpha = 2.0 * Pi * s / phi, beta = 2.0 * Pi * s / psi;
    const Eigen::Quaterniond q(rr * std::cos(beta), r * std::sin(alpha), r * std::cos(alpha), rr * std::sin(beta));
    rotations.push_back(q.normalized().toRotationMatrix());
  }
  return rotations;
}

// A pattern search over small rotations about the three axes, step halved down to `finest`
// radians: the L1 energy has kinks where a face turns parallel to an axis, so no gradient.
Eigen::Matrix3d Refine(const std::vector<Vec3>& vectors, Eigen::Matrix3d rotation, double step, double finest)
{
  double energy = SumOfL1(vectors, rotation);
  while (step >= finest)
  {
    bool improved = false;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (const double sign : { 1.0, -1.0 })
      {
        const Eigen::Matrix3d trial = Eigen::AngleAxisd(sign * step, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * rotation;
        const double e = SumOfL1(vectors, trial);
        if (e < energy)
        {
          energy = e;
          rotation = trial;
          improved = true;
        }
      }
    }
    if (!improved) step *= 0.5;
  }
  return rotation;
}

// Of the rotations S * rotation, S a rotation of the cube (a signed permutation with
// determinant 1, which leaves the energy unchanged), the one closest to the identity.
Eigen::Matrix3d ClosestToIdentity(const Eigen::Matrix3d& rotation)
{
  static const std::array<std::array<int, 3>, 6> permutations = { { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } } };
  Eigen::Matrix3d best = rotation;
  double bestTrace = -1e300;
  for (const auto& p : permutations)
  {
    for (int signs = 0; signs < 8; ++signs)
    {
      Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
      for (int row = 0; row < 3; ++row) s(row, p[row]) = (signs >> row) & 1 ? -1.0 : 1.0;
      if (s.determinant() < 0.0) continue;
      const Eigen::Matrix3d candidate = s * rotation;
      if (candidate.trace() > bestTrace + 1e-12)
      {
        bestTrace = candidate.trace();
        best = candidate;
      }
    }
  }
  return best;
}

double AngleDegrees(const Eigen::Matrix3d& rotation)
{
  return std::acos(std::clamp((rotation.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / Pi;
}
} // namespace

void TurnPoints(const Eigen::Matrix3d& rotation, std::vector<Vec3>& points)
{
  for (Vec3& p : points) p = rotation * p;
}

double AxisFrame::Energy(const TriangleMesh& surface, const Eigen::Matrix3d& rotation)
{
  const std::vector<Vec3> vectors = AreaVectors(surface);
  const double area = TotalArea(vectors);
  return area > 0.0 ? SumOfL1(vectors, rotation) / area : 0.0;
}

AxisFrameResult AxisFrame::Find(const TriangleMesh& surface) const
{
  AxisFrameResult result;
  const std::vector<Vec3> vectors = AreaVectors(surface);
  const double area = TotalArea(vectors);
  if (vectors.empty() || !(area > 0.0))
  {
    return result;
  }
  result.givenEnergy = SumOfL1(vectors, Eigen::Matrix3d::Identity()) / area;
  result.bestEnergy = result.givenEnergy;

  // Sample on the binned normals, refine the best few there, then the best of them on the
  // triangles themselves. The given frame competes too.
  const std::vector<Vec3> bins = BinnedAreaVectors(vectors);
  const std::vector<Eigen::Matrix3d> samples = SampledRotations(std::max(1, this->options.samples));
  std::vector<std::pair<double, int>> ranked;
  ranked.reserve(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) ranked.push_back({ SumOfL1(bins, samples[i]), static_cast<int>(i) });
  const size_t starts = std::min<size_t>(8, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + starts, ranked.end());
  // The spacing of the samples is about 0.2 rad; the bins are about 0.1 rad wide.
  Eigen::Matrix3d coarse = Eigen::Matrix3d::Identity();
  double coarseEnergy = SumOfL1(bins, coarse);
  for (size_t k = 0; k < starts; ++k)
  {
    const Eigen::Matrix3d refined = Refine(bins, samples[ranked[k].second], 0.1, 1e-3);
    const double e = SumOfL1(bins, refined);
    if (e < coarseEnergy)
    {
      coarseEnergy = e;
      coarse = refined;
    }
  }
  const Eigen::Matrix3d best = ClosestToIdentity(Refine(vectors, coarse, 0.05, 1e-6));
  const double bestEnergy = SumOfL1(vectors, best) / area;
  if (bestEnergy < result.bestEnergy)
  {
    result.bestEnergy = bestEnergy;
    result.angleDegrees = AngleDegrees(best);
    if (result.givenEnergy > (1.0 + this->options.keepTolerance) * bestEnergy)
    {
      result.rotation = best;
      result.turned = true;
    }
  }
  return result;
}

} // namespace polycube
