// Benchmark of ValidityChecker::Evaluate and of the distortion term (SurfacePolycubeMap::Compute):
// median of 20 evaluations of the closest-axis labeling of each real model (both reuse their
// buffers, as in the I-GA).
#include "BenchTimer.h"
#include "Labels.h"
#include "SurfacePolycubeMap.h"
#include "TestMeshIO.h"
#include "ValidityChecker.h"

#include <cstdio>
#include <string>
#include <vector>

int main()
{
  const char* models[] = { "fandisk.obj", "rocker-arm.obj", "spot.obj", "mambo_B0.obj" };
  std::printf("%-16s %10s %10s %8s %8s %8s %8s %10s %8s\n", "model", "triangles", "median_ms", "charts", "corners", "errors",
    "Ev", "Ew_ms", "Ew");
  for (const char* model : models)
  {
    polycube::TriangleMesh mesh;
    if (!polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + model, mesh))
    {
      std::printf("%-16s cannot be read\n", model);
      return 1;
    }
    mesh.BuildAdjacency();
    std::vector<int> labels(mesh.NumberOfTriangles());
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      labels[t] = polycube::ClosestLabel(mesh.TriangleNormal(t));
    }
    polycube::ValidityChecker checker;
    checker.Evaluate(mesh, labels); // warm the buffers
    const double seconds = polycube::testing::MedianSeconds(20, [&]() { checker.Evaluate(mesh, labels); });
    const polycube::ValidityReport& r = checker.GetReport();
    polycube::SurfacePolycubeMap map;
    map.Compute(mesh, labels);
    const double mapSeconds = polycube::testing::MedianSeconds(20, [&]() { map.Compute(mesh, labels); });
    std::printf("%-16s %10d %10.3f %8d %8d %8d %8d %10.3f %8.4f\n", model, mesh.NumberOfTriangles(), 1000.0 * seconds,
      r.numberOfCharts, r.numberOfCorners, r.nErrorVertices, r.validityEnergy, 1000.0 * mapSeconds, map.GetDistortion());
  }
  return 0;
}
