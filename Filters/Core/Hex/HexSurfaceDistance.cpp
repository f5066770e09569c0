#include "HexSurfaceDistance.h"

#include "TriangleClosestPoint.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace polycube
{

// Each bilinear face as the fan of four triangles around its centre: exact at its corners, edge
// midpoints and centre, and independent of a diagonal choice (on a twisted face the two diagonal
// splits differ by far more than the fan differs from the patch).
void BuildQuadFans(const std::vector<Eigen::Vector3d>& points, const std::vector<Quad>& quads, TriangleClosestPoint& fans)
{
  std::vector<Eigen::Vector3d> withCentres = points;
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(4 * quads.size());
  for (const Quad& q : quads)
  {
    const int centre = static_cast<int>(withCentres.size());
    withCentres.push_back(0.25 * (points[q[0]] + points[q[1]] + points[q[2]] + points[q[3]]));
    for (int k = 0; k < 4; ++k) triangles.push_back({ q[k], q[(k + 1) % 4], centre });
  }
  fans.Build(withCentres, triangles);
}

namespace
{
// Upper bound of the distance to the triangles of `set` over the convex hull of `count` points
// with distances `values` and closest triangles `nearest`. Two bounds, the smaller wins. The
// distance is 1-Lipschitz: at p = sum w_i c_i, d(p) <= min_j (d(c_j) + |p - c_j|) <= sum_j w_j
// d(c_j) + sum_ij w_i w_j |c_i - c_j| <= max d + (1 - 1/count) x the largest pairwise distance.
// And d(p) <= dist(p, T) for every triangle T, which is convex in p, so <= max_j dist(c_j, T):
// tight where the corners share a closest triangle (a flat offset, where the first bound would
// subdivide without end).
double HullBound(
  const Eigen::Vector3d* corners, const double* values, const int* nearest, int count, const TriangleClosestPoint& set)
{
  double value = 0.0, diameter = 0.0;
  for (int i = 0; i < count; ++i)
  {
    value = std::max(value, values[i]);
    for (int j = i + 1; j < count; ++j) diameter = std::max(diameter, (corners[i] - corners[j]).norm());
  }
  double bound = value + (1.0 - 1.0 / count) * diameter;
  for (int k = 0; k < count && bound > value; ++k)
  {
    if (k > 0 && nearest[k] == nearest[k - 1]) continue;
    const std::array<Eigen::Vector3d, 3>& t = set.Corners(nearest[k]);
    double farthest = 0.0;
    for (int j = 0; j < count && farthest < bound; ++j)
    {
      const Eigen::Vector3d onTriangle = TriangleClosestPoint::ClosestOnTriangle(corners[j], t[0], t[1], t[2]);
      farthest = std::max(farthest, (onTriangle - corners[j]).norm());
    }
    bound = std::min(bound, farthest);
  }
  return bound;
}

// A piece of a quad's parameter square or of a triangle, with its corners' distances.
struct Piece
{
  double bound = 0.0; // upper bound of the distance over the piece
  int element = 0;    // quad or triangle
  double a[4] = { 0, 0, 0, 0 }; // quads: u0 v0 u1 v1; triangles: unused
  Eigen::Vector3d corner[4];
  double value[4] = { 0, 0, 0, 0 };
  int nearest[4] = { 0, 0, 0, 0 }; // the closest triangle of every corner
  bool operator<(const Piece& other) const { return this->bound < other.bound; }
};

// Refines the pieces whose bound exceeds the largest value found so far (`maximum`, raised as
// pieces are split) by more than `tolerance`, the least certain first, for at most `budget`
// splits; returns how far above maximum the true maximum can still be: `tolerance`, or more when
// the budget ran out (where the surface is flat and exact, certifying 0 means following every
// triangle edge down to the tolerance). `split` makes the children of a piece.
template <typename Split>
double Certify(std::priority_queue<Piece>& pieces, double& maximum, Eigen::Vector3d& where, double tolerance,
  long long budget, Split split)
{
  std::vector<Piece> children;
  for (long long splits = 0; !pieces.empty() && pieces.top().bound > maximum + tolerance; ++splits)
  {
    if (splits == budget) return pieces.top().bound - maximum;
    const Piece piece = pieces.top();
    pieces.pop();
    children.clear();
    split(piece, children);
    for (const Piece& child : children)
      for (int k = 0; k < 4; ++k)
      {
        if (child.value[k] > maximum)
        {
          maximum = child.value[k];
          where = child.corner[k];
        }
      }
    for (Piece& child : children)
      if (child.bound > maximum + tolerance) pieces.push(std::move(child));
  }
  return tolerance;
}
// A corner of a piece of a surface triangle: its point, its distance to the quads and its
// closest fan triangle.
struct SurfaceCorner
{
  Eigen::Vector3d point;
  double value;
  int nearest;
};

// Point (i, j) of the barycentric grid with n subdivisions per edge of triangle (a, b, c).
Vec3 TriangleGridPoint(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j, int n)
{
  return Vec3(a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a));
}

// The two one-sided distances of ComputeHexSurfaceDistance, each sampled on a grid and then
// certified, into one result. Every distance found also counts for the hex of its quad.
class TwoSidedDistance
{
public:
  TwoSidedDistance(const HexMesh& hexes, const std::vector<Quad>& quads, const std::vector<int>& boundaryHex,
    const TriangleMesh& surface, int n, double tolerance, HexSurfaceDistanceResult& result)
    : hexes(hexes)
    , quads(quads)
    , boundaryHex(boundaryHex)
    , surface(surface)
    , n(n)
    , tolerance(tolerance)
    , r(result)
    , grid((n + 1) * (n + 1))
    , gridNearest((n + 1) * (n + 1))
  {
    this->toSurface.Build(surface.Points(), surface.Triangles());
    BuildQuadFans(hexes.points, quads, this->toHex);
    this->r.hexDeviation.assign(hexes.NumberOfHexes(), 0.0);
    // Splits allowed per direction: a quarter of the samples of both directions, so the
    // certification costs at most about the sampling again and its queue holds at most about
    // twice as many pieces as there are samples. Where a flat face of an exact mesh lies on
    // large input triangles, certifying 0 would mean following every edge between them down to
    // the tolerance; the budget ends it with a larger (reported) certifiedTolerance instead.
    this->budget = (static_cast<long long>(quads.size()) * (n + 1) * (n + 1) +
                     static_cast<long long>(surface.NumberOfTriangles()) * (n + 1) * (n + 2) / 2) /
      4;
  }

  // Hex -> surface: the (n+1) x (n+1) grid of every quad's bilinear patch, its cells kept as
  // pieces for the certification.
  void MeasureHexToSurface()
  {
    std::priority_queue<Piece> pieces;
    double sum = 0.0;
    long long count = 0;
    for (int quad = 0; quad < static_cast<int>(this->quads.size()); ++quad) this->SamplePatch(quad, sum, count, pieces);
    this->r.hexToSurfaceMean = sum / count;
    if (this->tolerance > 0.0)
    {
      this->r.certifiedTolerance = Certify(pieces, this->r.hexToSurfaceMax, this->r.hexToSurfaceWorst, this->tolerance,
        this->budget, [this](const Piece& piece, std::vector<Piece>& children) { this->SplitPatchPiece(piece, children); });
    }
  }

  // Surface -> hex: barycentric grid points of every triangle; the sub-triangles are the pieces.
  void MeasureSurfaceToHex()
  {
    std::priority_queue<Piece> pieces;
    double sum = 0.0;
    long long count = 0;
    for (const Triangle& t : this->surface.Triangles()) this->SampleTriangle(t, sum, count, pieces);
    this->r.surfaceToHexMean = sum / count;
    if (this->tolerance > 0.0)
    {
      const double certified = Certify(pieces, this->r.surfaceToHexMax, this->r.surfaceToHexWorst, this->tolerance,
        this->budget,
        [this](const Piece& piece, std::vector<Piece>& children) { this->SplitTrianglePiece(piece, children); });
      this->r.certifiedTolerance = std::max(this->r.certifiedTolerance, certified);
    }
  }

private:
  void Record(int quad, double distance)
  {
    double& d = this->r.hexDeviation[this->boundaryHex[quad]];
    d = std::max(d, distance);
  }
  // Distance from point p of `quad` to the surface (its closest triangle into `triangle`).
  double SurfaceDistance(int quad, const Eigen::Vector3d& p)
  {
    const double distance = std::sqrt(this->toSurface.Closest(p, this->closest, this->triangle));
    this->Record(quad, distance);
    return distance;
  }
  // Distance from surface point p to the quads (its closest fan triangle into `triangle`).
  double HexDistance(const Eigen::Vector3d& p)
  {
    const double distance = std::sqrt(this->toHex.Closest(p, this->closest, this->triangle));
    this->Record(this->triangle / 4, distance);
    return distance;
  }
  Eigen::Vector3d PatchPoint(int quad, double u, double v) const
  {
    const Quad& q = this->quads[quad];
    const std::vector<Eigen::Vector3d>& p = this->hexes.points;
    return BilinearPoint(p[q[0]], p[q[1]], p[q[2]], p[q[3]], u, v);
  }
  Piece PatchPiece(int quad, double u0, double v0, double u1, double v1, const double* values, const int* nearest) const
  {
    Piece piece;
    piece.element = quad;
    piece.a[0] = u0;
    piece.a[1] = v0;
    piece.a[2] = u1;
    piece.a[3] = v1;
    const double us[4] = { u0, u1, u1, u0 }, vs[4] = { v0, v0, v1, v1 };
    for (int k = 0; k < 4; ++k)
    {
      piece.corner[k] = this->PatchPoint(quad, us[k], vs[k]);
      piece.value[k] = values[k];
      piece.nearest[k] = nearest[k];
    }
    piece.bound = HullBound(piece.corner, piece.value, piece.nearest, 4, this->toSurface);
    return piece;
  }
  void SamplePatch(int quad, double& sum, long long& count, std::priority_queue<Piece>& pieces)
  {
    const int n = this->n;
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; j <= n; ++j)
      {
        const Eigen::Vector3d p = this->PatchPoint(quad, double(i) / n, double(j) / n);
        const double dist = this->SurfaceDistance(quad, p);
        this->grid[i * (n + 1) + j] = dist;
        this->gridNearest[i * (n + 1) + j] = this->triangle;
        if (dist > this->r.hexToSurfaceMax)
        {
          this->r.hexToSurfaceMax = dist;
          this->r.hexToSurfaceWorst = p;
        }
        sum += dist;
        ++count;
      }
    }
    if (this->tolerance <= 0.0) return;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        const int at[4] = { i * (n + 1) + j, (i + 1) * (n + 1) + j, (i + 1) * (n + 1) + j + 1, i * (n + 1) + j + 1 };
        const double values[4] = { this->grid[at[0]], this->grid[at[1]], this->grid[at[2]], this->grid[at[3]] };
        const int nearest[4] = { this->gridNearest[at[0]], this->gridNearest[at[1]], this->gridNearest[at[2]],
          this->gridNearest[at[3]] };
        Piece piece =
          this->PatchPiece(quad, double(i) / n, double(j) / n, double(i + 1) / n, double(j + 1) / n, values, nearest);
        if (piece.bound > this->r.hexToSurfaceMax + this->tolerance) pieces.push(std::move(piece));
      }
    }
  }
  // The four quarters of a patch piece, with the distances at the five new points.
  void SplitPatchPiece(const Piece& piece, std::vector<Piece>& children)
  {
    const double u0 = piece.a[0], v0 = piece.a[1], u1 = piece.a[2], v1 = piece.a[3];
    const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    // New points: 0 bottom (um v0), 1 right (u1 vm), 2 top (um v1), 3 left (u0 vm), 4 centre.
    const double us[5] = { um, u1, um, u0, um }, vs[5] = { v0, vm, v1, vm, vm };
    double m[5];
    int t[5];
    for (int k = 0; k < 5; ++k)
    {
      m[k] = this->SurfaceDistance(piece.element, this->PatchPoint(piece.element, us[k], vs[k]));
      t[k] = this->triangle;
    }
    const double* d = piece.value; // corners (u0 v0) (u1 v0) (u1 v1) (u0 v1)
    const int* c = piece.nearest;
    const double va[4] = { d[0], m[0], m[4], m[3] }, vb[4] = { m[0], d[1], m[1], m[4] },
                 vc[4] = { m[4], m[1], d[2], m[2] }, vd[4] = { m[3], m[4], m[2], d[3] };
    const int ta[4] = { c[0], t[0], t[4], t[3] }, tb[4] = { t[0], c[1], t[1], t[4] }, tc[4] = { t[4], t[1], c[2], t[2] },
              td[4] = { t[3], t[4], t[2], c[3] };
    children.push_back(this->PatchPiece(piece.element, u0, v0, um, vm, va, ta));
    children.push_back(this->PatchPiece(piece.element, um, v0, u1, vm, vb, tb));
    children.push_back(this->PatchPiece(piece.element, um, vm, u1, v1, vc, tc));
    children.push_back(this->PatchPiece(piece.element, u0, vm, um, v1, vd, td));
  }
  Piece TrianglePiece(const SurfaceCorner& a, const SurfaceCorner& b, const SurfaceCorner& c) const
  {
    Piece piece;
    const SurfaceCorner* corners[3] = { &a, &b, &c };
    for (int k = 0; k < 3; ++k)
    {
      piece.corner[k] = corners[k]->point;
      piece.value[k] = corners[k]->value;
      piece.nearest[k] = corners[k]->nearest;
    }
    piece.bound = HullBound(piece.corner, piece.value, piece.nearest, 3, this->toHex);
    return piece;
  }
  SurfaceCorner CornerAt(const Eigen::Vector3d& p)
  {
    const double value = this->HexDistance(p);
    return SurfaceCorner{ p, value, this->triangle };
  }
  void SampleTriangle(const Triangle& t, double& sum, long long& count, std::priority_queue<Piece>& pieces)
  {
    const int n = this->n;
    const Vec3& a = this->surface.Point(t[0]);
    const Vec3& b = this->surface.Point(t[1]);
    const Vec3& c = this->surface.Point(t[2]);
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        const double dist = this->HexDistance(TriangleGridPoint(a, b, c, i, j, n));
        this->grid[i * (n + 1) + j] = dist;
        this->gridNearest[i * (n + 1) + j] = this->triangle;
        if (dist > this->r.surfaceToHexMax)
        {
          this->r.surfaceToHexMax = dist;
          this->r.surfaceToHexWorst = TriangleGridPoint(a, b, c, i, j, n);
        }
        sum += dist;
        ++count;
      }
    }
    if (this->tolerance <= 0.0) return;
    // The n^2 sub-triangles: (i,j) (i+1,j) (i,j+1) and, where it exists, (i+1,j) (i+1,j+1) (i,j+1).
    auto corner = [&](int i, int j) {
      return SurfaceCorner{ TriangleGridPoint(a, b, c, i, j, n), this->grid[i * (n + 1) + j],
        this->gridNearest[i * (n + 1) + j] };
    };
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; i + j < n; ++j)
      {
        Piece up = this->TrianglePiece(corner(i, j), corner(i + 1, j), corner(i, j + 1));
        if (up.bound > this->r.surfaceToHexMax + this->tolerance) pieces.push(std::move(up));
        if (i + j + 2 <= n)
        {
          Piece down = this->TrianglePiece(corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1));
          if (down.bound > this->r.surfaceToHexMax + this->tolerance) pieces.push(std::move(down));
        }
      }
    }
  }
  // The four sub-triangles of a triangle piece, with the distances at its edge midpoints.
  void SplitTrianglePiece(const Piece& piece, std::vector<Piece>& children)
  {
    SurfaceCorner p[3];
    for (int k = 0; k < 3; ++k) p[k] = SurfaceCorner{ piece.corner[k], piece.value[k], piece.nearest[k] };
    const SurfaceCorner ab = this->CornerAt(0.5 * (p[0].point + p[1].point)),
                        bc = this->CornerAt(0.5 * (p[1].point + p[2].point)),
                        ca = this->CornerAt(0.5 * (p[2].point + p[0].point));
    children.push_back(this->TrianglePiece(p[0], ab, ca));
    children.push_back(this->TrianglePiece(ab, p[1], bc));
    children.push_back(this->TrianglePiece(ca, bc, p[2]));
    children.push_back(this->TrianglePiece(ab, bc, ca));
  }

  const HexMesh& hexes;
  const std::vector<Quad>& quads;
  const std::vector<int>& boundaryHex;
  const TriangleMesh& surface;
  const int n;
  const double tolerance;
  HexSurfaceDistanceResult& r;
  TriangleClosestPoint toSurface, toHex;
  long long budget = 0;
  // The last query's closest point and triangle.
  Eigen::Vector3d closest;
  int triangle = 0;
  // The distances and closest triangles of the current quad's or triangle's grid points.
  std::vector<double> grid;
  std::vector<int> gridNearest;
};
} // namespace

