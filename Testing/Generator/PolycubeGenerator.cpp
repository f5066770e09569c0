#include "PolycubeGenerator.h"

#include "Labels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>

namespace polycube
{
namespace testing
{

namespace
{

bool Fail(std::string* reason, const std::string& text)
{
  if (reason)
  {
    *reason = text;
  }
  return false;
}

std::string VoxelText(const Voxel& p)
{
  return "(" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + ")";
}

/// A boundary unit square: its corners counter-clockwise seen from outside (along `label`),
/// as grid vertex ids, and its edges (edge k joins corner k and k+1).
struct Square
{
  int label;
  std::array<int, 4> vertex;
  std::array<int, 4> edge;
};

/// Dense index over the padded bounding box of the voxels.
struct Box
{
  Voxel origin{};
  std::array<int, 3> size{};
  int Index(const Voxel& p) const
  {
    return ((p[2] - this->origin[2]) * this->size[1] + (p[1] - this->origin[1])) * this->size[0] +
      (p[0] - this->origin[0]);
  }
  int Count() const { return this->size[0] * this->size[1] * this->size[2]; }
};

int Dot(const Voxel& a, const Voxel& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Voxel Sub(const Voxel& a, const Voxel& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Voxel Cross(const Voxel& a, const Voxel& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Voxel LabelVector(int label)
{
  Voxel d{ 0, 0, 0 };
  d[LabelAxis(label)] = LabelSign(label);
  return d;
}

/// Portable uniform double in [0,1): std::mt19937's output sequence is fixed by the standard,
/// the distributions are not.
double Uniform(std::mt19937& rng)
{
  return static_cast<double>(rng()) / 4294967296.0;
}

} // namespace

bool MakeVoxelPolycube(const std::vector<Voxel>& voxelsIn, int subdivisions, ExactPolycube& out,
  std::string* reason)
{
  out = ExactPolycube();
  if (voxelsIn.empty())
  {
    return Fail(reason, "no voxels");
  }
  if (subdivisions < 1)
  {
    return Fail(reason, "subdivisions must be at least 1");
  }

  // Occupancy over the bounding box padded by one cell, so every neighbour lookup is in range.
  Voxel lo = voxelsIn[0], hi = voxelsIn[0];
  for (const Voxel& v : voxelsIn)
  {
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], v[d]);
      hi[d] = std::max(hi[d], v[d]);
    }
  }
  Box cells;
  Box points; // grid points of the same padded box
  for (int d = 0; d < 3; ++d)
  {
    cells.origin[d] = lo[d] - 1;
    cells.size[d] = hi[d] - lo[d] + 3;
    points.origin[d] = cells.origin[d];
    points.size[d] = cells.size[d] + 1;
  }
  // Fine grid points are packed into 21 bits per axis for welding.
  for (int d = 0; d < 3; ++d)
  {
    if (static_cast<long long>(points.size[d]) * subdivisions >= (1 << 21))
    {
      return Fail(reason, "the voxels span too large a box for this subdivision");
    }
  }
  std::vector<char> occupied(cells.Count(), 0);
  std::vector<Voxel> voxels;
  voxels.reserve(voxelsIn.size());
  for (const Voxel& v : voxelsIn)
  {
    char& o = occupied[cells.Index(v)];
    if (!o)
    {
      o = 1;
      voxels.push_back(v);
    }
  }

