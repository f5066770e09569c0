#include "Tetrahedralizer.h"

#include "SimplexKeys.h"
#include "SurfaceSelfIntersection.h"
#include "UnionFind.h"

#include <tetgen.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <cstdio>
#include <unordered_map>

namespace polycube
{

namespace
{
const char* TetGenErrorText(int code)
{
  switch (code)
  {
    case 1: return "out of memory";
    case 2: return "internal error";
    case 3: return "a self-intersection of the input surface";
    case 4: return "a very small input feature size";
    case 5: return "two very close input facets";
    case 10: return "an input error";
    default: return "unknown error";
  }
}

// Why TetGen cannot be given `surface` (empty when it can): too small, too many points for the
// face keys, bad or repeated vertex indices, not a closed 2-manifold, or no positive volume.
std::string CheckSurface(const TriangleMesh& surface)
{
  const int nv = surface.NumberOfPoints();
  const int nt = surface.NumberOfTriangles();
  if (nv < 4 || nt < 4)
  {
    return "Tetrahedralizer: the surface has fewer than 4 points or triangles.";
  }
  if (nv >= (1 << 21))
  {
    return "Tetrahedralizer: more than 2^21 surface points are not supported.";
  }
  for (const Triangle& tri : surface.Triangles())
  {
    for (int k = 0; k < 3; ++k)
    {
      if (tri[k] < 0 || tri[k] >= nv)
      {
        return "Tetrahedralizer: a triangle has an out-of-range vertex index.";
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      return "Tetrahedralizer: the surface has a triangle with a repeated vertex.";
    }
  }
  for (int e = 0; e < surface.NumberOfEdges(); ++e)
  {
    if (surface.EdgeValence(e) != 2)
    {
      return "Tetrahedralizer: the surface is not a closed 2-manifold (edge " + std::to_string(e) + " has " +
        std::to_string(surface.EdgeValence(e)) + " triangles).";
    }
  }
  const double enclosed = surface.SignedVolume();
  if (!(enclosed > 0.0))
  {
    return "Tetrahedralizer: the surface encloses no positive volume (inward or degenerate).";
  }
  return std::string();
}

// One point inside each cavity of a solid with cavities (a shell facing into itself: negative
// signed volume; MeshValidator orients them so), for TetGen's hole list: without it TetGen
// would fill the cavities with tets too. The point lies just off the cavity side of the largest
// triangle of the shell, a hundredth of its shortest edge away.
std::vector<Vec3> CavityPoints(const TriangleMesh& surface)
{
  const int nv = surface.NumberOfPoints();
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Triangle& tri : surface.Triangles())
  {
    parent[FindRoot(parent, tri[0])] = FindRoot(parent, tri[1]);
    parent[FindRoot(parent, tri[1])] = FindRoot(parent, tri[2]);
  }
  std::map<int, double> volume, largestArea;
  std::map<int, int> largest;
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    const Triangle& tri = surface.Tri(t);
    const int shell = FindRoot(parent, tri[0]);
    const Vec3& a = surface.Point(tri[0]);
    volume[shell] += a.dot(surface.Point(tri[1]).cross(surface.Point(tri[2]))) / 6.0;
    const double area = surface.TriangleArea(t);
    if (area > largestArea[shell])
    {
      largestArea[shell] = area;
      largest[shell] = t;
    }
  }
  std::vector<Vec3> points;
  if (volume.size() < 2)
  {
    return points;
  }
  for (const auto& shell : volume)
  {
    if (shell.second >= 0.0)
    {
      continue;
    }
    const Triangle& tri = surface.Tri(largest[shell.first]);
    const Vec3 a = surface.Point(tri[0]), b = surface.Point(tri[1]), c = surface.Point(tri[2]);
    const double shortest = std::min({ (b - a).norm(), (c - b).norm(), (a - c).norm() });
    // The shell faces into its cavity, so its normal points into the cavity.
    points.push_back((a + b + c) / 3.0 + 0.01 * shortest * (b - a).cross(c - a).normalized());
  }
  return points;
}

// The points and triangles of `surface` as a piecewise linear complex, one facet per triangle
// (marker: triangle + 1), and a hole point in each cavity.
void FillTetGenInput(const TriangleMesh& surface, tetgenio& in)
{
  const int nv = surface.NumberOfPoints();
  const int nt = surface.NumberOfTriangles();
  in.firstnumber = 0;
  in.numberofpoints = nv;
  in.pointlist = new REAL[3 * nv];
  for (int v = 0; v < nv; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      in.pointlist[3 * v + d] = surface.Point(v)[d];
    }
  }
  in.numberoffacets = nt;
  in.facetlist = new tetgenio::facet[nt];
  in.facetmarkerlist = new int[nt];
  for (int t = 0; t < nt; ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    f.numberofholes = 0;
    f.holelist = nullptr;
    tetgenio::polygon& p = f.polygonlist[0];
    p.numberofvertices = 3;
    p.vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      p.vertexlist[k] = surface.Tri(t)[k];
    }
    in.facetmarkerlist[t] = t + 1;
  }
  const std::vector<Vec3> cavities = CavityPoints(surface);
  if (!cavities.empty())
  {
    in.numberofholes = static_cast<int>(cavities.size());
    in.holelist = new REAL[3 * cavities.size()];
    for (size_t h = 0; h < cavities.size(); ++h)
    {
      for (int d = 0; d < 3; ++d)
      {
        in.holelist[3 * h + d] = cavities[h][d];
      }
    }
  }
}

