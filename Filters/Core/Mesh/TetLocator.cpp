#include "TetLocator.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace polycube
{

void TetLocator::Build(const std::vector<Eigen::Vector3d>& points, const std::vector<Tet>& tets)
{
  this->tetIds.clear();
  this->origin.clear();
  this->inverse.clear();
  this->cellOffsets.clear();
  this->cellTets.clear();
  if (points.empty() || tets.empty())
  {
    this->dims = { 0, 0, 0 };
    return;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  // A cell edge near the mean tet size keeps a few tets per cell.
  double volume = 0.0;
  for (const Tet& t : tets)
  {
    volume += std::abs(TetMesh::SignedVolume(points, t));
  }
  const double meanEdge = std::cbrt(6.0 * std::sqrt(2.0) * volume / double(tets.size()));
  this->cellSize = std::max(1.5 * meanEdge, 1e-6 * diagonal);
  // Pad the box so points on it, within tolerance, fall inside the grid.
  this->low = lo - Eigen::Vector3d::Constant(1e-6 * diagonal + 1e-300);
  for (int d = 0; d < 3; ++d)
  {
    this->dims[d] = std::max(1, static_cast<int>(std::ceil((hi[d] - this->low[d] + 1e-6 * diagonal) / this->cellSize)));
  }
  // Cap the grid at ~8 cells per tet (degenerate inputs).
  while (static_cast<double>(this->dims[0]) * this->dims[1] * this->dims[2] > 8.0 * tets.size() + 64)
  {
    this->cellSize *= 1.25;
    for (int d = 0; d < 3; ++d)
    {
      this->dims[d] = std::max(1, static_cast<int>(std::ceil((hi[d] - this->low[d] + 1e-6 * diagonal) / this->cellSize)));
    }
  }
  const long long cells = static_cast<long long>(this->dims[0]) * this->dims[1] * this->dims[2];
  const double pad = 1e-6 * diagonal;
  std::vector<std::array<int, 6>> ranges;
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
  {
    const Tet& tet = tets[t];
    Eigen::Matrix3d m;
    m.col(0) = points[tet[1]] - points[tet[0]];
    m.col(1) = points[tet[2]] - points[tet[0]];
    m.col(2) = points[tet[3]] - points[tet[0]];
    const double det = m.determinant();
    if (!(det > 0.0))
    {
      continue;
    }
    this->tetIds.push_back(t);
    this->origin.push_back(points[tet[0]]);
    this->inverse.push_back(m.inverse());
    Eigen::Vector3d a = points[tet[0]], b = a;
    for (int k = 1; k < 4; ++k)
    {
      a = a.cwiseMin(points[tet[k]]);
      b = b.cwiseMax(points[tet[k]]);
    }
    std::array<int, 6> r;
    for (int d = 0; d < 3; ++d)
    {
      r[d] = std::clamp(static_cast<int>(std::floor((a[d] - pad - this->low[d]) / this->cellSize)), 0, this->dims[d] - 1);
      r[d + 3] = std::clamp(static_cast<int>(std::floor((b[d] + pad - this->low[d]) / this->cellSize)), 0, this->dims[d] - 1);
    }
    ranges.push_back(r);
  }
  this->cellOffsets.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<int> fill;
    if (pass == 1)
    {
      for (long long c = 0; c < cells; ++c)
      {
        this->cellOffsets[c + 1] += this->cellOffsets[c];
      }
      this->cellTets.resize(this->cellOffsets[cells]);
      fill.assign(this->cellOffsets.begin(), this->cellOffsets.end() - 1);
    }
    for (int t = 0; t < static_cast<int>(ranges.size()); ++t)
    {
      const std::array<int, 6>& r = ranges[t];
      for (int k = r[2]; k <= r[5]; ++k)
        for (int j = r[1]; j <= r[4]; ++j)
          for (int i = r[0]; i <= r[3]; ++i)
          {
            const long long c = this->CellIndex(i, j, k);
            if (pass == 0)
              ++this->cellOffsets[c + 1];
            else
              this->cellTets[fill[c]++] = t;
          }
    }
  }
}

int TetLocator::Locate(const Eigen::Vector3d& p, double tolerance, std::array<double, 4>& barycentric) const
{
  if (this->origin.empty())
  {
    return -1;
  }
  std::array<int, 3> c;
  for (int d = 0; d < 3; ++d)
  {
    const double x = (p[d] - this->low[d]) / this->cellSize;
    if (!(x >= 0.0) || x >= this->dims[d])
    {
      return -1;
    }
    c[d] = std::min(static_cast<int>(x), this->dims[d] - 1);
  }
  const long long cell = this->CellIndex(c[0], c[1], c[2]);
  int best = -1;
  double bestMin = -1e300;
  for (int i = this->cellOffsets[cell]; i < this->cellOffsets[cell + 1]; ++i)
  {
    const int t = this->cellTets[i];
    const Eigen::Vector3d l = this->inverse[t] * (p - this->origin[t]);
    const double b0 = 1.0 - l[0] - l[1] - l[2];
    const double m = std::min(std::min(b0, l[0]), std::min(l[1], l[2]));
    if (m > bestMin)
    {
      bestMin = m;
      best = t;
      barycentric = { b0, l[0], l[1], l[2] };
    }
  }
  if (best < 0 || bestMin < -tolerance)
  {
    return -1;
  }
  return this->tetIds[best];
}

} // namespace polycube