  // Boundary squares, grid vertices and unit edges. An edge is keyed by its lower end point and
  // its axis.
  std::vector<int> pointVertex(points.Count(), -1);
  std::vector<int> edgeId(3 * static_cast<size_t>(points.Count()), -1);
  std::vector<Voxel>& gridPoints = out.gridPoints;
  std::vector<Square> squares;
  std::vector<std::array<int, 2>> edgeSquares; // the two squares at each edge
  std::vector<std::array<int, 2>> edgeEnds;    // grid vertices
  std::vector<int> edgeCount;
  auto vertexOf = [&](const Voxel& p) {
    int& id = pointVertex[points.Index(p)];
    if (id < 0)
    {
      id = static_cast<int>(gridPoints.size());
      gridPoints.push_back(p);
    }
    return id;
  };
  for (const Voxel& v : voxels)
  {
    for (int label = 0; label < NumberOfLabels; ++label)
    {
      const int a = LabelAxis(label);
      const int sign = LabelSign(label);
      Voxel n = v;
      n[a] += sign;
      if (occupied[cells.Index(n)])
      {
        continue;
      }
      // In-plane axes e1, e2 with e1 x e2 = outward normal, so corners o, o+e1, o+e1+e2, o+e2
      // run counter-clockwise seen from outside.
      int e1 = (a + 1) % 3, e2 = (a + 2) % 3;
      if (sign < 0)
      {
        std::swap(e1, e2);
      }
      Voxel o = v;
      if (sign > 0)
      {
        o[a] += 1;
      }
      std::array<Voxel, 4> c = { o, o, o, o };
      c[1][e1] += 1;
      c[2][e1] += 1;
      c[2][e2] += 1;
      c[3][e2] += 1;
      Square sq;
      sq.label = label;
      const int s = static_cast<int>(squares.size());
      for (int k = 0; k < 4; ++k)
      {
        sq.vertex[k] = vertexOf(c[k]);
      }
      for (int k = 0; k < 4; ++k)
      {
        const Voxel& p = c[k];
        const Voxel& q = c[(k + 1) % 4];
        int axis = 0;
        while (p[axis] == q[axis])
        {
          ++axis;
        }
        const Voxel& low = p[axis] < q[axis] ? p : q;
        int& id = edgeId[3 * static_cast<size_t>(points.Index(low)) + axis];
        if (id < 0)
        {
          id = static_cast<int>(edgeSquares.size());
          edgeSquares.push_back({ -1, -1 });
          edgeEnds.push_back({ sq.vertex[k], sq.vertex[(k + 1) % 4] });
          edgeCount.push_back(0);
        }
        if (edgeCount[id] >= 2)
        {
          return Fail(reason,
            "non-manifold: four boundary squares meet along the edge from " + VoxelText(p) + " to " +
              VoxelText(q) + " (two voxels touch only along an edge)");
        }
        edgeSquares[id][edgeCount[id]++] = s;
        sq.edge[k] = id;
      }
      squares.push_back(sq);
    }
  }
  const int nv = static_cast<int>(gridPoints.size());
  const int ne = static_cast<int>(edgeSquares.size());
  const int ns = static_cast<int>(squares.size());
  for (int e = 0; e < ne; ++e)
  {
    if (edgeCount[e] != 2)
    {
      return Fail(reason, "internal: an edge of the voxel boundary has one square");
    }
  }
  auto across = [&](int s, int k) {
    const std::array<int, 2>& es = edgeSquares[squares[s].edge[k]];
    return es[0] == s ? es[1] : es[0];
  };
  auto localIndex = [&](int s, int v) {
    const std::array<int, 4>& q = squares[s].vertex;
    return q[0] == v ? 0 : (q[1] == v ? 1 : (q[2] == v ? 2 : (q[3] == v ? 3 : -1)));
  };

  // Squares around each vertex, and the manifold check: they must form a single fan.
  std::vector<int> vertexSquareCount(nv, 0);
  std::vector<int> vertexFirstSquare(nv, -1);
  for (int s = 0; s < ns; ++s)
  {
    for (int v : squares[s].vertex)
    {
      ++vertexSquareCount[v];
      vertexFirstSquare[v] = s;
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    // Rotate around v: leave square s through its edge starting at v.
    int s = vertexFirstSquare[v];
    int fan = 0;
    do
    {
      const int m = localIndex(s, v);
      s = across(s, m);
      ++fan;
    } while (s != vertexFirstSquare[v] && fan <= vertexSquareCount[v]);
    if (fan != vertexSquareCount[v])
    {
      return Fail(reason,
        "non-manifold: the boundary squares at vertex " + VoxelText(gridPoints[v]) +
          " form more than one fan (voxels touch only at that vertex)");
    }
  }

  // One connected boundary (no cavity, no separate pieces); Euler characteristic gives genus.
  {
    std::vector<char> seen(ns, 0);
    std::vector<int> stack = { 0 };
    seen[0] = 1;
    int reached = 1;
    while (!stack.empty())
    {
      const int s = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k)
      {
        const int t = across(s, k);
        if (!seen[t])
        {
          seen[t] = 1;
          ++reached;
          stack.push_back(t);
        }
      }
    }
    if (reached != ns)
    {
      return Fail(reason, "the boundary is not connected (separate pieces or an enclosed cavity)");
    }
  }
  PolycubeTruth& truth = out.truth;
  const int euler = nv - ne + ns;
  if (euler > 2 || euler % 2 != 0)
  {
    return Fail(reason, "internal: odd or too large Euler characteristic " + std::to_string(euler));
  }
  truth.genus = (2 - euler) / 2;
  truth.numberOfGridVertices = nv;
  truth.numberOfGridEdges = ne;
  truth.numberOfSquares = ns;

