// Test shapes for the tetrahedralisation and polycube map tests and benchmarks: boundaries of
// voxel unions (exact polycubes, labeled by their face normals), smooth displacements of them,
// and a rounded box (a subdivided cube pushed onto the superellipsoid x^4 + y^4 + z^4 = 1).
#pragma once

#include "Labels.h"
#include "TriangleMesh.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <unordered_map>
#include <vector>

namespace polycube
{
namespace testshapes
{

struct LabeledSurface
{
  TriangleMesh mesh;       // outward, adjacency built
  std::vector<int> labels; // one per triangle
};

/// Boundary of a union of unit voxels [x,x+1]x[y,y+1]x[z,z+1] (coordinates in 0..15), every
/// unit face split into s x s squares of two triangles, labeled by the exact face normal.
inline LabeledSurface VoxelSurface(const std::vector<std::array<int, 3>>& voxels, int s)
{
  std::set<std::array<int, 3>> filled(voxels.begin(), voxels.end());
  std::unordered_map<int64_t, int> vertexOfKey;
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  std::vector<int> labels;
  auto vertex = [&](const std::array<int, 3>& g) {
    const int64_t key = (static_cast<int64_t>(g[0]) * 4096 + g[1]) * 4096 + g[2];
    const auto it = vertexOfKey.find(key);
    if (it != vertexOfKey.end())
    {
      return it->second;
    }
    points.emplace_back(double(g[0]) / s, double(g[1]) / s, double(g[2]) / s);
    vertexOfKey.emplace(key, static_cast<int>(points.size()) - 1);
    return static_cast<int>(points.size()) - 1;
  };
  for (const auto& v : filled)
  {
    for (int d = 0; d < 3; ++d)
    {
      for (int sign = -1; sign <= 1; sign += 2)
      {
        std::array<int, 3> n = v;
        n[d] += sign;
        if (filled.count(n))
        {
          continue;
        }
        const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
        const int plane = (v[d] + (sign > 0 ? 1 : 0)) * s;
        for (int i = 0; i < s; ++i)
        {
          for (int j = 0; j < s; ++j)
          {
            std::array<int, 4> q;
            const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
            for (int c = 0; c < 4; ++c)
            {
              std::array<int, 3> g;
              g[d] = plane;
              g[e1] = v[e1] * s + i + di[c];
              g[e2] = v[e2] * s + j + dj[c];
              q[c] = vertex(g);
            }
            // (e1, e2, d) is right-handed, so q0 q1 q2 turns counterclockwise seen from +d.
            if (sign > 0)
            {
              triangles.push_back({ q[0], q[1], q[2] });
              triangles.push_back({ q[0], q[2], q[3] });
            }
            else
            {
              triangles.push_back({ q[0], q[2], q[1] });
              triangles.push_back({ q[0], q[3], q[2] });
            }
            labels.push_back(MakeLabel(d, sign));
            labels.push_back(MakeLabel(d, sign));
          }
        }
      }
    }
  }
  LabeledSurface out;
  out.mesh.SetGeometry(points, triangles);
  out.mesh.BuildAdjacency();
  out.labels = labels;
  return out;
}

inline std::vector<std::array<int, 3>> CubeVoxels() { return { { 0, 0, 0 } }; }

/// Three voxels in an L: (0,0,0), (1,0,0), (0,1,0).
inline std::vector<std::array<int, 3>> LVoxels() { return { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }; }

/// A smooth, injective displacement (a bend about z plus sines, Lipschitz well below 1) of
/// every vertex; the labels stay.
inline void Displace(TriangleMesh& mesh, double amplitude)
{
  for (Vec3& p : mesh.MutablePoints())
  {
    const Vec3 q = p;
    const double bend = 0.25 * amplitude * q.x() * q.x();
    p.x() = q.x() + amplitude * 0.15 * std::sin(1.3 * q.y() + 0.7 * q.z());
    p.y() = q.y() + bend + amplitude * 0.10 * std::sin(1.1 * q.z() + 0.5 * q.x());
    p.z() = q.z() + amplitude * 0.12 * std::sin(0.9 * q.x() + 1.7 * q.y());
  }
  mesh.BuildAdjacency();
}

/// The cube [-1,1]^3 with n x n squares per face, every vertex scaled onto |x|^4+|y|^4+|z|^4 = 1,
/// labeled by the closest axis of each triangle's normal (6 charts, 8 corners).
inline LabeledSurface RoundedBox(int n)
{
  LabeledSurface box = VoxelSurface(CubeVoxels(), n);
  for (Vec3& p : box.mesh.MutablePoints())
  {
    p = 2.0 * p - Vec3(1.0, 1.0, 1.0);
    const double norm4 = std::pow(std::pow(p.x(), 4) + std::pow(p.y(), 4) + std::pow(p.z(), 4), 0.25);
    p /= norm4;
  }
  box.mesh.BuildAdjacency();
  for (int t = 0; t < box.mesh.NumberOfTriangles(); ++t)
  {
    box.labels[t] = ClosestLabel(box.mesh.TriangleNormal(t));
  }
  return box;
}

} // namespace testshapes
} // namespace polycube
