#include "ValidityChecker.h"

#include "Labels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace polycube
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double HalfPi = 0.5 * Pi;

/// The sector angle rounded to a multiple of pi/2, clamped to T1..T4.
int RoundedT(double angle)
{
  const long t = std::lround(angle / HalfPi);
  return static_cast<int>(std::min(4L, std::max(1L, t)));
}

Eigen::Vector3i IntDirection(int label)
{
  Eigen::Vector3i d = Eigen::Vector3i::Zero();
  d[LabelAxis(label)] = LabelSign(label);
  return d;
}

/// Collects messages of one kind, keeping at most `cap` and counting the rest.
class MessageSink
{
public:
  MessageSink(std::vector<std::string>& out, int cap) : out(out), cap(cap) {}
  ~MessageSink()
  {
    if (this->dropped > 0)
    {
      this->out.push_back("... and " + std::to_string(this->dropped) + " more of the same kind");
    }
  }
  /// True while there is room; otherwise counts the message as dropped.
  bool Wants()
  {
    if (this->kept < this->cap)
    {
      return true;
    }
    ++this->dropped;
    return false;
  }
  void Add(const std::string& message)
  {
    this->out.push_back(message);
    ++this->kept;
  }

private:
  std::vector<std::string>& out;
  int cap;
  int kept = 0;
  int dropped = 0;
};
} // namespace

const ValidityReport& ValidityChecker::Evaluate(const TriangleMesh& mesh, const std::vector<int>& labels)
{
  ValidityReport& r = this->report;
  r.failures.clear();
  const int nt = mesh.NumberOfTriangles();

  // Out-of-range (or missing) labels become -1: they form charts of their own and every corner
  // touching them is an error vertex, so nothing downstream indexes a table with them.
  this->labelBuffer.resize(nt);
  this->labelCount = labels.size();
  this->firstInvalidTriangle = -1;
  r.nInvalidLabels = labels.size() > static_cast<size_t>(nt) ? static_cast<int>(labels.size() - nt) : 0;
  for (int t = 0; t < nt; ++t)
  {
    int label = t < static_cast<int>(labels.size()) ? labels[t] : -1;
    if (!IsValidLabel(label))
    {
      if (this->firstInvalidTriangle < 0)
      {
        this->firstInvalidTriangle = t;
        this->firstInvalidValue = label;
      }
      ++r.nInvalidLabels;
      label = -1;
    }
    this->labelBuffer[t] = label;
  }
  r.labelsValid = r.nInvalidLabels == 0;

  if (!mesh.HasAdjacency() || nt == 0)
  {
    this->ResetForUnusableMesh(mesh);
    return r;
  }

  ComputeCharts(mesh, this->labelBuffer, r.charts);
  r.numberOfCharts = r.charts.NumberOfCharts();
  // Coordinate steps below this are "no progress" when looking for turning points.
  this->zeroLength = 1e-12 * mesh.BoundingBoxDiagonal();

  this->BuildSectors(mesh);
  this->BuildLoops(mesh);
  this->BuildPolycubeEdges(mesh);
  this->Summarize(mesh);
  if (this->options.describeFailures)
  {
    this->Describe();
  }
  return r;
}

void ValidityChecker::ResetForUnusableMesh(const TriangleMesh& mesh)
{
  ValidityReport& r = this->report;
  const int nv = mesh.NumberOfPoints();
  r.charts = ChartSet();
  r.chartNeighbors.clear();
  r.chartLoopCount.clear();
  r.chartGenus.clear();
  r.cornerType.assign(nv, 0);
  r.cornerConnectivity.assign(nv, 0);
  r.turningPoint.assign(nv, 0);
  r.edgePolycubeEdge.clear();
  r.loops.clear();
  r.nV3 = r.nV5 = r.nV6 = 0;
  r.nV6ByConnectivity.fill(0);
  r.nVByValence.assign(7, 0);
  r.nErrorVertices = r.nIsolatedSingularities = r.nTurningPoints = r.nChartHandles = 0;
  this->shellGenus.clear();
  this->shellCurvature.clear();
  this->shellV3.clear();
  r.genus = r.numberOfShells = r.numberOfCharts = r.numberOfCorners = r.numberOfPolycubeEdges = 0;
  r.globalResidual = -8;
  r.condition1 = r.condition2 = r.condition3 = r.enhancedValid = r.traditionalValid = false;
  r.nCornersNot3Connected = r.nOppositeLabelBoundaries = r.chartNeighborDeficit = r.invalidityScore = 0;
  r.validityEnergy = 1000 + r.nInvalidLabels;
  r.failures.push_back(mesh.NumberOfTriangles() == 0 ? "the mesh has no triangles"
                                                     : "the mesh adjacency is not built (call BuildAdjacency())");
}