  // Creases and corners.
  std::vector<int> crease(nv, 0);
  for (int e = 0; e < ne; ++e)
  {
    if (squares[edgeSquares[e][0]].label != squares[edgeSquares[e][1]].label)
    {
      ++crease[edgeEnds[e][0]];
      ++crease[edgeEnds[e][1]];
      ++truth.numberOfCreaseEdges;
    }
  }
  std::vector<char> isCorner(nv, 0);
  truth.nVByValence.assign(13, 0);
  for (int v = 0; v < nv; ++v)
  {
    const int k = vertexSquareCount[v];
    if (crease[v] >= 3)
    {
      isCorner[v] = 1;
      ++truth.nVByValence[k];
      truth.nV3 += k == 3;
      truth.nV5 += k == 5;
      if (k == 6)
      {
        ++truth.nV6;
        ++truth.nV6ByConnectivity[crease[v]];
      }
      truth.cornerVertices.push_back(v);
    }
    else if (k != 4)
    {
      return Fail(reason,
        "internal: vertex " + VoxelText(gridPoints[v]) + " has " + std::to_string(k) +
          " squares but only " + std::to_string(crease[v]) + " crease edges");
    }
  }

  // Charts: flood fill across edges between squares of one label (such squares are coplanar).
  std::vector<int> squareChart(ns, -1);
  {
    std::vector<int> stack;
    for (int seed = 0; seed < ns; ++seed)
    {
      if (squareChart[seed] >= 0)
      {
        continue;
      }
      const int chart = truth.numberOfCharts++;
      truth.chartLabel.push_back(squares[seed].label);
      squareChart[seed] = chart;
      stack.assign(1, seed);
      while (!stack.empty())
      {
        const int s = stack.back();
        stack.pop_back();
        for (int k = 0; k < 4; ++k)
        {
          const int t = across(s, k);
          if (squareChart[t] < 0 && squares[t].label == squares[s].label)
          {
            squareChart[t] = chart;
            stack.push_back(t);
          }
        }
      }
    }
  }

  // Loops: walk boundary half-edges (square s, edge k) with the chart on the left. At the end
  // vertex, rotate through the chart's squares of this sector to the next boundary edge; the
  // squares passed must equal the turn's T index (an independent check of the walk).
  {
    std::vector<char> visited(4 * static_cast<size_t>(ns), 0);
    for (int s0 = 0; s0 < ns; ++s0)
    {
      for (int k0 = 0; k0 < 4; ++k0)
      {
        if (visited[4 * s0 + k0] || squareChart[across(s0, k0)] == squareChart[s0])
        {
          continue;
        }
        const int loopId = static_cast<int>(truth.loops.size());
        LoopTruth loop;
        loop.chart = squareChart[s0];
        loop.label = squares[s0].label;
        loop.delta = 0;
        const Voxel normal = LabelVector(loop.label);
        long long twiceArea = 0;
        int s = s0, k = k0;
        do
        {
          visited[4 * s + k] = 1;
          ++loop.length;
          const int a = squares[s].vertex[k];
          const int v = squares[s].vertex[(k + 1) % 4];
          twiceArea += Dot(Cross(gridPoints[a], gridPoints[v]), normal);
          int cs = s, cm = (k + 1) % 4, sector = 1;
          while (squareChart[across(cs, cm)] == loop.chart)
          {
            cs = across(cs, cm);
            cm = localIndex(cs, v);
            if (++sector > 4)
            {
              return Fail(reason, "internal: a chart sector with more than four squares");
            }
          }
          const int w = squares[cs].vertex[(cm + 1) % 4];
          const Voxel d1 = Sub(gridPoints[v], gridPoints[a]);
          const Voxel d2 = Sub(gridPoints[w], gridPoints[v]);
          const int turn = Dot(Cross(d1, d2), normal);
          const int t = turn > 0 ? 1 : (turn < 0 ? 3 : (Dot(d1, d2) > 0 ? 2 : 4));
          if (t != sector)
          {
            return Fail(reason,
              "internal: the loop turn at " + VoxelText(gridPoints[v]) + " (T" + std::to_string(t) +
                ") disagrees with its sector of " + std::to_string(sector) + " squares");
          }
          if (isCorner[v])
          {
            ++loop.nT[t];
            truth.passages.push_back({ v, loop.chart, loopId, t });
          }
          else if (t != 2)
          {
            return Fail(reason,
              "internal: the loop turns at " + VoxelText(gridPoints[v]) + ", which is no corner");
          }
          s = cs;
          k = cm;
        } while (s != s0 || k != k0);
        if (twiceArea == 0)
        {
          return Fail(reason, "internal: a boundary loop encloses no area");
        }
        loop.delta = twiceArea > 0 ? 1 : -1;
        truth.loops.push_back(loop);
      }
    }
  }

