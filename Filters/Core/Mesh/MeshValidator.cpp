#include "MeshValidator.h"
#include "UnionFind.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace polycube
{
namespace
{

std::string Count(int n, const char* singular, const char* plural)
{
  std::ostringstream out;
  out << n << ' ' << (n == 1 ? singular : plural);
  return out.str();
}

// One run of the checks on one mesh. Each step fills its counts of the report and adds its
// errors and warnings; later steps rely on what earlier ones found (the points used, the
// adjacency, whether the topology allows orienting the surface).
class MeshChecks
{
public:
  MeshChecks(TriangleMesh& mesh, double degeneracyTolerance, bool repair, ValidationReport& report)
    : mesh(mesh), degeneracyTolerance(degeneracyTolerance), repair(repair), r(report), nv(mesh.NumberOfPoints()),
      nt(mesh.NumberOfTriangles())
  {
  }

  /// False when a triangle corner refers to no point: nothing else can be checked safely.
  bool CheckIndices();
  /// Points: used, finite.
  void CheckPoints();
  /// Degenerate and duplicate triangles.
  void CheckTriangles();
  /// Boundary and non-manifold edges (builds the adjacency).
  void CheckEdges();
  /// Pinched vertices: the triangles around a vertex must form one fan through manifold edges.
  void CheckPinchedVertices();
  /// Components over shared vertices (so that pieces joined only at a vertex or a non-manifold
  /// edge still count as one; those defects are reported by the checks above). Several closed
  /// components may be one solid with cavities: CheckVolume decides.
  void CountComponents();
  /// Orientation: neighbours across a manifold edge must traverse it in opposite directions;
  /// repairs it when the surface is orientable and repair is on.
  void CheckOrientation();
  /// The enclosed volume must be positive (flipped when negative and repair is on). Several
  /// components must be one outer shell with the others nested inside it, not inside each
  /// other (cavities); the outer shell is then oriented outward, the inner ones into their
  /// cavity, so that every triangle faces away from the solid.
  void CheckVolume();
  /// Euler characteristic, and the genus when the surface passed.
  void Finish();

private:
  // Used points at exactly the position of another used point.
  int CountCoincidentPoints() const;
  // Does neighbour n of t (across t's edge k) run that edge the other way?
  bool Agrees(int t, int k, int n) const
  {
    const int a = this->mesh.Tri(t)[k];
    const int b = this->mesh.Tri(t)[(k + 1) % 3];
    const int la = this->mesh.LocalIndex(n, a);
    return this->mesh.Tri(n)[(la + 2) % 3] == b; // n runs b -> a
  }
  // Per triangle, whether to reverse it so that the orientation of triangle 0 propagates to
  // all; sets r.nonOrientable on a contradiction.
  std::vector<signed char> ConsistentFlips();
  bool TopologyOk() const
  {
    return this->ShellsOk() && (this->r.components == 1 || this->mayBeCavities);
  }
  // Every component closed and manifold, no degenerate or duplicate triangle.
  bool ShellsOk() const
  {
    return this->r.boundaryEdges == 0 && this->r.nonManifoldEdges == 0 && this->r.nonManifoldVertices == 0 &&
      this->r.degenerateTriangles == 0 && this->r.duplicateTriangles == 0;
  }
  // Several components: one solid with cavities, or an error.
  void CheckShells();
  // Generalised winding number of the triangles of component c around point p (1 inside a
  // closed outward shell, 0 outside).
  double WindingNumber(int c, const Vec3& p) const;
  void FlipComponent(int c);

  TriangleMesh& mesh;
  const double degeneracyTolerance;
  const bool repair;
  ValidationReport& r;
  const int nv;
  const int nt;
  std::vector<char> used;
  std::vector<int> triangleComponent; // component index of every triangle, 0..components-1
  bool mayBeCavities = false;         // several closed components, nesting not checked yet
  std::vector<std::vector<int>> shellTriangles; // triangles of each component (CheckShells)
};

bool MeshChecks::CheckIndices()
{
  for (const Triangle& tri : this->mesh.Triangles())
  {
    for (int v : tri)
    {
      this->r.invalidIndices += (v < 0 || v >= this->nv);
    }
  }
  if (this->r.invalidIndices > 0)
  {
    this->r.errors.push_back(Count(this->r.invalidIndices, "triangle corner refers", "triangle corners refer") +
      " to no point");
    return false;
  }
  return true;
}

void MeshChecks::CheckPoints()
{
  this->used.assign(this->nv, 0);
  for (const Triangle& tri : this->mesh.Triangles())
  {
    for (int v : tri)
    {
      this->used[v] = 1;
    }
  }
  for (int v = 0; v < this->nv; ++v)
  {
    if (!this->used[v])
    {
      ++this->r.unusedPoints;
    }
    else if (!this->mesh.Point(v).allFinite())
    {
      ++this->r.nonFinitePoints;
    }
  }
  if (this->r.nonFinitePoints > 0)
  {
    this->r.errors.push_back(
      Count(this->r.nonFinitePoints, "point has", "points have") + " a NaN or infinite coordinate");
  }
  if (this->r.unusedPoints > 0)
  {
    this->r.warnings.push_back(
      Count(this->r.unusedPoints, "point is", "points are") + " used by no triangle (ignored)");
  }
}

void MeshChecks::CheckTriangles()
{
  std::vector<std::array<int, 3>> sortedTriangles(this->nt);
  for (int t = 0; t < this->nt; ++t)
  {
    const Triangle& tri = this->mesh.Tri(t);
    std::array<int, 3> s = tri;
    std::sort(s.begin(), s.end());
    sortedTriangles[t] = s;
    if (s[0] == s[1] || s[1] == s[2])
    {
      ++this->r.degenerateTriangles;
      continue;
    }
    if (this->r.nonFinitePoints > 0)
    {
      continue;
    }
    const Vec3& a = this->mesh.Point(tri[0]);
    const Vec3& b = this->mesh.Point(tri[1]);
    const Vec3& c = this->mesh.Point(tri[2]);
    const double longest = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    const double twiceArea = (b - a).cross(c - a).norm();
    if (!(twiceArea > this->degeneracyTolerance * longest))
    {
      ++this->r.degenerateTriangles;
    }
  }
  std::sort(sortedTriangles.begin(), sortedTriangles.end());
  for (int t = 1; t < this->nt; ++t)
  {
    this->r.duplicateTriangles += sortedTriangles[t] == sortedTriangles[t - 1];
  }
  if (this->r.degenerateTriangles > 0)
  {
    this->r.errors.push_back(Count(this->r.degenerateTriangles, "degenerate triangle", "degenerate triangles") +
      " (repeated vertex or zero area)");
  }
  if (this->r.duplicateTriangles > 0)
  {
    this->r.errors.push_back(Count(this->r.duplicateTriangles, "duplicate triangle", "duplicate triangles"));
  }
}

void MeshChecks::CheckEdges()
{
  this->mesh.BuildAdjacency();
  for (int e = 0; e < this->mesh.NumberOfEdges(); ++e)
  {
    const int valence = this->mesh.EdgeValence(e);
    this->r.boundaryEdges += valence == 1;
    this->r.nonManifoldEdges += valence > 2;
  }
  if (this->r.boundaryEdges > 0)
  {
    // Readers that split vertices along texture seams (OBJ) leave coincident points behind:
    // say so, since merging them is the fix.
    this->r.coincidentPoints = this->CountCoincidentPoints();
    std::string message = "open surface: " + Count(this->r.boundaryEdges, "boundary edge", "boundary edges");
    if (this->r.coincidentPoints > 0)
    {
      message += " (" + Count(this->r.coincidentPoints, "point coincides", "points coincide") +
        " with another: merge coincident points, e.g. with ParaView's Clean filter, if the surface is closed)";
    }
    this->r.errors.push_back(message);
  }
  if (this->r.nonManifoldEdges > 0)
  {
    this->r.errors.push_back(Count(this->r.nonManifoldEdges, "non-manifold edge", "non-manifold edges") +
      " (shared by three or more triangles)");
  }
}

int MeshChecks::CountCoincidentPoints() const
{
  std::vector<int> order;
  for (int v = 0; v < this->nv; ++v)
  {
    if (this->used[v])
    {
      order.push_back(v);
    }
  }
  const TriangleMesh& m = this->mesh;
  auto less = [&m](int a, int b) {
    const Vec3& p = m.Point(a);
    const Vec3& q = m.Point(b);
    return p.x() != q.x() ? p.x() < q.x() : (p.y() != q.y() ? p.y() < q.y() : p.z() < q.z());
  };
  std::sort(order.begin(), order.end(), less);
  int coincident = 0;
  for (size_t i = 1; i < order.size(); ++i)
  {
    coincident += m.Point(order[i]) == m.Point(order[i - 1]);
  }
  return coincident;
}

void MeshChecks::CheckPinchedVertices()
{
  std::vector<int> fanParent;
  for (int v = 0; v < this->nv; ++v)
  {
    const int* begin = this->mesh.VertexTrianglesBegin(v);
    const int valence = this->mesh.VertexValence(v);
    if (valence < 2)
    {
      continue;
    }
    fanParent.resize(valence);
    std::iota(fanParent.begin(), fanParent.end(), 0);
    for (int i = 0; i < valence; ++i)
    {
      const int t = begin[i];
      for (int k = 0; k < 3; ++k)
      {
        const int n = this->mesh.TriangleNeighbor(t, k);
        const bool edgeHasV = this->mesh.Tri(t)[k] == v || this->mesh.Tri(t)[(k + 1) % 3] == v;
        if (n < 0 || !edgeHasV)
        {
          continue;
        }
        const int j = static_cast<int>(std::find(begin, begin + valence, n) - begin);
        if (j < valence)
        {
          fanParent[FindRoot(fanParent, i)] = FindRoot(fanParent, j);
        }
      }
    }
    int fans = 0;
    for (int i = 0; i < valence; ++i)
    {
      fans += FindRoot(fanParent, i) == i;
    }
    this->r.nonManifoldVertices += fans > 1;
  }
  if (this->r.nonManifoldVertices > 0)
  {
    this->r.errors.push_back(
      Count(this->r.nonManifoldVertices, "non-manifold (pinched) vertex", "non-manifold (pinched) vertices"));
  }
}

void MeshChecks::CountComponents()
{
  std::vector<int> parent(this->nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Triangle& tri : this->mesh.Triangles())
  {
    parent[FindRoot(parent, tri[0])] = FindRoot(parent, tri[1]);
    parent[FindRoot(parent, tri[1])] = FindRoot(parent, tri[2]);
  }
  std::vector<int> componentOfRoot(this->nv, -1);
  for (int v = 0; v < this->nv; ++v)
  {
    if (this->used[v] && FindRoot(parent, v) == v)
    {
      componentOfRoot[v] = this->r.components++;
    }
  }
  this->triangleComponent.resize(this->nt);
  for (int t = 0; t < this->nt; ++t)
  {
    this->triangleComponent[t] = componentOfRoot[FindRoot(parent, this->mesh.Tri(t)[0])];
  }
  if (this->r.components > 1)
  {
    if (this->ShellsOk())
    {
      this->mayBeCavities = true; // decided by CheckShells once the shells are oriented
    }
    else
    {
      this->r.errors.push_back(
        "the surface has " + std::to_string(this->r.components) + " connected components (expected 1)");
    }
  }
}

void MeshChecks::CheckOrientation()
{
  for (int t = 0; t < this->nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int n = this->mesh.TriangleNeighbor(t, k);
      if (n > t && !this->Agrees(t, k, n))
      {
        ++this->r.inconsistentEdges;
      }
    }
  }
  if (this->r.inconsistentEdges == 0 || !this->TopologyOk())
  {
    return;
  }
  const std::vector<signed char> flip = this->ConsistentFlips();
  if (this->r.nonOrientable)
  {
    this->r.errors.push_back("non-orientable surface (" +
      Count(this->r.inconsistentEdges, "edge with inconsistent orientation", "edges with inconsistent orientation") +
      ")");
  }
  else if (this->repair)
  {
    std::vector<Vec3> points = this->mesh.Points();
    std::vector<Triangle> triangles = this->mesh.Triangles();
    int flipped = 0;
    for (int t = 0; t < this->nt; ++t)
    {
      if (flip[t])
      {
        std::swap(triangles[t][1], triangles[t][2]);
        ++flipped;
      }
    }
    this->mesh.SetGeometry(std::move(points), std::move(triangles));
    this->mesh.BuildAdjacency();
    this->r.reorientedConsistently = true;
    this->r.warnings.push_back("inconsistent orientation on " + Count(this->r.inconsistentEdges, "edge", "edges") +
      ": " + Count(flipped, "triangle was", "triangles were") + " reversed");
  }
  else
  {
    this->r.errors.push_back("inconsistent orientation on " + Count(this->r.inconsistentEdges, "edge", "edges"));
  }
}

std::vector<signed char> MeshChecks::ConsistentFlips()
{
  std::vector<signed char> flip(this->nt, -1);
  std::vector<int> stack = { 0 };
  flip[0] = 0;
  int nextSeed = 1; // each further component starts at its first triangle
  while (!this->r.nonOrientable)
  {
    if (stack.empty())
    {
      while (nextSeed < this->nt && flip[nextSeed] >= 0)
      {
        ++nextSeed;
      }
      if (nextSeed == this->nt)
      {
        break;
      }
      flip[nextSeed] = 0;
      stack.push_back(nextSeed);
    }
    const int t = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k)
    {
      const int n = this->mesh.TriangleNeighbor(t, k);
      const signed char want = static_cast<signed char>(flip[t] ^ (this->Agrees(t, k, n) ? 0 : 1));
      if (flip[n] < 0)
      {
        flip[n] = want;
        stack.push_back(n);
      }
      else if (flip[n] != want)
      {
        this->r.nonOrientable = true;
        break;
      }
    }
  }
  return flip;
}

