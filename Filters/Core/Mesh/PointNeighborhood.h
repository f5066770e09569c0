// PointNeighborhood: whether a point lies within a radius of any of a set of points, through a
// uniform grid of cells one radius wide (so a query looks at 27 cells, whatever the set's size).
// Used for the shape regions of the pipeline's retries (the corners of the hexes far from the
// surface, thousands of points, tested against every triangle).
#pragma once

#include "TriangleMesh.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace polycube
{

class PointNeighborhood
{
public:
  /// An empty set, or a radius <= 0, contains nothing.
  PointNeighborhood(const std::vector<Vec3>& points, double radius)
    : radius(radius)
  {
    if (!(radius > 0))
    {
      return;
    }
    for (const Vec3& p : points)
    {
      this->cells[Key(Cell(p, 0), Cell(p, 1), Cell(p, 2))].push_back(p);
    }
  }

  bool Contains(const Vec3& q) const
  {
    if (this->cells.empty())
    {
      return false;
    }
    const double r2 = this->radius * this->radius;
    const std::int64_t cx = Cell(q, 0), cy = Cell(q, 1), cz = Cell(q, 2);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz)
        {
          const auto it = this->cells.find(Key(cx + dx, cy + dy, cz + dz));
          if (it == this->cells.end())
          {
            continue;
          }
          for (const Vec3& p : it->second)
          {
            if ((q - p).squaredNorm() <= r2)
            {
              return true;
            }
          }
        }
    return false;
  }

private:
  std::int64_t Cell(const Vec3& p, int axis) const
  {
    return static_cast<std::int64_t>(std::floor(p[axis] / this->radius));
  }
  // 21 bits per axis: cells of one model never collide, as long as it spans fewer than
  // two million radii.
  static std::uint64_t Key(std::int64_t x, std::int64_t y, std::int64_t z)
  {
    const std::uint64_t mask = (1ULL << 21) - 1;
    return (static_cast<std::uint64_t>(x) & mask) | ((static_cast<std::uint64_t>(y) & mask) << 21) |
      ((static_cast<std::uint64_t>(z) & mask) << 42);
  }

  double radius;
  std::unordered_map<std::uint64_t, std::vector<Vec3>> cells;
};

} // namespace polycube
