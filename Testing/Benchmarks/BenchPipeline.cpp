// The core pipeline (polycube::Pipeline: the stages' own entry points, as the filters call them)
// per real model with the default options: prints sizes, quality and wall-clock seconds per
// stage, the median of the runs asked for.
// Usage: BenchPipeline [runs [targetHexCount [model ...]]]   (defaults: 1 run, 3000 hexes, the
// four bundled models)
#include "Pipeline.h"
#include "TestMeshIO.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}
} // namespace

int main(int argc, char** argv)
{
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
  polycube::PipelineOptions options;
  if (argc > 2 && std::atoi(argv[2]) > 0)
  {
    options.hex.targetHexCount = std::atoi(argv[2]);
  }
  std::vector<std::string> models(argv + std::min(argc, 3), argv + argc);
  if (models.empty())
  {
    models = { "fandisk.obj", "spot.obj", "mambo_B0.obj", "rocker-arm.obj" };
  }
  const polycube::Pipeline pipeline(options);
  for (const std::string& model : models)
  {
    polycube::TriangleMesh mesh;
    if (!polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + model, mesh))
    {
      std::printf("%s: cannot be read\n", model.c_str());
      continue;
    }
    std::map<std::string, std::vector<double>> stageSeconds;
    std::vector<double> totals;
    polycube::PipelineResult last;
    for (int run = 0; run < runs; ++run)
    {
      last = pipeline.Run(mesh);
      for (const polycube::PipelineStageRecord& stage : last.stages)
      {
        stageSeconds[stage.name].push_back(stage.seconds);
      }
      totals.push_back(last.seconds);
    }
    std::printf("%s: %d triangles, %s\n", model.c_str(), mesh.NumberOfTriangles(),
      last.ok ? "meshed" : ("failed in " + last.failedStage + ": " + last.message).c_str());
    if (last.ok)
    {
      const polycube::HexStageResult& hexes = last.hexes;
      std::printf("  labeling %s, %d charts; %d tets; %d hexes%s, scaled Jacobian min %.4f mean %.4f, %d inverted, "
                  "Hausdorff %.3f %%\n",
        last.optimization.valid ? "valid" : "NOT valid", last.validity.charts.NumberOfCharts(),
        last.deformation.map.mesh.NumberOfTets(), hexes.built.extraction.mesh.NumberOfHexes(),
        hexes.built.padded ? " (padded)" : "", last.quality.minimum, last.quality.mean, last.quality.inverted,
        100.0 * hexes.distance.relativeHausdorff);
    }
    std::printf("  median of %d:", runs);
    for (const polycube::PipelineStageRecord& stage : last.stages)
    {
      std::printf(" %s %.2f s", stage.name.c_str(), Median(stageSeconds[stage.name]));
    }
    std::printf("; total %.2f s\n", Median(totals));
    std::fflush(stdout);
  }
  return 0;
}