void ValidityChecker::BuildSectors(const TriangleMesh& mesh)
{
  ValidityReport& r = this->report;
  const int nv = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  const int nc = r.numberOfCharts;
  const std::vector<int>& tc = r.charts.triangleChart;

  r.cornerType.assign(nv, 0);
  r.cornerConnectivity.assign(nv, 0);
  r.turningPoint.assign(nv, 0);
  this->sectors.clear();
  this->vertexFirstSector.assign(nv, 0);
  this->vertexSectorCount.assign(nv, 0);
  this->nextHalfEdge.assign(3 * static_cast<size_t>(nt), -1);
  this->departSector.assign(3 * static_cast<size_t>(nt), -1);
  this->chartInteriorVertices.assign(nc, 0);

  for (int v = 0; v < nv; ++v)
  {
    const int* begin = mesh.VertexTrianglesBegin(v);
    const int* end = mesh.VertexTrianglesEnd(v);
    if (begin == end)
    {
      continue;
    }
    const int c0 = tc[*begin];
    bool inside = true;
    for (const int* p = begin + 1; p != end; ++p)
    {
      if (tc[*p] != c0)
      {
        inside = false;
        break;
      }
    }
    if (inside)
    {
      ++this->chartInteriorVertices[c0];
      continue;
    }

    const int valence = static_cast<int>(end - begin);
    if (!mesh.OrderedFan(v, this->fanTri, this->fanLocal))
    {
      // Not a disk around v (the caller promised a manifold): report, never walk it.
      r.cornerType[v] = -1;
      continue;
    }

    // Start the fan right after a chart change so that sectors do not wrap around.
    const int m = valence;
    int start = 0;
    while (tc[this->fanTri[start]] == tc[this->fanTri[(start + m - 1) % m]])
    {
      ++start;
    }
    const int first = static_cast<int>(this->sectors.size());
    for (int j = 0; j < m; ++j)
    {
      const int i = (start + j) % m;
      const int ti = this->fanTri[i];
      const int li = this->fanLocal[i];
      const int c = tc[ti];
      if (j == 0 || c != this->sectors.back().chart)
      {
        this->sectors.push_back({ c, r.charts.chartLabel[c], 0.0, 0, ti, li, ti, li });
      }
      else
      {
        Sector& s = this->sectors.back();
        s.lastTri = ti;
        s.lastLocal = li;
      }
    }
    const int count = static_cast<int>(this->sectors.size()) - first;
    if (count >= 3)
    {
      // Angles matter only at corners (most boundary vertices have two sectors).
      int sector = first;
      for (int j = 0; j < m; ++j)
      {
        const int i = (start + j) % m;
        if (tc[this->fanTri[i]] != this->sectors[sector].chart)
        {
          ++sector;
        }
        this->sectors[sector].angle += mesh.CornerAngle(this->fanTri[i], this->fanLocal[i]);
      }
    }
    this->vertexFirstSector[v] = first;
    this->vertexSectorCount[v] = count;
    // A loop reaches v along the CCW-most edge of a sector and leaves along its CW-most edge,
    // so that the chart stays on its left: one passage per sector.
    for (int s = first; s < first + count; ++s)
    {
      const Sector& sec = this->sectors[s];
      const int arrive = 3 * sec.lastTri + (sec.lastLocal + 2) % 3;
      const int depart = 3 * sec.firstTri + sec.firstLocal;
      this->nextHalfEdge[arrive] = depart;
      this->departSector[depart] = s;
    }
    if (count >= 3)
    {
      this->ClassifyCorner(v, first, count);
    }
  }
}

