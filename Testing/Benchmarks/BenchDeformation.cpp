// Tetrahedralisation and volumetric polycube map of the rounded box (closest-axis labeling) at
// about 10k, 50k and 100k tets: median seconds, inverted tets, distortion, peak RSS.
#include "../Core/DeformationTestShapes.h"

#include "BenchTimer.h"
#include "PolycubeDeformation.h"
#include "Tetrahedralizer.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace
{
// Peak resident set size (VmHWM) in MiB, or -1.
double PeakRssMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      return std::stod(line.substr(6)) / 1024.0;
    }
  }
  return -1.0;
}
} // namespace

int main(int argc, char** argv)
{
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
  std::printf("%-8s %8s %8s %10s %9s %9s %8s %8s %8s %7s %9s\n", "target", "tris", "tets", "mapTets", "tet s",
    "map s", "invert", "stretch", "maxStr", "ARAP", "peakMiB");
  for (int target : { 10000, 50000, 100000 })
  {
    // The tet count grows with the cube of the surface subdivision (53k tets at n = 16).
    const int n = static_cast<int>(std::lround(16.0 * std::cbrt(target / 53000.0)));
    const polycube::testshapes::LabeledSurface box = polycube::testshapes::RoundedBox(n);
    polycube::Tetrahedralizer tetrahedralizer;
    polycube::TetMesh tets;
    bool tetOk = true;
    const double tetSeconds = polycube::testing::MedianSeconds(runs, [&]() { tetOk = tetrahedralizer.Tetrahedralize(box.mesh, tets); });
    if (!tetOk)
    {
      std::printf("%-8d tetrahedralisation failed: %s\n", target, tetrahedralizer.GetMessage().c_str());
      continue;
    }
    polycube::PolycubeDeformation deformation;
    polycube::PolycubeMapResult result;
    const double mapSeconds = polycube::testing::MedianSeconds(runs, [&]() { deformation.Map(box.mesh, box.labels, tets, result); });
    std::printf("%-8d %8d %8d %10d %9.3f %9.3f %8d %8.4f %8.2f %7d %9.1f %s\n", target, box.mesh.NumberOfTriangles(),
      tets.NumberOfTets(), result.mesh.NumberOfTets(), tetSeconds, mapSeconds, result.invertedTets, result.meanStretch,
      result.maxStretch, result.arapIterations, PeakRssMiB(), result.ok ? "ok" : result.message.c_str());
  }
  return 0;
}
