#include "PolycubeQuantization.h"

#include "Labels.h"
#include "PolycubeDeformation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace polycube
{

namespace
{
// Piecewise-linear interpolation through (xs[i], ys[i]), xs strictly increasing, linear beyond
// the ends; returns ys[i] exactly at xs[i].
template <typename X, typename Y>
double Interpolate(const std::vector<X>& xs, const std::vector<Y>& ys, double x)
{
  const size_t n = xs.size();
  if (n == 0)
  {
    return x;
  }
  if (n == 1)
  {
    return double(ys[0]) + (x - double(xs[0]));
  }
  size_t i = std::upper_bound(xs.begin(), xs.end(), x, [](double a, X b) { return a < double(b); }) - xs.begin();
  if (i > 0 && double(xs[i - 1]) == x)
  {
    return double(ys[i - 1]);
  }
  i = std::min(std::max<size_t>(i, 1), n - 1);
  const double t = (x - double(xs[i - 1])) / (double(xs[i]) - double(xs[i - 1]));
  return double(ys[i - 1]) + t * (double(ys[i]) - double(ys[i - 1]));
}

// Least-squares non-decreasing fit (pool adjacent violators).
std::vector<double> IsotonicFit(const std::vector<double>& y)
{
  std::vector<double> value, weight;
  std::vector<size_t> count;
  for (double v : y)
  {
    value.push_back(v);
    weight.push_back(1.0);
    count.push_back(1);
    while (value.size() > 1 && value[value.size() - 2] > value.back())
    {
      const size_t a = value.size() - 2, b = value.size() - 1;
      value[a] = (value[a] * weight[a] + value[b] * weight[b]) / (weight[a] + weight[b]);
      weight[a] += weight[b];
      count[a] += count[b];
      value.pop_back();
      weight.pop_back();
      count.pop_back();
    }
  }
  std::vector<double> out;
  for (size_t b = 0; b < value.size(); ++b)
  {
    out.insert(out.end(), count[b], value[b]);
  }
  return out;
}

// Signed volume enclosed by the surface triangles under other vertex positions.
double EnclosedVolume(const TriangleMesh& surface, const std::vector<Vec3>& points)
{
  double v = 0.0;
  for (const Triangle& t : surface.Triangles())
  {
    v += points[t[0]].dot(points[t[1]].cross(points[t[2]]));
  }
  return v / 6.0;
}

// Per chart, its box in the polycube (min x y z, max x y z) over the chart's vertices; `lo`/`hi`
// receive the box of the whole polycube.
std::vector<std::array<double, 6>> ChartBoxes(
  const TriangleMesh& surface, const ChartSet& charts, const std::vector<Vec3>& polycubePoints, Vec3& lo, Vec3& hi)
{
  std::vector<std::array<double, 6>> box(charts.NumberOfCharts(), { 1e300, 1e300, 1e300, -1e300, -1e300, -1e300 });
  lo = polycubePoints[surface.Tri(0)[0]];
  hi = lo;
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    const int c = charts.triangleChart[t];
    for (int v : surface.Tri(t))
    {
      const Vec3& p = polycubePoints[v];
      for (int d = 0; d < 3; ++d)
      {
        box[c][d] = std::min(box[c][d], p[d]);
        box[c][d + 3] = std::max(box[c][d + 3], p[d]);
      }
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return box;
}

// The distinct plane values per axis into out.planes (values closer than `tolerance` are one
// plane) and each chart's plane into out.chartPlaneIndex; why not, or empty when they exist.
std::string FindPlanes(
  const ChartSet& charts, const std::vector<std::array<double, 6>>& box, double tolerance, QuantizedPolycube& out)
{
  const int nc = charts.NumberOfCharts();
  std::vector<double> chartPlane(nc);
  std::array<std::vector<double>, 3> values;
  for (int c = 0; c < nc; ++c)
  {
    const int d = LabelAxis(charts.chartLabel[c]);
    if (box[c][d + 3] - box[c][d] > tolerance)
    {
      return "chart " + std::to_string(c) + " (" + LabelName(charts.chartLabel[c]) +
        ") is not planar in the polycube (spread " + std::to_string(box[c][d + 3] - box[c][d]) + ")";
    }
    chartPlane[c] = 0.5 * (box[c][d] + box[c][d + 3]);
    values[d].push_back(chartPlane[c]);
  }
  for (int d = 0; d < 3; ++d)
  {
    std::vector<double>& v = values[d];
    if (v.size() < 2)
    {
      return std::string("fewer than two planes along ") + "XYZ"[d];
    }
    std::sort(v.begin(), v.end());
    // Group values closer than the tolerance (a chain of close values is one plane).
    size_t begin = 0;
    for (size_t i = 1; i <= v.size(); ++i)
    {
      if (i == v.size() || v[i] - v[i - 1] > tolerance)
      {
        out.planes[d].push_back(0.5 * (v[begin] + v[i - 1]));
        begin = i;
      }
    }
    if (out.planes[d].size() < 2)
    {
      return std::string("all charts of axis ") + "XYZ"[d] + " lie on one plane";
    }
  }
  auto planeIndex = [&](int d, double value) {
    const std::vector<double>& p = out.planes[d];
    const size_t i = std::lower_bound(p.begin(), p.end(), value - tolerance) - p.begin();
    return static_cast<int>(std::min(i, p.size() - 1));
  };
  out.chartPlaneIndex.resize(nc);
  for (int c = 0; c < nc; ++c)
  {
    const int axis = LabelAxis(charts.chartLabel[c]);
    out.chartPlaneIndex[c] = planeIndex(axis, chartPlane[c]);
    for (int d = 0; d < 3; ++d)
    {
      if (d != axis) out.chartSpans[d].push_back({ planeIndex(d, box[c][d]), planeIndex(d, box[c][d + 3]) });
    }
  }
  return std::string();
}

// The extent keep-extents mode keeps for planes p (increasing) at polycube scale s.
int KeptExtent(const std::vector<double>& p, double s)
{
  return std::max(1, static_cast<int>(std::lround(s * (p.back() - p.front()))));
}

// The integers of planes p (increasing) at polycube scale s into `integers`, raising `maxShift`
// to how far the repair moved a plane. With keepExtents the end planes stay KeptExtent apart:
// false, with nothing set, when that leaves fewer integers than planes.
bool PlaneIntegers(const std::vector<double>& p, double s, bool keepExtents, std::vector<int>& integers, double& maxShift)
{
  const int n = static_cast<int>(p.size());
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i)
  {
    y[i] = s * (p[i] - p[0]) - i;
  }
  std::vector<double> z = IsotonicFit(y);
  int offset = 0;
  if (keepExtents)
  {
    const int extent = KeptExtent(p, s);
    if (extent < n - 1)
    {
      return false;
    }
    const double top = extent - (n - 1);
    for (double& v : z)
    {
      v = std::min(std::max(v, 0.0), top);
    }
    z.front() = 0.0;
    z.back() = top;
  }
  else
  {
    offset = -static_cast<int>(std::lround(z.front()));
  }
  integers.resize(n);
  for (int i = 0; i < n; ++i)
  {
    integers[i] = static_cast<int>(std::lround(z[i])) + i + offset;
    maxShift = std::max(maxShift, std::abs(integers[i] - integers[0] - s * (p[i] - p[0])));
  }
  return true;
}

// The charts to blame when axis d has more planes than integers at polycube scale s: those that
// round to zero hexes along d (thinner than half a hex), else those on the two closest planes.
std::vector<int> ChartsTooThin(const ChartSet& charts, const std::vector<std::array<double, 6>>& box,
  const QuantizedPolycube& out, int d, double s)
{
  const int nc = charts.NumberOfCharts();
  const std::vector<double>& p = out.planes[d];
  const int n = static_cast<int>(p.size());
  std::vector<int> blamed;
  for (int c = 0; c < nc; ++c)
  {
    if (LabelAxis(charts.chartLabel[c]) != d && s * (box[c][d + 3] - box[c][d]) < 0.5)
    {
      blamed.push_back(c);
    }
  }
  if (blamed.empty())
  {
    int closest = 0;
    for (int i = 1; i + 1 < n; ++i)
    {
      if (p[i + 1] - p[i] < p[closest + 1] - p[closest]) closest = i;
    }
    for (int c = 0; c < nc; ++c)
    {
      const int i = out.chartPlaneIndex[c];
      if (LabelAxis(charts.chartLabel[c]) == d && (i == closest || i == closest + 1))
      {
        blamed.push_back(c);
      }
    }
  }
  return blamed;
}
} // namespace

double QuantizedPolycube::ToInteger(int axis, double value) const
{
  return Interpolate(this->planes[axis], this->integers[axis], value);
}

double QuantizedPolycube::FromInteger(int axis, double value) const
{
  return Interpolate(this->integers[axis], this->planes[axis], value);
}

std::array<int, 3> QuantizedPolycube::Extents() const
{
  std::array<int, 3> e{ 0, 0, 0 };
  for (int d = 0; d < 3; ++d)
  {
    if (!this->integers[d].empty())
    {
      e[d] = this->integers[d].back() - this->integers[d].front();
    }
  }
  return e;
}

bool PolycubeQuantization::Quantize(const TriangleMesh& surface, const PolycubeMapResult& map, QuantizedPolycube& out) const
{
  return this->Quantize(surface, map.charts, map.points, out);
}

bool PolycubeQuantization::Quantize(const TriangleMesh& surface, const ChartSet& charts,
  const std::vector<Vec3>& polycubePoints, QuantizedPolycube& out) const
{
  out = QuantizedPolycube();
  const int nc = charts.NumberOfCharts();
  auto fail = [&out](const std::string& why) {
    out.ok = false;
    out.message = "PolycubeQuantization: " + why;
    return false;
  };
  if (static_cast<int>(polycubePoints.size()) < surface.NumberOfPoints() ||
    static_cast<int>(charts.triangleChart.size()) != surface.NumberOfTriangles() || nc == 0)
  {
    return fail("charts or polycube points do not match the surface");
  }

  // Chart extents in the polycube, then the distinct planes per axis.
  Vec3 lo, hi;
  const std::vector<std::array<double, 6>> box = ChartBoxes(surface, charts, polycubePoints, lo, hi);
  const double tolerance = 1e-9 * (hi - lo).norm();
  const std::string noPlanes = FindPlanes(charts, box, tolerance, out);
  if (!noPlanes.empty())
  {
    return fail(noPlanes);
  }
  // Scale.
  const double originalVolume = surface.SignedVolume();
  const double polycubeVolume = EnclosedVolume(surface, polycubePoints);
  if (!(originalVolume > 0.0) || !(polycubeVolume > 0.0))
  {
    return fail("the surface or its polycube encloses no positive volume");
  }
  const double lambda = std::cbrt(polycubeVolume / originalVolume);
  double h = 0.0;
  if (this->scale > 0.0)
  {
    h = this->scale;
  }
  else if (this->targetHexSize > 0.0)
  {
    h = 1.0 / this->targetHexSize;
  }
  else if (this->targetHexCount > 0)
  {
    h = std::cbrt(this->targetHexCount / originalVolume);
  }
  else
  {
    return fail("no scale, hex size or hex count set");
  }
  out.scale = h;
  out.polycubeScale = h / lambda;
  const double s = out.polycubeScale;

  // Integers per axis.
  double suggested = 0.0;
  std::ostringstream problems;
  for (int d = 0; d < 3; ++d)
  {
    const std::vector<double>& p = out.planes[d];
    if (PlaneIntegers(p, s, this->keepExtents, out.integers[d], out.maxShift))
    {
      continue;
    }
    // Not enough integers: name the charts that cannot be realised and the scale that would.
    const int n = static_cast<int>(p.size());
    const double needed = (n - 1) / (p[n - 1] - p[0]);
    suggested = std::max(suggested, needed * lambda);
    problems << "axis " << "XYZ"[d] << " has " << n << " planes but only " << KeptExtent(p, s)
             << " hexes at this scale; charts";
    for (int c : ChartsTooThin(charts, box, out, d, s))
    {
      problems << " " << c << " (" << LabelName(charts.chartLabel[c]) << ")";
      out.unrealisableCharts.push_back(c);
    }
    problems << " cannot be realised; ";
  }
  if (!out.unrealisableCharts.empty())
  {
    std::sort(out.unrealisableCharts.begin(), out.unrealisableCharts.end());
    out.unrealisableCharts.erase(std::unique(out.unrealisableCharts.begin(), out.unrealisableCharts.end()), out.unrealisableCharts.end());
    out.suggestedScale = suggested * (1.0 + 1e-9);
    std::ostringstream fix;
    fix << problems.str() << "use a finer scale: at least " << out.suggestedScale << " hexes per unit (now " << h << ")";
    return fail(fix.str());
  }
  const std::array<int, 3> e = out.Extents();
  std::ostringstream summary;
  summary << "planes " << out.planes[0].size() << "/" << out.planes[1].size() << "/" << out.planes[2].size()
          << ", grid " << e[0] << "x" << e[1] << "x" << e[2] << ", scale " << h << " per unit, max shift " << out.maxShift;
  out.ok = true;
  out.message = summary.str();
  return true;
}

} // namespace polycube
