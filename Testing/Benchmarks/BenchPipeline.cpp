// Whole pipeline per real model at the default settings: graph cut -> LabelOptimizer ->
// Tetrahedralizer -> PolycubeDeformation::Map -> PolycubeQuantization -> HexExtraction ->
// HexSmoothing (without and with the padding layer) -> scaled Jacobian and Hausdorff distance.
// Prints sizes, quality and wall-clock seconds per stage on 2 threads.
// Usage: BenchPipeline [targetHexCount [edgeLengthFactor [model ...]]]
#include "HexExtraction.h"
#include "HexQuality.h"
#include "HexSmoothing.h"
#include "HexSurfaceDistance.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "MeshValidator.h"
#include "PolycubeDeformation.h"
#include "PolycubeQuantization.h"
#include "TestMeshIO.h"
#include "Tetrahedralizer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void PrintHexes(const char* what, const polycube::HexMesh& hexes, const polycube::TriangleMesh& surface, double seconds)
{
  const polycube::HexQualityStatistics q = polycube::ComputeHexQuality(hexes);
  const polycube::HexSurfaceDistanceResult d = polycube::ComputeHexSurfaceDistance(hexes, surface);
  std::printf("  %-14s hexes %7d  minSJ %7.4f  meanSJ %6.4f  inverted %5d  hausdorff %6.3f%%  %6.2f s\n", what,
    hexes.NumberOfHexes(), q.minimum, q.mean, q.inverted, 100.0 * d.relativeHausdorff, seconds);
}
} // namespace

int main(int argc, char** argv)
{
  const int targetHexes = argc > 1 ? std::atoi(argv[1]) : 0;
  const double edgeFactor = argc > 2 ? std::atof(argv[2]) : 2.5;
  std::vector<std::string> models;
  for (int i = 3; i < argc; ++i)
  {
    models.emplace_back(argv[i]);
  }
  if (models.empty())
  {
    models = { "fandisk.obj", "spot.obj", "mambo_B0.obj", "rocker-arm.obj" };
  }
  for (const std::string& model : models)
  {
    std::printf("%s\n", model.c_str());
    std::fflush(stdout);
    polycube::TriangleMesh mesh;
    if (!polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + model, mesh) ||
      !polycube::MeshValidator().CheckAndOrient(mesh).IsValid())
    {
      std::printf("  cannot be read\n");
      continue;
    }
    const auto total = std::chrono::steady_clock::now();
    auto start = std::chrono::steady_clock::now();
    const std::vector<int> cut = polycube::InitialLabeling::Compute(mesh, polycube::LabelingOptions()).labels;
    const double cutSeconds = Since(start);
    start = std::chrono::steady_clock::now();
    polycube::LabelOptimizer::Options options;
    options.numberOfThreads = 2;
    const polycube::LabelOptimizer::Result optimized = polycube::LabelOptimizer(options).Run(mesh, cut);
    const double optSeconds = Since(start);
    std::printf("  triangles %d  graph cut %.2f s  optimiser %.2f s  valid %s\n", mesh.NumberOfTriangles(), cutSeconds,
      optSeconds, optimized.valid ? "yes" : "no");
    std::fflush(stdout);

    std::vector<int> labels = optimized.labels;
    const int relabeled = polycube::PolycubeDeformation::RelabelDegenerateTriangles(mesh, labels);
    const int refined = polycube::PolycubeDeformation::RefineDegenerateTriangles(mesh, labels);
    std::printf("  degenerate triangles: %d relabeled, %d points inserted\n", relabeled, refined);
    start = std::chrono::steady_clock::now();
    polycube::Tetrahedralizer tetrahedralizer;
    tetrahedralizer.SetEdgeLengthFactor(edgeFactor);
    polycube::TetMesh tets;
    if (!tetrahedralizer.Tetrahedralize(mesh, tets))
    {
      std::printf("  tetrahedralisation failed: %s\n", tetrahedralizer.GetMessage().c_str());
      continue;
    }
    const double tetSeconds = Since(start);
    start = std::chrono::steady_clock::now();
    polycube::PolycubeDeformation deformation;
    polycube::PolycubeMapResult map;
    const bool mapped = deformation.Map(mesh, labels, tets, map);
    const double mapSeconds = Since(start);
    std::printf("  tets %d (+%d split points)  tet %.2f s  map %.2f s (setup %.2f arap %.2f untangle %.2f)  %s\n",
      tets.NumberOfTets(), map.insertedPoints, tetSeconds, mapSeconds, map.setupSeconds, map.arapSeconds,
      map.untangleSeconds, map.message.c_str());
    std::printf("  arap iterations %d (straightened edges %d)  refinement: outer %d, L-BFGS %d, local tets %d\n",
      map.arapIterations, map.straightenedEdges, map.untangleIterations, map.lbfgsIterations, map.localRefinementTets);
    std::fflush(stdout);
    if (!mapped && (map.invertedTets > 100 || map.points.empty()))
    {
      continue;
    }
    start = std::chrono::steady_clock::now();
    polycube::PolycubeQuantization quantization;
    if (targetHexes > 0)
    {
      quantization.SetTargetHexCount(targetHexes);
    }
    polycube::QuantizedPolycube quantized;
    if (!quantization.Quantize(mesh, map, quantized))
    {
      std::printf("  quantisation failed: %s\n", quantized.message.c_str());
      continue;
    }
    polycube::HexExtractionResult extracted;
    if (!polycube::HexExtraction().Extract(map, quantized, extracted))
    {
      std::printf("  extraction failed: %s\n", extracted.message.c_str());
      continue;
    }
    const double extractSeconds = Since(start);
    PrintHexes("extracted", extracted.mesh, mesh, extractSeconds);

    polycube::HexMesh smoothed = extracted.mesh;
    start = std::chrono::steady_clock::now();
    polycube::HexSmoothing().Smooth(smoothed, mesh, labels);
    PrintHexes("smoothed", smoothed, mesh, Since(start));

    start = std::chrono::steady_clock::now();
    polycube::HexExtraction paddedExtraction;
    paddedExtraction.SetPaddingThickness(0.3);
    polycube::HexExtractionResult padded;
    if (paddedExtraction.Extract(map, quantized, padded))
    {
      polycube::HexSmoothing().Smooth(padded.mesh, mesh, labels);
      PrintHexes("padded+smooth", padded.mesh, mesh, Since(start));
    }
    else
    {
      std::printf("  padding failed: %s\n", padded.message.c_str());
    }
    std::printf("  total %.2f s\n", Since(total));
    std::fflush(stdout);
  }
  return 0;
}
