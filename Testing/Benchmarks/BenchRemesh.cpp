// Median run time of RemeshSurface on the coarse CAD bracket (automatic L) and on fandisk (at
// its own mean edge length), with triangles in and out.
#include "BenchTimer.h"
#include "SurfaceRemesher.h"
#include "TestMeshIO.h"

#include <cstdio>
#include <string>

namespace
{
void Bench(const char* name, const std::string& path, bool ownMeanEdgeLength)
{
  polycube::TriangleMesh input;
  if (!polycube::testing::ReadMesh(path, input))
  {
    std::printf("%s: cannot read %s\n", name, path.c_str());
    return;
  }
  input.BuildAdjacency();
  polycube::RemeshOptions options;
  if (ownMeanEdgeLength)
  {
    options.targetEdgeLength = input.MeanEdgeLength();
  }
  polycube::TriangleMesh output;
  polycube::RemeshResult result;
  const double seconds = polycube::testing::MedianSeconds(5, [&]() { result = polycube::RemeshSurface(input, options, output); });
  std::printf("%-16s %6d -> %6d triangles  L %.4g  min angle %.2f deg  corners %d  %8.1f ms%s\n", name,
    result.inputTriangles, result.outputTriangles, result.targetEdgeLength, result.minAngleDegrees,
    result.cornerVertices, seconds * 1e3, result.ok ? "" : ("  FAILED: " + result.message).c_str());
}
} // namespace

int main()
{
  Bench("coarse_bracket", POLYCUBE_DATA_DIR "/coarse_bracket.stl", false);
  Bench("fandisk", POLYCUBE_DATA_DIR "/fandisk.obj", true);
  Bench("mambo_B0", POLYCUBE_DATA_DIR "/mambo_B0.obj", true);
  return 0;
}
