// Median wall time of the initial labeling (graph cut and closest axis) and of the search for
// the polycube's axes (AxisFrame) on the bundled models, single-threaded. Usage: BenchLabeling [runs]
#include "AxisFrame.h"
#include "BenchTimer.h"
#include "Charts.h"
#include "InitialLabeling.h"
#include "MeshValidator.h"
#include "TestMeshIO.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
  const int runs = argc > 1 ? std::atoi(argv[1]) : 7;
  std::printf("%-16s %9s %12s %12s %8s %8s %9s %7s\n", "model", "triangles", "graphcut_ms", "closest_ms", "charts",
    "sweeps", "axes_ms", "turned");
  for (const char* name : { "fandisk.obj", "rocker-arm.obj", "spot.obj", "mambo_B0.obj" })
  {
    polycube::TriangleMesh mesh;
    if (!polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + name, mesh) ||
      !polycube::MeshValidator().CheckAndOrient(mesh).IsValid())
    {
      std::fprintf(stderr, "cannot load %s\n", name);
      return 1;
    }
    polycube::LabelingResult result;
    const double cut = polycube::testing::MedianSeconds(
      runs, [&] { result = polycube::InitialLabeling::Compute(mesh, polycube::LabelingOptions()); });
    polycube::LabelingOptions closest;
    closest.method = polycube::LabelingOptions::Method::ClosestAxis;
    const double baseline =
      polycube::testing::MedianSeconds(runs, [&] { polycube::InitialLabeling::Compute(mesh, closest); });
    polycube::AxisFrameResult frame;
    const double axes = polycube::testing::MedianSeconds(runs, [&] { frame = polycube::AxisFrame().Find(mesh); });
    std::printf("%-16s %9d %12.1f %12.1f %8d %8d %9.1f %7s\n", name, mesh.NumberOfTriangles(), 1e3 * cut,
      1e3 * baseline, polycube::ComputeCharts(mesh, result.labels).NumberOfCharts(), result.sweeps, 1e3 * axes,
      frame.turned ? "yes" : "no");
  }
  return 0;
}