void MeshChecks::CheckVolume()
{
  if (!this->TopologyOk() || this->r.nonOrientable || this->r.nonFinitePoints != 0 ||
    (this->r.inconsistentEdges != 0 && !this->r.reorientedConsistently))
  {
    return;
  }
  if (this->mayBeCavities)
  {
    this->CheckShells();
    return;
  }
  // A closed surface that encloses no volume (two layers on top of each other, e.g. an
  // octahedron with its two apexes at one point) has no inside: orientation is undefined.
  const double volume = this->mesh.SignedVolume();
  const double diagonal = this->mesh.BoundingBoxDiagonal();
  if (!(std::abs(volume) > 1e-12 * diagonal * diagonal * diagonal))
  {
    std::ostringstream message;
    message << "the surface encloses no volume (signed volume " << volume << "): it is flat or overlaps itself";
    this->r.errors.push_back(message.str());
  }
  else if (volume < 0)
  {
    if (this->repair)
    {
      this->mesh.FlipOrientation();
      this->r.flippedInward = true;
      this->r.warnings.push_back("the surface was oriented inward (negative volume): every triangle was reversed");
    }
    else
    {
      this->r.errors.push_back("the surface is oriented inward (negative volume)");
    }
  }
}

double MeshChecks::WindingNumber(int c, const Vec3& p) const
{
  // Van Oosterom and Strackee: the solid angle of each triangle seen from p.
  double total = 0.0;
  for (int t : this->shellTriangles[c])
  {
    const Triangle& tri = this->mesh.Tri(t);
    const Vec3 a = this->mesh.Point(tri[0]) - p, b = this->mesh.Point(tri[1]) - p, c3 = this->mesh.Point(tri[2]) - p;
    const double la = a.norm(), lb = b.norm(), lc = c3.norm();
    const double numerator = a.dot(b.cross(c3));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c3) * la + c3.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * 3.14159265358979323846);
}

