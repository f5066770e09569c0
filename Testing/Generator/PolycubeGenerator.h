// Exact polycubes from unions of unit voxels, with ground truth for the validity tests.
//
// The truth (corners V_i, their connectivity, charts, boundary loops and their T_i corners,
// genus) is computed from the unit-square quad mesh of the voxel boundary on integer grid
// points, by counting squares and crease edges and by walking loops with exact integer turns.
// It never looks at triangle angles, so it is independent of any triangle-mesh classifier.
#pragma once

#include "TriangleMesh.h"

#include <array>
#include <string>
#include <vector>

namespace polycube
{
namespace testing
{

/// A unit voxel [x,x+1]x[y,y+1]x[z,z+1], given by its lowest corner.
using Voxel = std::array<int, 3>;

/// One boundary loop of one truth chart.
struct LoopTruth
{
  /// Index of the truth chart (0..numberOfCharts-1).
  int chart = 0;
  /// Outward normal of the chart: 0:+X 1:-X 2:+Y 3:-Y 4:+Z 5:-Z.
  int label = 0;
  /// +1 for the outer loop, -1 for an inner loop (a hole) of the planar chart.
  int delta = 0;
  /// nT[i] = number of T_i corners on this loop, i = 1..4 (nT[0] unused). Only passages
  /// through corners (3 or more crease edges) count.
  std::array<int, 5> nT{};
  /// Number of unit boundary edges of the loop (its length in voxel units).
  int length = 0;
};

/// One passage of a chart's boundary loop through a corner vertex: one chart sector there.
struct CornerPassage
{
  /// Mesh vertex id of the corner.
  int vertex = 0;
  /// Truth chart id.
  int chart = 0;
  /// Index into PolycubeTruth::loops.
  int loop = 0;
  /// T index: number of the chart's unit squares in this sector (1..4), equal to the turn.
  int t = 0;
};

/// Ground truth of an exact voxel polycube.
struct PolycubeTruth
{
  /// Genus from the Euler characteristic of the unit-square quad mesh.
  int genus = 0;
  /// Number of charts (edge-connected sets of coplanar unit squares with one normal).
  int numberOfCharts = 0;
  /// Number of V3, V5 and V6 corners.
  int nV3 = 0, nV5 = 0, nV6 = 0;
  /// Number of V6 corners by connectivity (index 3, 4 or 6).
  std::array<int, 7> nV6ByConnectivity{};
  /// nVByValence[k] = number of corners where k unit squares meet (any k, for the general
  /// Gauss-Bonnet sum over (4 - k) n(V_k)); sized 13 (at most 12 squares meet at a grid point).
  std::vector<int> nVByValence;
  /// Per mesh vertex: 0 when it is no corner, else its V index (3, 5, 6, ...).
  std::vector<int> cornerType;
  /// Per mesh vertex: number of crease edges at a corner, else 0.
  std::vector<int> cornerConnectivity;
  /// Per triangle: truth chart id.
  std::vector<int> triangleChart;
  /// Per truth chart: its label.
  std::vector<int> chartLabel;
  /// Every boundary loop of every chart.
  std::vector<LoopTruth> loops;
  /// Every passage of a loop through a corner (one per chart sector at a corner).
  std::vector<CornerPassage> passages;
  /// Mesh vertex ids of the corners, increasing.
  std::vector<int> cornerVertices;
  /// Sizes of the unit-square quad mesh (vertices, edges, squares).
  int numberOfGridVertices = 0, numberOfGridEdges = 0, numberOfSquares = 0;
  /// Number of unit crease edges (the polycube edges' total length in voxel units).
  int numberOfCreaseEdges = 0;
};

/// A voxel polycube as a triangle mesh, with its labels and ground truth.
struct ExactPolycube
{
  /// Outward oriented (positive signed volume), adjacency built, no duplicate vertices.
  /// Mesh vertices 0..numberOfGridVertices-1 are the integer grid points, in gridPoints order.
  TriangleMesh mesh;
  /// Per triangle, from its exact face normal.
  std::vector<int> labels;
  /// Integer coordinates of the unit grid points (the first mesh vertices).
  std::vector<Voxel> gridPoints;
  /// The ground truth.
  PolycubeTruth truth;
};

/// Boundary of the union of unit voxels, each unit square split into subdivisions x subdivisions
/// small squares of 2 triangles each. Duplicate voxels are ignored. Returns false, with a
/// reason, when the boundary is not a closed 2-manifold (voxels touching only along an edge or
/// at a vertex), the union or its boundary is not connected (a cavity), or the input is empty;
/// `out` is then unspecified. Reasons of failed internal checks start with "internal".
bool MakeVoxelPolycube(const std::vector<Voxel>& voxels, int subdivisions, ExactPolycube& out,
  std::string* reason = nullptr);

/// A random face-connected union of `voxelCount` voxels inside [0,extent)^3, grown from the
/// centre voxel by adding random face neighbours (deterministic per seed, on every platform).
/// voxelCount is clamped to extent^3. The union may be non-manifold; MakeVoxelPolycube says so.
std::vector<Voxel> RandomVoxelUnion(unsigned seed, int voxelCount, int extent);

/// A random block of 3..extent voxels per side, pierced by `tunnelCount` straight tunnels
/// along random axes (each one voxel wide, away from the block's sides, so it raises the genus
/// unless it crosses an earlier tunnel), then with `bumpCount` random face neighbours added
/// (deterministic per seed). Exercises genus, inner loops and V6 corners, which grown unions
/// rarely show. The union may be non-manifold; MakeVoxelPolycube says so.
std::vector<Voxel> RandomTunnelledBlock(unsigned seed, int extent, int tunnelCount, int bumpCount);

/// Smooth random displacement of every vertex (a sum of three low-frequency sines per axis,
/// wave numbers at most 1.2 per voxel unit), at most `amplitude` (in voxel units, Euclidean)
/// per vertex; deterministic per seed. Topology unchanged; the map's Jacobian stays within
/// 1.2 * amplitude of the identity, so small amplitudes flip no triangle.
void DisplaceSmoothly(TriangleMesh& mesh, double amplitude, unsigned seed);

/// Named shapes with known truth.
/// The two shells of `outer` and `inner` as one mesh (inner's points after outer's, moved by
/// `offset`; inner's triangles turned around unless `keepInnerOrientation`): with inner inside
/// outer, a solid with a cavity. Adjacency built.
TriangleMesh CombineShells(const TriangleMesh& outer, const TriangleMesh& inner, bool keepInnerOrientation = false,
  const Vec3& offset = Vec3(0, 0, 0));

namespace shapes
{
/// n x n x n block.
std::vector<Voxel> Cube(int n = 1);
/// Three voxels in an L (in the xy-plane), one voxel thick: 10 V3, 2 V5, 8 charts.
std::vector<Voxel> LShape();
/// 2D plus / cross of five voxels, extruded one voxel: 16 V3, 8 V5, 14 charts.
std::vector<Voxel> Plus();
/// Three steps of heights 3, 2, 1 along x (in the xz-plane), two voxels deep in y:
/// 12 V3, 4 V5, 10 charts.
std::vector<Voxel> Staircase();
/// 3x3x1 minus the centre: genus 1, 8 V3, 8 V5, 10 charts, 12 loops.
std::vector<Voxel> Ring();
/// 5x3x1 minus two cells: genus 2, 8 V3, 16 V5, 14 charts, 18 loops.
std::vector<Voxel> DoubleRing();
/// 3x3x3 minus the centre column along z: genus 1, 8 V3, 8 V5, 10 charts; the +Z and -Z
/// charts have an inner loop (delta -1).
std::vector<Voxel> CubeWithTunnel();
/// Voxels (0,0,0),(1,0,0),(0,1,0),(0,0,1): vertex (1,1,1) is a 6-connected V6.
std::vector<Voxel> SixConnectedV6();
/// Voxels (0,0,0),(0,0,1),(0,1,1),(1,0,0): one 4-connected V6.
std::vector<Voxel> FourConnectedV6();
} // namespace shapes

} // namespace testing
} // namespace polycube