// Runs TetGen with `switches` on `in` into `result`. Returns why it failed (empty on success):
// the surface intersects itself, or TetGen threw.
// TetGen's run itself, as it would run in this process. Returns why it failed (empty on success).
std::string TetGenPasses(const TriangleMesh& surface, std::string& switches, tetgenio& in, tetgenio& result)
{
  try
  {
    // The "d" pass only detects intersecting facets and returns normally. The exact detection
    // pass is slow on large surfaces (n^1.65); a fast conservative screen skips it when the
    // surface is certainly simple.
    if (!SurfaceIsCertainlySimple(surface, 1e-9 * surface.BoundingBoxDiagonal()))
    {
      tetgenio check;
      char detect[] = "pdzQ";
      tetrahedralize(detect, &in, &check);
      if (check.numberoftrifaces > 0)
      {
        return "Tetrahedralizer: the surface intersects itself (" + std::to_string(check.numberoftrifaces) +
          " intersecting triangles).";
      }
    }
    tetrahedralize(switches.data(), &in, &result);
  }
  catch (int code)
  {
    return std::string("Tetrahedralizer: TetGen stopped with ") + TetGenErrorText(code) + " (code " +
      std::to_string(code) + ").";
  }
  catch (const std::exception& e)
  {
    return std::string("Tetrahedralizer: TetGen threw: ") + e.what();
  }
  catch (...)
  {
    return "Tetrahedralizer: TetGen threw an unknown exception.";
  }
  return std::string();
}

bool WriteAll(int fd, const void* data, size_t size)
{
  const char* bytes = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t written = write(fd, bytes, size);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return false;
    }
    bytes += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

// The child's side: TetGen's passes, then the outcome on `fd` -- a message, or the points and
// tets -- and _exit (no atexit handlers, no flush of the parent's buffers).
[[noreturn]] void RunTetGenChild(int fd, const TriangleMesh& surface, std::string& switches, tetgenio& in)
{
  // Fault injection for the tests of the containment: no known input reaches TetGen's fatal
  // errors past the checks above, so the tests make the child die as TetGen's double free does.
  if (const char* fault = std::getenv("POLYCUBE_FAULT_INJECTION"))
  {
    if (std::string(fault) == "tetgen-crash")
    {
      std::abort();
    }
  }
  tetgenio result;
  const std::string problem = TetGenPasses(surface, switches, in, result);
  const std::int64_t header[4] = { static_cast<std::int64_t>(problem.size()), result.numberofpoints,
    result.numberoftetrahedra, result.numberofcorners };
  bool ok = WriteAll(fd, header, sizeof(header)) && WriteAll(fd, problem.data(), problem.size());
  if (ok && problem.empty())
  {
    ok = WriteAll(fd, result.pointlist, sizeof(double) * 3 * static_cast<size_t>(std::max(0, result.numberofpoints))) &&
      WriteAll(fd, result.tetrahedronlist,
        sizeof(int) * static_cast<size_t>(std::max(0, result.numberofcorners)) *
          static_cast<size_t>(std::max(0, result.numberoftetrahedra)));
  }
  close(fd);
  _exit(ok ? 0 : 1);
}