void ValidityChecker::ClassifyCorner(int v, int first, int count)
{
  ValidityReport& r = this->report;
  Sector* s = this->sectors.data() + first;
  r.cornerConnectivity[v] = count;

  bool labelsKnown = true;
  int largest = 0;
  for (int i = 0; i < count; ++i)
  {
    labelsKnown = labelsKnown && s[i].label >= 0;
    if (s[i].angle > s[largest].angle)
    {
      largest = i;
    }
  }
  auto setAll = [&](int t) {
    for (int i = 0; i < count; ++i)
    {
      s[i].t = t;
    }
  };
  auto setRounded = [&]() {
    for (int i = 0; i < count; ++i)
    {
      s[i].t = RoundedT(s[i].angle);
    }
  };

  int type = -1;
  if (!labelsKnown)
  {
    setRounded();
  }
  else if (count == 3)
  {
    const int triple =
      IntDirection(s[0].label).cross(IntDirection(s[1].label)).dot(IntDirection(s[2].label));
    setAll(1);
    if (triple > 0)
    {
      type = 3;
    }
    else if (triple < 0)
    {
      s[largest].t = 3;
      type = 5;
    }
    else if (s[largest].angle > 3.0 * HalfPi)
    {
      s[largest].t = 4;
      type = 6;
    }
    else
    {
      setRounded();
    }
  }
  else if (count == 4)
  {
    Eigen::Vector3i cross[4];
    for (int i = 0; i < 4; ++i)
    {
      cross[i] = IntDirection(s[i].label).cross(IntDirection(s[(i + 1) % 4].label));
    }
    const bool agree = cross[1] == cross[0] && cross[2] == cross[0] && cross[3] == cross[0];
    if (agree)
    {
      setRounded();
    }
    else
    {
      // The two sectors whose angles are nearest pi are the T2.
      int order[4] = { 0, 1, 2, 3 };
      std::sort(order, order + 4, [&](int a, int b) {
        const double da = std::abs(s[a].angle - Pi), db = std::abs(s[b].angle - Pi);
        return da != db ? da < db : a < b;
      });
      setAll(1);
      s[order[0]].t = 2;
      s[order[1]].t = 2;
      type = 6;
    }
  }
  else if (count == 6)
  {
    setAll(1);
    type = 6;
  }
  else if (this->options.generalValence)
  {
    // Parity from the neighbours' axes (see the header), magnitude from the angle.
    type = 0;
    for (int i = 0; i < count; ++i)
    {
      const int axis = LabelAxis(s[i].label);
      const int prevAxis = LabelAxis(s[(i + count - 1) % count].label);
      const int nextAxis = LabelAxis(s[(i + 1) % count].label);
      if (prevAxis == axis || nextAxis == axis)
      {
        s[i].t = RoundedT(s[i].angle);
      }
      else if (prevAxis != nextAxis)
      {
        s[i].t = s[i].angle < Pi ? 1 : 3;
      }
      else
      {
        s[i].t = s[i].angle < 3.0 * HalfPi ? 2 : 4;
      }
      type += s[i].t;
    }
  }
  else
  {
    setRounded();
  }
  r.cornerType[v] = type;
}