void MeshChecks::FlipComponent(int c)
{
  std::vector<Triangle> triangles = this->mesh.Triangles();
  for (int t = 0; t < this->nt; ++t)
  {
    if (this->triangleComponent[t] == c)
    {
      std::swap(triangles[t][1], triangles[t][2]);
    }
  }
  std::vector<Vec3> points = this->mesh.Points();
  this->mesh.SetGeometry(std::move(points), std::move(triangles));
  this->mesh.BuildAdjacency();
}

void MeshChecks::CheckShells()
{
  const int count = this->r.components;
  std::vector<double> volume(count, 0.0);
  std::vector<std::vector<int>> shellVertices(count);
  this->shellTriangles.assign(count, {});
  for (int t = 0; t < this->nt; ++t)
  {
    const Triangle& tri = this->mesh.Tri(t);
    const int c = this->triangleComponent[t];
    volume[c] += this->mesh.Point(tri[0]).dot(this->mesh.Point(tri[1]).cross(this->mesh.Point(tri[2]))) / 6.0;
    this->shellTriangles[c].push_back(t);
    shellVertices[c].push_back(tri[0]);
  }
  int outer = 0;
  for (int c = 1; c < count; ++c)
  {
    outer = std::abs(volume[c]) > std::abs(volume[outer]) ? c : outer;
  }
  const double diagonal = this->mesh.BoundingBoxDiagonal();
  int flat = 0;
  for (int c = 0; c < count; ++c)
  {
    flat += std::abs(volume[c]) > 1e-12 * diagonal * diagonal * diagonal ? 0 : 1;
  }
  if (flat > 0)
  {
    this->r.errors.push_back(Count(flat, "shell encloses", "shells enclose") + " no volume: flat or overlapping itself");
    return;
  }
  // Every other shell strictly inside the outer one and outside the other inner ones. The
  // winding number of a closed shell is +-1 inside, 0 outside, whatever its orientation, and
  // in between on the shell itself: tested on up to 16 vertices of each shell, an in-between
  // value means that two shells touch or cross.
  const int samples = std::max(1, std::min(16, 4096 / count));
  bool touching = false;
  bool nested = true;
  auto test = [&](int c, int d) {
    const std::vector<int>& vertices = shellVertices[c];
    for (int k = 0; k < samples && nested && !touching; ++k)
    {
      const int v = vertices[vertices.size() * k / samples];
      const double w = std::abs(this->WindingNumber(d, this->mesh.Point(v)));
      touching = w > 0.01 && std::abs(w - 1.0) > 0.01;
      nested = nested && (d == outer ? w > 0.5 : w < 0.5);
    }
  };
  for (int c = 0; c < count && nested && !touching; ++c)
  {
    if (c != outer)
    {
      test(c, outer);
    }
  }
  for (int c = 0; c < count && nested && !touching; ++c)
  {
    for (int d = 0; d < count && nested && !touching; ++d)
    {
      if (c != outer && d != outer && c != d)
      {
        test(c, d);
      }
    }
  }
  if (touching)
  {
    this->r.errors.push_back("the surface has " + std::to_string(count) +
      " connected components (expected 1) that touch or cross each other");
    return;
  }
  if (!nested)
  {
    this->r.errors.push_back("the surface has " + std::to_string(count) + " connected components (expected 1)");
    return;
  }
  // Every triangle faces away from the solid: the outer shell outward, the cavities' inward.
  int flipped = 0;
  for (int c = 0; c < count; ++c)
  {
    if ((c == outer) != (volume[c] > 0))
    {
      if (!this->repair)
      {
        this->r.errors.push_back(c == outer ? "the surface is oriented inward (negative volume)"
                                            : "a cavity's shell faces into the solid");
        continue;
      }
      this->FlipComponent(c);
      ++flipped;
    }
  }
  if (flipped > 0)
  {
    this->r.flippedInward = true;
    this->r.warnings.push_back(Count(flipped, "shell was", "shells were") + " reversed so that every triangle faces " +
      "away from the solid (the outer shell outward, its cavities' shells into them)");
  }
  this->r.cavities = count - 1;
}