// Runs TetGen in a child process and reads its points and tets into `result`. Debian's TetGen
// 1.5 frees its memory twice when it stops on an error (terminatetetgen frees, then the
// unwinding destructor frees again), which would end this process -- ParaView, with the user's
// session -- instead of throwing; in a child only the child ends, and its end is the error.
std::string RunTetGen(const TriangleMesh& surface, std::string& switches, tetgenio& in, tetgenio& result)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    return "Tetrahedralizer: cannot create a pipe for TetGen's process.";
  }
  const pid_t child = fork();
  if (child < 0)
  {
    close(fds[0]);
    close(fds[1]);
    return "Tetrahedralizer: cannot start TetGen's process.";
  }
  if (child == 0)
  {
    close(fds[0]);
    RunTetGenChild(fds[1], surface, switches, in);
  }
  close(fds[1]);
  std::vector<char> bytes;
  char buffer[1 << 16];
  for (;;)
  {
    const ssize_t got = read(fds[0], buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got <= 0)
    {
      break;
    }
    bytes.insert(bytes.end(), buffer, buffer + got);
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (WIFSIGNALED(status))
  {
    return "Tetrahedralizer: TetGen crashed on this surface (signal " + std::to_string(WTERMSIG(status)) +
      ", in its own process; nothing else is affected): it could not tetrahedralise it. Parts of the surface "
      "that nearly touch or tiny features are the usual cause: remesh the surface (Polycube Surface "
      "Remeshing, polycube run --remesh).";
  }
  std::int64_t header[4];
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.size() < sizeof(header))
  {
    return "Tetrahedralizer: TetGen's process ended without a result.";
  }
  std::memcpy(header, bytes.data(), sizeof(header));
  const size_t messageSize = static_cast<size_t>(header[0]);
  if (messageSize > 0)
  {
    return std::string(bytes.data() + sizeof(header), std::min(messageSize, bytes.size() - sizeof(header)));
  }
  const size_t points = static_cast<size_t>(std::max<std::int64_t>(0, header[1]));
  const size_t tets = static_cast<size_t>(std::max<std::int64_t>(0, header[2]));
  const size_t corners = static_cast<size_t>(std::max<std::int64_t>(0, header[3]));
  const size_t pointBytes = sizeof(double) * 3 * points, tetBytes = sizeof(int) * corners * tets;
  if (bytes.size() != sizeof(header) + pointBytes + tetBytes)
  {
    return "Tetrahedralizer: TetGen's process sent an incomplete result.";
  }
  result.numberofpoints = static_cast<int>(points);
  result.numberoftetrahedra = static_cast<int>(tets);
  result.numberofcorners = static_cast<int>(corners);
  result.pointlist = new REAL[3 * points];
  std::memcpy(result.pointlist, bytes.data() + sizeof(header), pointBytes);
  result.tetrahedronlist = new int[corners * tets];
  std::memcpy(result.tetrahedronlist, bytes.data() + sizeof(header) + pointBytes, tetBytes);
  return std::string();
}

// Copies TetGen's points and tets into `out`, every tet positively oriented. Returns why the
// output is unusable (empty when it is not): no tets, input vertices moved, corners out of range
// or a flat tet.
std::string CopyTets(const TriangleMesh& surface, const tetgenio& result, TetMesh& out)
{
  const int nv = surface.NumberOfPoints();
  if (result.numberoftetrahedra <= 0 || result.numberofcorners < 4 || result.numberofpoints < nv)
  {
    return "Tetrahedralizer: TetGen returned no tetrahedra.";
  }
  out = TetMesh();
  out.numberOfSurfacePoints = nv;
  out.points.resize(result.numberofpoints);
  for (int v = 0; v < result.numberofpoints; ++v)
  {
    out.points[v] = Eigen::Vector3d(result.pointlist[3 * v], result.pointlist[3 * v + 1], result.pointlist[3 * v + 2]);
  }
  // Y must keep the input vertices first, bit for bit; anything else breaks the label transfer.
  for (int v = 0; v < nv; ++v)
  {
    if (out.points[v] != surface.Point(v))
    {
      return "Tetrahedralizer: TetGen moved or merged input vertex " + std::to_string(v) +
        " (duplicate points in the input?).";
    }
  }
  out.tets.resize(result.numberoftetrahedra);
  const int corners = result.numberofcorners;
  for (int t = 0; t < result.numberoftetrahedra; ++t)
  {
    Tet tet;
    for (int k = 0; k < 4; ++k)
    {
      tet[k] = result.tetrahedronlist[corners * t + k];
      if (tet[k] < 0 || tet[k] >= result.numberofpoints)
      {
        return "Tetrahedralizer: TetGen returned an out-of-range tet corner.";
      }
    }
    const double vol = TetMesh::SignedVolume(out.points, tet);
    if (vol < 0.0)
    {
      std::swap(tet[2], tet[3]);
    }
    if (vol == 0.0)
    {
      return "Tetrahedralizer: TetGen returned a flat tetrahedron.";
    }
    out.tets[t] = tet;
  }
  return std::string();
}