void ValidityChecker::BuildLoops(const TriangleMesh& mesh)
{
  ValidityReport& r = this->report;
  const int nt = mesh.NumberOfTriangles();
  const int nc = r.numberOfCharts;
  const std::vector<int>& tc = r.charts.triangleChart;

  // Direction whose projected area decides the outer loop: the label axis, or for charts of
  // out-of-range labels their mean normal.
  if (r.nInvalidLabels > 0)
  {
    this->chartNormal.assign(nc, Vec3::Zero());
    for (int t = 0; t < nt; ++t)
    {
      this->chartNormal[tc[t]] += mesh.TriangleAreaVector(t);
    }
  }

  this->halfEdgeSeen.assign(3 * static_cast<size_t>(nt), 0);
  this->loopHalfEdgeOffsets.assign(1, 0);
  this->loopHalfEdges.clear();
  for (int h0 = 0; h0 < 3 * nt; ++h0)
  {
    if (this->nextHalfEdge[h0] < 0 || this->halfEdgeSeen[h0])
    {
      continue;
    }
    for (int h = h0; h >= 0 && !this->halfEdgeSeen[h]; h = this->nextHalfEdge[h])
    {
      this->halfEdgeSeen[h] = 1;
      this->loopHalfEdges.push_back(h);
    }
    this->loopHalfEdgeOffsets.push_back(static_cast<int>(this->loopHalfEdges.size()));
  }

  const int nl = static_cast<int>(this->loopHalfEdgeOffsets.size()) - 1;
  r.loops.resize(nl);
  r.chartLoopCount.assign(nc, 0);
  this->chartOuterLoop.assign(nc, -1);
  for (int l = 0; l < nl; ++l)
  {
    const int b = this->loopHalfEdgeOffsets[l];
    const int e = this->loopHalfEdgeOffsets[l + 1];
    // Start at a corner, so that the loop splits into polycube edges without wrapping.
    for (int i = b; i < e; ++i)
    {
      const int h = this->loopHalfEdges[i];
      if (r.cornerConnectivity[mesh.Tri(h / 3)[h % 3]] > 0)
      {
        std::rotate(this->loopHalfEdges.begin() + b, this->loopHalfEdges.begin() + i, this->loopHalfEdges.begin() + e);
        break;
      }
    }

    BoundaryLoop& loop = r.loops[l];
    const int h0 = this->loopHalfEdges[b];
    loop.chart = tc[h0 / 3];
    loop.label = r.charts.chartLabel[loop.chart];
    loop.vertices.clear();
    loop.cornerT.clear();
    loop.nT.fill(0);
    const Vec3 n = loop.label >= 0 ? LabelDirection(loop.label) : this->chartNormal[loop.chart];
    const Vec3& ref = mesh.Point(mesh.Tri(h0 / 3)[h0 % 3]);
    double area = 0.0;
    for (int i = b; i < e; ++i)
    {
      const int h = this->loopHalfEdges[i];
      const Triangle& tri = mesh.Tri(h / 3);
      const int tail = tri[h % 3];
      const int head = tri[(h % 3 + 1) % 3];
      const int sector = this->departSector[h];
      const int t = sector >= 0 ? this->sectors[sector].t : 0;
      loop.vertices.push_back(tail);
      loop.cornerT.push_back(t);
      ++loop.nT[t];
      area += (mesh.Point(tail) - ref).cross(mesh.Point(head) - ref).dot(n);
    }
    loop.nT[0] = 0;
    loop.projectedArea = 0.5 * area;
    ++r.chartLoopCount[loop.chart];
    int& outer = this->chartOuterLoop[loop.chart];
    if (outer < 0 || loop.projectedArea > r.loops[outer].projectedArea)
    {
      outer = l;
    }
  }
  for (int l = 0; l < nl; ++l)
  {
    BoundaryLoop& loop = r.loops[l];
    loop.delta = this->chartOuterLoop[loop.chart] == l ? 1 : -1;
    loop.residual = loop.nT[1] - loop.nT[3] - 2 * loop.nT[4] - 4 * loop.delta;
  }
}

void ValidityChecker::BuildPolycubeEdges(const TriangleMesh& mesh)
{
  ValidityReport& r = this->report;
  const int nc = r.numberOfCharts;
  const std::vector<int>& tc = r.charts.triangleChart;
  r.edgePolycubeEdge.assign(mesh.NumberOfEdges(), -1);
  r.nOppositeLabelBoundaries = 0;
  this->chartPairs.clear();
  int edges = 0;
  const int nl = static_cast<int>(r.loops.size());
  for (int l = 0; l < nl; ++l)
  {
    const int b = this->loopHalfEdgeOffsets[l];
    const int e = this->loopHalfEdgeOffsets[l + 1];
    const BoundaryLoop& loop = r.loops[l];
    const bool hasCorner = r.cornerConnectivity[loop.vertices[0]] > 0;
    int i = b;
    while (i < e)
    {
      // The segment [i, j) runs to the next corner (or around the whole corner-free loop).
      int j = i + 1;
      while (j < e && r.cornerConnectivity[loop.vertices[j - b]] == 0)
      {
        ++j;
      }
      const int h = this->loopHalfEdges[i];
      const int t = h / 3;
      const int k = h % 3;
      const int neighbor = mesh.TriangleNeighbor(t, k);
      const int meshEdge = mesh.TriangleEdge(t, k);
      if (neighbor >= 0)
      {
        const int other = tc[neighbor];
        this->chartPairs.push_back(static_cast<long long>(loop.chart) * nc + other);
        if (r.edgePolycubeEdge[meshEdge] < 0)
        {
          // First side to reach this polycube edge: number it and look at its shape.
          const int id = edges++;
          for (int q = i; q < j; ++q)
          {
            const int hq = this->loopHalfEdges[q];
            r.edgePolycubeEdge[mesh.TriangleEdge(hq / 3, hq % 3)] = id;
          }
          const int la = loop.label;
          const int lb = r.charts.chartLabel[other];
          if (la >= 0 && lb >= 0)
          {
            if (la == OppositeLabel(lb))
            {
              ++r.nOppositeLabelBoundaries;
            }
            else
            {
              this->MarkTurningPoints(mesh, l, i, j, 3 - LabelAxis(la) - LabelAxis(lb), !hasCorner);
            }
          }
        }
      }
      i = j;
    }
  }
  r.numberOfPolycubeEdges = edges;

  std::sort(this->chartPairs.begin(), this->chartPairs.end());
  this->chartPairs.erase(std::unique(this->chartPairs.begin(), this->chartPairs.end()), this->chartPairs.end());
  r.chartNeighbors.resize(nc);
  for (std::vector<int>& list : r.chartNeighbors)
  {
    list.clear();
  }
  for (long long pair : this->chartPairs)
  {
    r.chartNeighbors[static_cast<int>(pair / nc)].push_back(static_cast<int>(pair % nc));
  }
}

