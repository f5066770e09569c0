// The padding layer on the case it exists for: a box with rounded edges (a superellipsoid,
// |x|^4 + |y|^4 + |z|^4 = 1, scaled to 1 x 0.8 x 0.6). Every polycube edge then lies in the
// middle of a smooth fillet and every polycube corner on a smooth rounded corner, where the
// hexes have two or three faces on the surface, nearly coplanar; without a layer between them
// and the surface the smoothing cannot open them up.
#include "Pipeline.h"
#include "PipelineSearch.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace polycube
{
namespace
{

// The six faces of the cube [-1,1]^3, each an n x n grid of quads split into two triangles
// (outward), with the points projected along rays from the centre onto the superellipsoid
// |x|^p + |y|^p + |z|^p = 1 and scaled by `scale`.
TriangleMesh RoundedBox(double p, int n, const Vec3& scale)
{
  std::map<std::array<int, 3>, int> ids;
  std::vector<Vec3> points;
  auto point = [&](const std::array<int, 3>& grid) {
    const auto found = ids.find(grid);
    if (found != ids.end())
    {
      return found->second;
    }
    const Vec3 q(2.0 * grid[0] / n - 1.0, 2.0 * grid[1] / n - 1.0, 2.0 * grid[2] / n - 1.0);
    const double r = std::pow(std::pow(std::abs(q.x()), p) + std::pow(std::abs(q.y()), p) + std::pow(std::abs(q.z()), p), 1.0 / p);
    points.push_back((q / r).cwiseProduct(scale));
    ids.emplace(grid, static_cast<int>(points.size()) - 1);
    return static_cast<int>(points.size()) - 1;
  };
  std::vector<Triangle> triangles;
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side <= 1; ++side)
    {
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          auto at = [&](int a, int b) {
            std::array<int, 3> grid{};
            grid[axis] = side * n;
            grid[u] = a;
            grid[v] = b;
            return point(grid);
          };
          const int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
          if (side == 1)
          {
            triangles.push_back({ p00, p10, p11 });
            triangles.push_back({ p00, p11, p01 });
          }
          else
          {
            triangles.push_back({ p00, p11, p10 });
            triangles.push_back({ p00, p01, p11 });
          }
        }
      }
    }
  }
  TriangleMesh mesh;
  mesh.SetGeometry(std::move(points), std::move(triangles));
  mesh.BuildAdjacency();
  return mesh;
}

} // namespace

// With the defaults (padding automatic) the unpadded candidate's minimum scaled Jacobian stays
// below 0.3 (its ten worst hexes sit at the rounded corners, measured through the CLI on a
// UV-sphere triangulation of the same shape) and the padded one's rises above it, so the
// padded mesh is kept; both candidates are built in the one run. Measured at 6,912 triangles:
// 0.18 without, 0.57 with (with 4,608 or 12,288 triangles 0.17-0.18 without, 0.41-0.66 with;
// exponent 6 instead of 4, sharper fillets: 0.30 without, 0.54 with).
TEST(Padding, RaisesTheFilletHexesOfARoundedBoxAbove0_3)
{
  const TriangleMesh box = RoundedBox(4.0, 24, Vec3(1.0, 0.8, 0.6));
  ASSERT_EQ(box.NumberOfTriangles(), 12 * 24 * 24);

  PipelineOptions options;
  options.optimization.numberOfThreads = 2;
  const PipelineResult result = Pipeline(options).Run(box);
  ASSERT_TRUE(result.ok) << result.failedStage << ": " << result.message;
  const HexMeshBuilderResult& built = result.hexes.built;
  ASSERT_TRUE(built.unpaddedBuilt);
  ASSERT_TRUE(built.paddedBuilt);
  EXPECT_EQ(built.unpaddedQuality.inverted, 0);
  EXPECT_LT(built.unpaddedQuality.minimum, 0.3);
  EXPECT_EQ(built.paddedQuality.inverted, 0);
  EXPECT_GT(built.paddedQuality.minimum, 0.3);
  EXPECT_TRUE(built.padded);
  EXPECT_GT(result.quality.minimum, 0.3);
  EXPECT_TRUE(result.verdict.passed);
  std::cout << "  rounded box: min / mean scaled Jacobian " << built.unpaddedQuality.minimum << " / "
            << built.unpaddedQuality.mean << " unpadded, " << built.paddedQuality.minimum << " / "
            << built.paddedQuality.mean << " padded" << std::endl;
}

// The region a shape-keeping retry works on (SearchAttempt::farPoints) is read off the unpadded
// mesh, so it is the same whichever layer the hex stage keeps: with a gate no mesh meets, the
// automatic run (which keeps a padded mesh) and the unpadded run give the same points.
TEST(Padding, TheFarRegionDoesNotDependOnTheLayerKept)
{
  const TriangleMesh box = RoundedBox(4.0, 12, Vec3(1.0, 0.8, 0.6));
  PipelineOptions options;
  options.optimization.numberOfThreads = 2;
  options.hex.targetHexCount = 500;
  options.hex.maximumRelativeHausdorff = -1.0; // nothing is that close: every boundary hex is far
  SearchOptions search;
  search.maximumAttempts = 1;
  const SearchResult automatic = PipelineSearch(options, search).Run(box);
  options.hex.paddingMode = PaddingMode::Off;
  const SearchResult unpadded = PipelineSearch(options, search).Run(box);
  ASSERT_EQ(automatic.attempts.size(), 1u);
  ASSERT_EQ(unpadded.attempts.size(), 1u);
  ASSERT_TRUE(automatic.attempts[0].meshed) << automatic.attempts[0].message;
  EXPECT_TRUE(automatic.best.hexes.built.padded);
  EXPECT_FALSE(unpadded.best.hexes.built.padded);
  const std::vector<Vec3>& far = automatic.attempts[0].farPoints;
  ASSERT_FALSE(far.empty());
  ASSERT_EQ(far.size(), unpadded.attempts[0].farPoints.size());
  for (size_t i = 0; i < far.size(); ++i)
  {
    ASSERT_EQ(far[i], unpadded.attempts[0].farPoints[i]) << "point " << i;
  }
  EXPECT_EQ(automatic.attempts[0].farRadius, unpadded.attempts[0].farRadius);
  EXPECT_GT(automatic.attempts[0].farRadius, 0.0);
}

} // namespace polycube
