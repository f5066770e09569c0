#include "TriangleClosestPoint.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace polycube
{

void TriangleClosestPoint::Build(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
{
  this->corners.clear();
  this->nodes.clear();
  this->order.clear();
  for (const auto& t : triangles)
  {
    this->corners.push_back({ points[t[0]], points[t[1]], points[t[2]] });
  }
  this->order.resize(this->corners.size());
  for (size_t i = 0; i < this->order.size(); ++i)
  {
    this->order[i] = static_cast<int>(i);
  }
  if (!this->corners.empty())
  {
    this->nodes.reserve(2 * this->corners.size());
    this->BuildNode(0, static_cast<int>(this->corners.size()));
  }
  // The leaves' triangles side by side, in tree order, for the queries; slot finds them by id.
  std::vector<std::array<Eigen::Vector3d, 3>> byId;
  byId.swap(this->corners);
  this->corners.resize(byId.size());
  this->slot.resize(byId.size());
  for (size_t i = 0; i < this->order.size(); ++i)
  {
    this->corners[i] = byId[this->order[i]];
    this->slot[this->order[i]] = static_cast<int>(i);
  }
}

int TriangleClosestPoint::BuildNode(int begin, int end)
{
  const int id = static_cast<int>(this->nodes.size());
  this->nodes.emplace_back();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (int i = begin; i < end; ++i)
  {
    for (const Eigen::Vector3d& p : this->corners[this->order[i]])
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  this->nodes[id].low = lo;
  this->nodes[id].high = hi;
  if (end - begin <= 4)
  {
    this->nodes[id].begin = begin;
    this->nodes[id].end = end;
    return id;
  }
  int axis = 0;
  const Eigen::Vector3d size = hi - lo;
  if (size[1] > size[axis]) axis = 1;
  if (size[2] > size[axis]) axis = 2;
  const int middle = (begin + end) / 2;
  std::nth_element(this->order.begin() + begin, this->order.begin() + middle, this->order.begin() + end, [&](int a, int b) {
    const auto& ta = this->corners[a];
    const auto& tb = this->corners[b];
    return ta[0][axis] + ta[1][axis] + ta[2][axis] < tb[0][axis] + tb[1][axis] + tb[2][axis];
  });
  const int left = this->BuildNode(begin, middle);
  const int right = this->BuildNode(middle, end);
  this->nodes[id].left = left;
  this->nodes[id].right = right;
  return id;
}

Eigen::Vector3d TriangleClosestPoint::ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  // Ericson, Real-Time Collision Detection, 5.1.5 (Voronoi regions of the triangle).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  if (!(std::abs(denom) < std::numeric_limits<double>::max()))
  {
    // Degenerate triangle: fall back to its edges.
    Eigen::Vector3d best = a;
    const Eigen::Vector3d* ends[3][2] = { { &a, &b }, { &b, &c }, { &c, &a } };
    for (const auto& e : ends)
    {
      const Eigen::Vector3d d = *e[1] - *e[0];
      const double len = d.squaredNorm();
      const double t = len > 0.0 ? std::clamp((p - *e[0]).dot(d) / len, 0.0, 1.0) : 0.0;
      const Eigen::Vector3d q = *e[0] + t * d;
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
  }
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double TriangleClosestPoint::Closest(const Eigen::Vector3d& p, Eigen::Vector3d& closest, int& triangle) const
{
  triangle = -1;
  double best = std::numeric_limits<double>::infinity();
  if (this->nodes.empty())
  {
    return best;
  }
  auto boxDistance = [&p](const Node& n) {
    const Eigen::Vector3d d = (n.low - p).cwiseMax(p - n.high).cwiseMax(0.0);
    return d.squaredNorm();
  };
  int stack[128];
  double stackDistance[128];
  int top = 0;
  stackDistance[top] = boxDistance(this->nodes[0]);
  stack[top++] = 0;
  while (top > 0)
  {
    --top;
    if (stackDistance[top] >= best)
    {
      continue;
    }
    const Node& n = this->nodes[stack[top]];
    if (n.left < 0)
    {
      for (int i = n.begin; i < n.end; ++i)
      {
        const auto& t = this->corners[i];
        const Eigen::Vector3d q = ClosestOnTriangle(p, t[0], t[1], t[2]);
        const double d = (q - p).squaredNorm();
        if (d < best)
        {
          best = d;
          closest = q;
          triangle = this->order[i];
        }
      }
      continue;
    }
    // Visit the nearer child first (pushed last).
    const double dl = boxDistance(this->nodes[n.left]), dr = boxDistance(this->nodes[n.right]);
    if (dl < dr)
    {
      stackDistance[top] = dr;
      stack[top++] = n.right;
      stackDistance[top] = dl;
      stack[top++] = n.left;
    }
    else
    {
      stackDistance[top] = dl;
      stack[top++] = n.left;
      stackDistance[top] = dr;
      stack[top++] = n.right;
    }
  }
  return best;
}

} // namespace polycube