  // The triangle mesh: grid vertices first, then the subdivision points, welded on the
  // 1/subdivisions grid.
  const int sub = subdivisions;
  std::vector<Vec3> meshPoints;
  std::vector<Triangle> triangles;
  meshPoints.reserve(static_cast<size_t>(ns) * sub * sub + nv);
  triangles.reserve(2 * static_cast<size_t>(ns) * sub * sub);
  std::unordered_map<std::uint64_t, int> fineVertex;
  auto fineKey = [&](const Voxel& fine) {
    std::uint64_t key = 0;
    for (int d = 0; d < 3; ++d)
    {
      key = (key << 21) | static_cast<std::uint64_t>(fine[d] - sub * points.origin[d]);
    }
    return key;
  };
  auto fineVertexOf = [&](const Voxel& fine) {
    auto [it, inserted] = fineVertex.emplace(fineKey(fine), static_cast<int>(meshPoints.size()));
    if (inserted)
    {
      meshPoints.emplace_back(
        static_cast<double>(fine[0]) / sub, static_cast<double>(fine[1]) / sub, static_cast<double>(fine[2]) / sub);
    }
    return it->second;
  };
  for (const Voxel& p : gridPoints)
  {
    fineVertexOf({ sub * p[0], sub * p[1], sub * p[2] });
  }
  std::vector<int> grid((sub + 1) * (sub + 1));
  for (int s = 0; s < ns; ++s)
  {
    const Voxel& o = gridPoints[squares[s].vertex[0]];
    const Voxel e1 = Sub(gridPoints[squares[s].vertex[1]], o);
    const Voxel e2 = Sub(gridPoints[squares[s].vertex[3]], o);
    for (int j = 0; j <= sub; ++j)
    {
      for (int i = 0; i <= sub; ++i)
      {
        Voxel f;
        for (int d = 0; d < 3; ++d)
        {
          f[d] = sub * o[d] + i * e1[d] + j * e2[d];
        }
        grid[j * (sub + 1) + i] = fineVertexOf(f);
      }
    }
    for (int j = 0; j < sub; ++j)
    {
      for (int i = 0; i < sub; ++i)
      {
        const int q00 = grid[j * (sub + 1) + i], q10 = grid[j * (sub + 1) + i + 1];
        const int q11 = grid[(j + 1) * (sub + 1) + i + 1], q01 = grid[(j + 1) * (sub + 1) + i];
        triangles.push_back({ q00, q10, q11 });
        triangles.push_back({ q00, q11, q01 });
        out.labels.push_back(squares[s].label);
        out.labels.push_back(squares[s].label);
        truth.triangleChart.push_back(squareChart[s]);
        truth.triangleChart.push_back(squareChart[s]);
      }
    }
  }
  const int meshVertices = static_cast<int>(meshPoints.size());
  out.mesh.SetGeometry(std::move(meshPoints), std::move(triangles));
  out.mesh.BuildAdjacency();
  for (int e = 0; e < out.mesh.NumberOfEdges(); ++e)
  {
    if (out.mesh.EdgeValence(e) != 2)
    {
      return Fail(reason, "internal: the triangle mesh has an edge of valence " +
          std::to_string(out.mesh.EdgeValence(e)));
    }
  }
  truth.cornerType.assign(meshVertices, 0);
  truth.cornerConnectivity.assign(meshVertices, 0);
  for (int v : truth.cornerVertices)
  {
    // Grid vertex v is mesh vertex v (inserted first).
    truth.cornerType[v] = vertexSquareCount[v];
    truth.cornerConnectivity[v] = crease[v];
  }
  return true;
}

std::vector<Voxel> RandomVoxelUnion(unsigned seed, int voxelCount, int extent)
{
  std::vector<Voxel> voxels;
  if (extent < 1 || voxelCount < 1)
  {
    return voxels;
  }
  voxelCount = std::min(voxelCount, extent * extent * extent);
  std::mt19937 rng(seed);
  std::vector<char> occupied(static_cast<size_t>(extent) * extent * extent, 0);
  auto index = [extent](const Voxel& v) { return (v[2] * extent + v[1]) * extent + v[0]; };
  const Voxel start = { extent / 2, extent / 2, extent / 2 };
  voxels.push_back(start);
  occupied[index(start)] = 1;
  while (static_cast<int>(voxels.size()) < voxelCount)
  {
    Voxel v = voxels[rng() % voxels.size()];
    const int label = static_cast<int>(rng() % 6);
    v[LabelAxis(label)] += LabelSign(label);
    if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] >= extent || v[1] >= extent || v[2] >= extent ||
      occupied[index(v)])
    {
      continue;
    }
    occupied[index(v)] = 1;
    voxels.push_back(v);
  }
  return voxels;
}