void MeshChecks::Finish()
{
  const int usedPoints = this->nv - this->r.unusedPoints;
  this->r.eulerCharacteristic = usedPoints - this->mesh.NumberOfEdges() + this->nt;
  if (this->r.errors.empty())
  {
    // Summed over the shells (each closed: chi = 2 - 2 g).
    this->r.genus = (2 * this->r.components - this->r.eulerCharacteristic) / 2;
  }
}

} // namespace

std::string ValidationReport::ErrorSummary() const
{
  std::string summary;
  for (const std::string& e : this->errors)
  {
    summary += (summary.empty() ? "" : "; ") + e;
  }
  return summary;
}

ValidationReport MeshValidator::Check(const TriangleMesh& mesh) const
{
  TriangleMesh copy(mesh.Points(), mesh.Triangles());
  return this->Run(copy, false);
}

ValidationReport MeshValidator::CheckAndOrient(TriangleMesh& mesh) const
{
  return this->Run(mesh, true);
}

ValidationReport MeshValidator::Run(TriangleMesh& mesh, bool repair) const
{
  ValidationReport r;
  r.numberOfPoints = mesh.NumberOfPoints();
  r.numberOfTriangles = mesh.NumberOfTriangles();
  if (r.numberOfTriangles == 0)
  {
    r.errors.push_back("empty mesh: 0 triangles");
    return r;
  }
  MeshChecks checks(mesh, this->DegeneracyTolerance, repair, r);
  if (!checks.CheckIndices())
  {
    return r;
  }
  checks.CheckPoints();
  checks.CheckTriangles();
  checks.CheckEdges();
  checks.CheckPinchedVertices();
  checks.CountComponents();
  checks.CheckOrientation();
  checks.CheckVolume();
  checks.Finish();
  return r;
}

} // namespace polycube