HexSurfaceDistanceResult ComputeHexSurfaceDistance(
  const HexMesh& hexes, const TriangleMesh& surface, int n, double relativeTolerance)
{
  n = std::max(1, n);
  HexSurfaceDistanceResult r;
  std::vector<int> boundaryHex;
  const std::vector<Quad> quads = hexes.BoundaryQuads(&boundaryHex);
  if (quads.empty() || surface.NumberOfTriangles() == 0)
  {
    return r;
  }
  const double diagonal = surface.BoundingBoxDiagonal();
  const double tolerance = relativeTolerance > 0.0 ? relativeTolerance * diagonal : 0.0;
  TwoSidedDistance distance(hexes, quads, boundaryHex, surface, n, tolerance, r);
  distance.MeasureHexToSurface();
  distance.MeasureSurfaceToHex();
  r.hausdorff = std::max(r.hexToSurfaceMax, r.surfaceToHexMax);
  r.hausdorffPoint = r.hexToSurfaceMax >= r.surfaceToHexMax ? r.hexToSurfaceWorst : r.surfaceToHexWorst;
  r.relativeHausdorff = diagonal > 0.0 ? r.hausdorff / diagonal : 0.0;
  r.relativeCertifiedTolerance = diagonal > 0.0 ? r.certifiedTolerance / diagonal : 0.0;
  r.certified = tolerance > 0.0 && r.certifiedTolerance <= tolerance;
  return r;
}

} // namespace polycube