std::vector<Voxel> RandomTunnelledBlock(unsigned seed, int extent, int tunnelCount, int bumpCount)
{
  std::vector<Voxel> voxels;
  if (extent < 3)
  {
    return voxels;
  }
  std::mt19937 rng(seed);
  std::array<int, 3> size;
  for (int& s : size)
  {
    s = 3 + static_cast<int>(rng() % static_cast<unsigned>(extent - 2));
  }
  // Occupancy with a margin of one cell around the block for the bumps.
  const std::array<int, 3> dims = { size[0] + 2, size[1] + 2, size[2] + 2 };
  auto index = [&dims](const Voxel& v) { return ((v[2] + 1) * dims[1] + (v[1] + 1)) * dims[0] + (v[0] + 1); };
  std::vector<char> occupied(static_cast<size_t>(dims[0]) * dims[1] * dims[2], 0);
  for (int z = 0; z < size[2]; ++z)
  {
    for (int y = 0; y < size[1]; ++y)
    {
      for (int x = 0; x < size[0]; ++x)
      {
        occupied[index({ x, y, z })] = 1;
      }
    }
  }
  for (int t = 0; t < tunnelCount; ++t)
  {
    const int axis = static_cast<int>(rng() % 3);
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    Voxel v{ 0, 0, 0 };
    v[a] = 1 + static_cast<int>(rng() % static_cast<unsigned>(size[a] - 2));
    v[b] = 1 + static_cast<int>(rng() % static_cast<unsigned>(size[b] - 2));
    for (v[axis] = 0; v[axis] < size[axis]; ++v[axis])
    {
      occupied[index(v)] = 0;
    }
  }
  for (int z = 0; z < size[2]; ++z)
  {
    for (int y = 0; y < size[1]; ++y)
    {
      for (int x = 0; x < size[0]; ++x)
      {
        if (occupied[index({ x, y, z })])
        {
          voxels.push_back({ x, y, z });
        }
      }
    }
  }
  for (int k = 0; k < bumpCount && !voxels.empty(); ++k)
  {
    Voxel v = voxels[rng() % voxels.size()];
    const int label = static_cast<int>(rng() % 6);
    v[LabelAxis(label)] += LabelSign(label);
    // Bumps stay within the margin; a bump into a tunnel is fine too.
    bool inside = true;
    for (int d = 0; d < 3; ++d)
    {
      inside = inside && v[d] >= -1 && v[d] <= size[d];
    }
    if (inside && !occupied[index(v)])
    {
      occupied[index(v)] = 1;
      voxels.push_back(v);
    }
  }
  return voxels;
}

