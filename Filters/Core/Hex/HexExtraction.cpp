#include "HexExtraction.h"

#include "HexLayerCollapse.h"
#include "PolycubeDeformation.h"
#include "TetLocator.h"

#include <algorithm>
#include <chrono>
#include <sstream>

namespace polycube
{

bool HexExtraction::Extract(const PolycubeMapResult& map, const QuantizedPolycube& quantized, HexExtractionResult& out) const
{
  return this->Extract(map.mesh, map.points, quantized, out);
}

bool HexExtraction::Extract(const TetMesh& mesh, const std::vector<Eigen::Vector3d>& polycubePoints,
  const QuantizedPolycube& quantized, HexExtractionResult& out) const
{
  const auto start = std::chrono::steady_clock::now();
  out = HexExtractionResult();
  auto finish = [&](bool ok, const std::string& message) {
    out.ok = ok;
    out.message = "HexExtraction: " + message;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ok;
  };
  if (!quantized.ok)
  {
    return finish(false, "the quantisation failed: " + quantized.message);
  }
  if (polycubePoints.size() != mesh.points.size())
  {
    return finish(false, "one polycube point per tet mesh point is needed");
  }
  TetLocator locator;
  locator.Build(polycubePoints, mesh.tets);

  std::array<int, 3> low, size;
  for (int d = 0; d < 3; ++d)
  {
    low[d] = quantized.integers[d].front();
    size[d] = quantized.integers[d].back() - low[d];
  }
  const long long gridPoints = static_cast<long long>(size[0] + 1) * (size[1] + 1) * (size[2] + 1);
  if (gridPoints > 200000000LL)
  {
    return finish(false, "the grid has too many points (" + std::to_string(gridPoints) + "); use a coarser scale");
  }
  // f^-1 per axis, tabulated at the integers and half-integers (the only values evaluated).
  std::array<std::vector<double>, 3> atInteger, atHalf;
  for (int d = 0; d < 3; ++d)
  {
    for (int i = 0; i <= size[d]; ++i)
    {
      atInteger[d].push_back(quantized.FromInteger(d, low[d] + i));
      atHalf[d].push_back(quantized.FromInteger(d, low[d] + i + 0.5));
    }
  }
  auto gridIndex = [&](int i, int j, int k) { return (static_cast<long long>(k) * (size[1] + 1) + j) * (size[0] + 1) + i; };
  std::vector<int> vertexOfGrid(gridPoints, -1);
  std::array<double, 4> bary;
  const double tolerance = this->locateTolerance;

  // The original position of the polycube point q (in the domain of the tets), or false.
  auto mapBack = [&](const Eigen::Vector3d& q, Eigen::Vector3d& p) {
    int t = locator.Locate(q, tolerance, bary);
    if (t < 0)
    {
      t = locator.Locate(q, 1e-3, bary);
      ++(t < 0 ? out.unlocatedCorners : out.relaxedCorners);
    }
    p.setZero();
    if (t < 0)
    {
      return false;
    }
    double sum = 0.0;
    for (double& b : bary)
    {
      b = std::clamp(b, 0.0, 1.0);
      sum += b;
    }
    for (int k4 = 0; k4 < 4; ++k4)
    {
      p += (bary[k4] / sum) * mesh.points[mesh.tets[t][k4]];
    }
    return true;
  };
  // Returns the vertex of grid point (i,j,k), creating it.
  auto corner = [&](int i, int j, int k) {
    int& v = vertexOfGrid[gridIndex(i, j, k)];
    if (v >= 0)
    {
      return v;
    }
    Eigen::Vector3d p;
    mapBack(Eigen::Vector3d(atInteger[0][i], atInteger[1][j], atInteger[2][k]), p);
    v = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(p);
    out.mesh.polycubePoints.emplace_back(low[0] + i, low[1] + j, low[2] + k);
    return v;
  };

  for (int k = 0; k < size[2]; ++k)
  {
    for (int j = 0; j < size[1]; ++j)
    {
      for (int i = 0; i < size[0]; ++i)
      {
        ++out.gridCells;
        const Eigen::Vector3d c(atHalf[0][i], atHalf[1][j], atHalf[2][k]);
        if (locator.Locate(c, tolerance, bary) < 0)
        {
          continue;
        }
        Hex h;
        h[0] = corner(i, j, k);
        h[1] = corner(i + 1, j, k);
        h[2] = corner(i + 1, j + 1, k);
        h[3] = corner(i, j + 1, k);
        h[4] = corner(i, j, k + 1);
        h[5] = corner(i + 1, j, k + 1);
        h[6] = corner(i + 1, j + 1, k + 1);
        h[7] = corner(i, j + 1, k + 1);
        out.mesh.hexes.push_back(h);
      }
    }
  }
  std::ostringstream summary;
  summary << out.mesh.NumberOfHexes() << " hexes, " << out.mesh.NumberOfPoints() << " vertices from " << out.gridCells
          << " grid cells";
  if (out.relaxedCorners > 0)
  {
    summary << ", " << out.relaxedCorners << " corners located with the relaxed tolerance";
  }
  if (out.unlocatedCorners > 0)
  {
    summary << "; " << out.unlocatedCorners << " corners lie outside the polycube domain";
    return finish(false, summary.str());
  }
  if (out.mesh.hexes.empty())
  {
    return finish(false, "no grid cell lies inside the polycube");
  }
  if (this->collapseThinLayers)
  {
    HexLayerCollapse collapse;
    collapse.Collapse(out.mesh, quantized, out.layers);
    if (out.layers.collapsed > 0)
    {
      summary << "; " << out.layers.collapsed << " of " << out.layers.candidates << " thin layers collapsed ("
              << out.layers.removedHexes << " hexes)";
    }
  }
  return finish(true, summary.str());
}

} // namespace polycube