void ValidityChecker::MarkTurningPoints(
  const TriangleMesh& mesh, int loop, int begin, int end, int axis, bool closed)
{
  ValidityReport& r = this->report;
  const BoundaryLoop& lp = r.loops[loop];
  const int base = this->loopHalfEdgeOffsets[loop];
  const int n = end - begin;
  // Step of half-edge q along the axis: -1, 0 or +1.
  auto step = [&](int q) {
    const int h = this->loopHalfEdges[q];
    const Triangle& tri = mesh.Tri(h / 3);
    const double d = mesh.Point(tri[(h % 3 + 1) % 3])[axis] - mesh.Point(tri[h % 3])[axis];
    return d > this->zeroLength ? 1 : (d < -this->zeroLength ? -1 : 0);
  };
  // The vertex where a step against the previous non-zero direction starts is the turning
  // point (on a closed corner-free loop the walk wraps around once).
  int last = 0;
  int first = begin;
  if (closed)
  {
    while (first < end && step(first) == 0)
    {
      ++first;
    }
    if (first == end)
    {
      return;
    }
    last = step(first);
  }
  // Open: steps begin..end-1. Closed: the n steps after `first`, ending with `first` itself.
  const int from = closed ? 1 : 0;
  for (int c = from; c < n + from; ++c)
  {
    const int q = closed ? begin + (first - begin + c) % n : begin + c;
    const int s = step(q);
    if (s == 0)
    {
      continue;
    }
    if (last != 0 && s != last)
    {
      const int vertex = lp.vertices[q - base];
      if (r.cornerConnectivity[vertex] == 0)
      {
        r.turningPoint[vertex] = 1;
      }
    }
    last = s;
  }
}