void DisplaceSmoothly(TriangleMesh& mesh, double amplitude, unsigned seed)
{
  constexpr int terms = 3;
  constexpr double maxWaveNumber = 1.2;
  constexpr double minWaveNumber = 0.4;
  constexpr double pi = 3.14159265358979323846;
  struct Wave
  {
    Vec3 k;
    double phase;
    double weight;
  };
  std::mt19937 rng(seed);
  std::array<std::array<Wave, terms>, 3> waves;
  // Per axis the weights sum to amplitude / sqrt(3), so the displacement vector's length is at
  // most amplitude, and each axis' gradient at most maxWaveNumber * amplitude / sqrt(3).
  for (auto& axisWaves : waves)
  {
    double total = 0;
    for (Wave& w : axisWaves)
    {
      Vec3 dir(2 * Uniform(rng) - 1, 2 * Uniform(rng) - 1, 2 * Uniform(rng) - 1);
      if (dir.norm() < 1e-3)
      {
        dir = Vec3(1, 0, 0);
      }
      w.k = dir.normalized() * (minWaveNumber + (maxWaveNumber - minWaveNumber) * Uniform(rng));
      w.phase = 2 * pi * Uniform(rng);
      w.weight = 0.2 + Uniform(rng);
      total += w.weight;
    }
    for (Wave& w : axisWaves)
    {
      w.weight *= amplitude / std::sqrt(3.0) / total;
    }
  }
  for (Vec3& p : mesh.MutablePoints())
  {
    Vec3 d = Vec3::Zero();
    for (int axis = 0; axis < 3; ++axis)
    {
      for (const Wave& w : waves[axis])
      {
        d[axis] += w.weight * std::sin(w.k.dot(p) + w.phase);
      }
    }
    p += d;
  }
}

namespace shapes
{

std::vector<Voxel> Cube(int n)
{
  std::vector<Voxel> v;
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x)
      {
        v.push_back({ x, y, z });
      }
    }
  }
  return v;
}

std::vector<Voxel> LShape()
{
  return { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
}

std::vector<Voxel> Plus()
{
  return { { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 2, 1, 0 }, { 1, 2, 0 } };
}

std::vector<Voxel> Staircase()
{
  std::vector<Voxel> v;
  for (int x = 0; x < 3; ++x)
  {
    for (int z = 0; z < 3 - x; ++z)
    {
      for (int y = 0; y < 2; ++y)
      {
        v.push_back({ x, y, z });
      }
    }
  }
  return v;
}

std::vector<Voxel> Ring()
{
  std::vector<Voxel> v;
  for (int y = 0; y < 3; ++y)
  {
    for (int x = 0; x < 3; ++x)
    {
      if (x != 1 || y != 1)
      {
        v.push_back({ x, y, 0 });
      }
    }
  }
  return v;
}

std::vector<Voxel> DoubleRing()
{
  std::vector<Voxel> v;
  for (int y = 0; y < 3; ++y)
  {
    for (int x = 0; x < 5; ++x)
    {
      if (y != 1 || (x != 1 && x != 3))
      {
        v.push_back({ x, y, 0 });
      }
    }
  }
  return v;
}

std::vector<Voxel> CubeWithTunnel()
{
  std::vector<Voxel> v;
  for (const Voxel& c : Cube(3))
  {
    if (c[0] != 1 || c[1] != 1)
    {
      v.push_back(c);
    }
  }
  return v;
}

std::vector<Voxel> SixConnectedV6()
{
  return { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
}

std::vector<Voxel> FourConnectedV6()
{
  return { { 0, 0, 0 }, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 0, 0 } };
}

} // namespace shapes

TriangleMesh CombineShells(const TriangleMesh& outer, const TriangleMesh& inner, bool keepInnerOrientation, const Vec3& offset)
{
  std::vector<Vec3> points = outer.Points();
  std::vector<Triangle> triangles = outer.Triangles();
  const int first = static_cast<int>(points.size());
  for (const Vec3& p : inner.Points())
  {
    points.push_back(p + offset);
  }
  for (Triangle t : inner.Triangles())
  {
    if (!keepInnerOrientation)
    {
      std::swap(t[1], t[2]);
    }
    triangles.push_back({ t[0] + first, t[1] + first, t[2] + first });
  }
  TriangleMesh mesh;
  mesh.SetGeometry(std::move(points), std::move(triangles));
  mesh.BuildAdjacency();
  return mesh;
}

} // namespace testing

} // namespace polycube