// Sets the boundary faces of `out` to the input triangles with the tet owning each. The boundary
// faces are the tet faces used once; each must be one input triangle, facing out. Returns why
// they do not match (empty when they do).
std::string MatchBoundaryFaces(const TriangleMesh& surface, TetMesh& out)
{
  const int nt = surface.NumberOfTriangles();
  static const int faceCorners[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  std::unordered_map<uint64_t, int> triangleOfFace;
  triangleOfFace.reserve(2 * nt);
  for (int t = 0; t < nt; ++t)
  {
    const Triangle& tri = surface.Tri(t);
    triangleOfFace.emplace(FaceKey(tri[0], tri[1], tri[2]), t);
  }
  std::unordered_map<uint64_t, int> faceUse;
  faceUse.reserve(4 * out.tets.size());
  for (const Tet& tet : out.tets)
  {
    for (const auto& fc : faceCorners)
    {
      ++faceUse[FaceKey(tet[fc[0]], tet[fc[1]], tet[fc[2]])];
    }
  }
  out.boundaryFaces = surface.Triangles();
  out.boundaryFaceTriangle.resize(nt);
  out.boundaryFaceTet.assign(nt, -1);
  for (int t = 0; t < nt; ++t)
  {
    out.boundaryFaceTriangle[t] = t;
  }
  int boundaryCount = 0;
  for (int t = 0; t < static_cast<int>(out.tets.size()); ++t)
  {
    const Tet& tet = out.tets[t];
    for (const auto& fc : faceCorners)
    {
      const uint64_t key = FaceKey(tet[fc[0]], tet[fc[1]], tet[fc[2]]);
      if (faceUse[key] != 1)
      {
        continue;
      }
      ++boundaryCount;
      const auto it = triangleOfFace.find(key);
      if (it == triangleOfFace.end())
      {
        return "Tetrahedralizer: a boundary face of the tet mesh is not an input triangle.";
      }
      out.boundaryFaceTet[it->second] = t;
      // The input triangle is outward, so the tet's remaining corner must lie behind it.
      const Triangle& tri = surface.Tri(it->second);
      const int opposite = tet[0] + tet[1] + tet[2] + tet[3] - tri[0] - tri[1] - tri[2];
      if (TetMesh::SignedVolume(out.points, { tri[0], tri[1], tri[2], opposite }) >= 0.0)
      {
        return "Tetrahedralizer: input triangle " + std::to_string(it->second) +
          " faces into the volume (inconsistent orientation).";
      }
    }
  }
  if (boundaryCount != nt)
  {
    return "Tetrahedralizer: the tet mesh has " + std::to_string(boundaryCount) + " boundary faces for " +
      std::to_string(nt) + " input triangles.";
  }
  for (int t = 0; t < nt; ++t)
  {
    if (out.boundaryFaceTet[t] < 0)
    {
      return "Tetrahedralizer: input triangle " + std::to_string(t) + " is not on the tet mesh boundary.";
    }
  }
  return std::string();
}
} // namespace

bool Tetrahedralizer::Fail(TetMesh& out, const std::string& why)
{
  out = TetMesh();
  this->message = why;
  return false;
}

std::string Tetrahedralizer::MakeSwitches(const TriangleMesh& surface) const
{
  double volume = this->maxVolume;
  if (volume <= 0.0)
  {
    const double h = std::max(surface.MeanEdgeLength() * this->edgeLengthFactor,
      this->minimumEdgeFraction * surface.BoundingBoxDiagonal());
    volume = h * h * h / (6.0 * std::sqrt(2.0));
  }
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "pzq%.6ga%.9gYQ", this->qualityRatio, volume);
  return buffer;
}

bool Tetrahedralizer::Tetrahedralize(const TriangleMesh& surfaceIn, TetMesh& out)
{
  this->message.clear();
  TriangleMesh copy;
  const TriangleMesh* surface = &surfaceIn;
  if (!surfaceIn.HasAdjacency())
  {
    copy = surfaceIn;
    copy.BuildAdjacency();
    surface = &copy;
  }
  std::string problem = CheckSurface(*surface);
  if (!problem.empty())
  {
    return this->Fail(out, problem);
  }
  this->switches = this->MakeSwitches(*surface);
  tetgenio in, result;
  FillTetGenInput(*surface, in);
  problem = RunTetGen(*surface, this->switches, in, result);
  if (problem.empty())
  {
    problem = CopyTets(*surface, result, out);
  }
  if (problem.empty())
  {
    problem = MatchBoundaryFaces(*surface, out);
  }
  return problem.empty() ? true : this->Fail(out, problem);
}

} // namespace polycube