void ValidityChecker::Summarize(const TriangleMesh& mesh)
{
  ValidityReport& r = this->report;
  const int nv = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  const int nc = r.numberOfCharts;
  const std::vector<int>& tc = r.charts.triangleChart;

  // Genus of each shell (a solid with cavities has several) and their sum.
  r.numberOfShells = mesh.NumberOfShells();
  this->shellGenus.resize(r.numberOfShells);
  r.genus = 0;
  for (int c = 0; c < r.numberOfShells; ++c)
  {
    this->shellGenus[c] = (2 - mesh.ShellEulerCharacteristic(c)) / 2;
    r.genus += this->shellGenus[c];
  }

  // Genus of every chart as an open surface: chi = F - E_inside + V_inside = 2 - 2h - loops.
  this->chartInteriorEdges.assign(nc, 0);
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int n = mesh.TriangleNeighbor(t, k);
      if (n >= 0 && tc[n] == tc[t])
      {
        ++this->chartInteriorEdges[tc[t]];
      }
    }
  }
  r.chartGenus.assign(nc, 0);
  r.nChartHandles = 0;
  r.nIsolatedSingularities = 0;
  r.chartNeighborDeficit = 0;
  for (int c = 0; c < nc; ++c)
  {
    const int chartChi = r.charts.chartSize[c] - this->chartInteriorEdges[c] / 2 + this->chartInteriorVertices[c];
    const int handles = std::max(0, (2 - r.chartLoopCount[c] - chartChi) / 2);
    r.chartGenus[c] = handles;
    r.nChartHandles += handles;
    r.nIsolatedSingularities += r.chartLoopCount[c] == 0 ? 1 : 0;
    r.chartNeighborDeficit += std::max(0, 4 - static_cast<int>(r.chartNeighbors[c].size()));
  }

  // Corners.
  r.nV3 = r.nV5 = r.nV6 = 0;
  r.nV6ByConnectivity.fill(0);
  r.nVByValence.assign(7, 0);
  r.nErrorVertices = 0;
  r.numberOfCorners = 0;
  r.nCornersNot3Connected = 0;
  r.nTurningPoints = 0;
  for (int v = 0; v < nv; ++v)
  {
    const int type = r.cornerType[v];
    const int connectivity = r.cornerConnectivity[v];
    r.nTurningPoints += r.turningPoint[v];
    if (connectivity > 0)
    {
      ++r.numberOfCorners;
      r.nCornersNot3Connected += connectivity > 3 ? 1 : 0;
    }
    if (type < 0)
    {
      ++r.nErrorVertices;
    }
    else if (type > 0)
    {
      if (type >= static_cast<int>(r.nVByValence.size()))
      {
        r.nVByValence.resize(type + 1, 0);
      }
      ++r.nVByValence[type];
      if (type == 6 && connectivity < 7)
      {
        ++r.nV6ByConnectivity[connectivity];
      }
    }
  }
  r.nV3 = r.nVByValence[3];
  r.nV5 = r.nVByValence[5];
  r.nV6 = r.nVByValence[6];

  // Condition 1 on every shell (Gauss-Bonnet holds on each closed surface):
  // sum_k (4 - k) n(V_k) = 8 - 8g (only k = 3, 5, 6 without the general option).
  const int shells = static_cast<int>(this->shellGenus.size());
  std::vector<int>& shellCurvature = this->shellCurvature;
  std::vector<int>& shellV3 = this->shellV3;
  shellCurvature.assign(shells, 0);
  shellV3.assign(shells, 0);
  for (int v = 0; v < nv; ++v)
  {
    const int type = r.cornerType[v];
    if (type > 0)
    {
      shellCurvature[mesh.VertexShell(v)] += 4 - type;
      shellV3[mesh.VertexShell(v)] += type == 3 ? 1 : 0;
    }
  }
  r.globalResidual = 0;
  bool boundsHold = shells > 0;
  for (int c = 0; c < shells; ++c)
  {
    const int residual = shellCurvature[c] - 8 + 8 * this->shellGenus[c];
    // One shell keeps its sign; several add their magnitudes so that they cannot cancel.
    r.globalResidual += shells == 1 ? residual : std::abs(residual);
    boundsHold = boundsHold && shellV3[c] >= 8 && shellV3[c] != 9;
  }
  r.condition1 = r.globalResidual == 0 && boundsHold;
  r.condition2 = r.nErrorVertices == 0 && r.nIsolatedSingularities == 0;

  int loopEnergy = 0;
  for (const BoundaryLoop& loop : r.loops)
  {
    loopEnergy += std::abs(loop.residual);
  }
  r.condition3 = loopEnergy == 0 && r.nChartHandles == 0;
  r.enhancedValid = r.labelsValid && r.condition1 && r.condition2 && r.condition3;

  r.validityEnergy = boundsHold ? std::abs(r.globalResidual) + loopEnergy : 1000;
  r.validityEnergy += r.nErrorVertices + r.nIsolatedSingularities + r.nChartHandles + r.nInvalidLabels;

  r.invalidityScore = r.chartNeighborDeficit + r.nOppositeLabelBoundaries + r.nCornersNot3Connected;
  r.traditionalValid = r.labelsValid && r.invalidityScore == 0;
}

void ValidityChecker::Describe()
{
  ValidityReport& r = this->report;
  std::vector<std::string>& out = r.failures;
  const int cap = this->options.maxMessagesPerKind;

  if (!r.labelsValid)
  {
    std::ostringstream s;
    s << "labels: " << r.nInvalidLabels << " label entries are missing or outside 0..5";
    if (this->firstInvalidTriangle >= 0)
    {
      s << " (first: triangle " << this->firstInvalidTriangle << " has ";
      if (this->firstInvalidTriangle < static_cast<int>(this->labelCount))
      {
        s << "label " << this->firstInvalidValue << ")";
      }
      else
      {
        s << "no label)";
      }
    }
    if (this->labelCount != r.charts.triangleChart.size())
    {
      s << "; " << this->labelCount << " labels for " << r.charts.triangleChart.size() << " triangles";
    }
    out.push_back(s.str());
  }

  if (!r.condition1)
  {
    std::ostringstream s;
    s << "condition 1: ";
    const int shells = static_cast<int>(this->shellGenus.size());
    bool first = true;
    for (int c = 0; c < shells; ++c)
    {
      const int genus = this->shellGenus[c];
      const int v3 = this->shellV3[c];
      if (this->shellCurvature[c] == 8 - 8 * genus && v3 >= 8 && v3 != 9)
      {
        continue;
      }
      s << (first ? "" : "; ") << (shells > 1 ? "shell " + std::to_string(c) + ": " : "");
      first = false;
      if (v3 < 8 || v3 == 9)
      {
        s << "n(V3) = " << v3 << (v3 < 8 ? " is below 8" : " must not be 9") << "; ";
      }
      s << "n(V3) - n(V5) - 2 n(V6)";
      if (r.nVByValence.size() > 7)
      {
        s << " + sum_k (4 - k) n(V_k)";
      }
      s << " = " << this->shellCurvature[c] << " but genus " << genus << " needs " << 8 - 8 * genus;
    }
    s << " (V3 " << r.nV3 << ", V5 " << r.nV5 << ", V6 " << r.nV6 << ", error vertices " << r.nErrorVertices << ")";
    out.push_back(s.str());
  }

  {
    MessageSink sink(out, cap);
    for (int v = 0; v < static_cast<int>(r.cornerType.size()); ++v)
    {
      if (r.cornerType[v] >= 0 || !sink.Wants())
      {
        continue;
      }
      std::ostringstream s;
      const int count = this->vertexSectorCount[v];
      if (count == 0)
      {
        s << "condition 2: vertex " << v << " has no disk of triangles around it (non-manifold)";
      }
      else
      {
        s << "condition 2: vertex " << v << " is an error vertex (" << count << " sectors:";
        for (int i = 0; i < count; ++i)
        {
          const Sector& sec = this->sectors[this->vertexFirstSector[v] + i];
          s << " " << LabelName(sec.label) << " " << static_cast<int>(std::lround(sec.angle * 180.0 / Pi)) << "deg";
        }
        s << "); relabel the triangles around it";
      }
      sink.Add(s.str());
    }
  }
  {
    MessageSink sink(out, cap);
    for (int c = 0; c < r.numberOfCharts; ++c)
    {
      if (r.chartLoopCount[c] == 0 && sink.Wants())
      {
        sink.Add("condition 2: chart " + std::to_string(c) + " (" + LabelName(r.charts.chartLabel[c]) +
          ") covers the whole surface: its singularities lie on no boundary loop");
      }
    }
  }
  {
    MessageSink sink(out, cap);
    for (const BoundaryLoop& loop : r.loops)
    {
      if (loop.residual == 0 || !sink.Wants())
      {
        continue;
      }
      std::ostringstream s;
      s << "condition 3: " << (loop.delta > 0 ? "outer" : "inner") << " loop of chart " << loop.chart << " ("
        << LabelName(loop.label) << ") has residual " << loop.residual << " (" << loop.nT[1] << " T1, "
        << loop.nT[3] << " T3, " << loop.nT[4] << " T4; needs n(T1) - n(T3) - 2 n(T4) = " << 4 * loop.delta
        << ")";
      sink.Add(s.str());
    }
  }
  {
    MessageSink sink(out, cap);
    for (int c = 0; c < r.numberOfCharts; ++c)
    {
      if (r.chartGenus[c] > 0 && sink.Wants())
      {
        sink.Add("condition 3: chart " + std::to_string(c) + " (" + LabelName(r.charts.chartLabel[c]) + ") has " +
          std::to_string(r.chartGenus[c]) + " handle(s); a polycube face must be planar");
      }
    }
  }
}

} // namespace polycube
