// Median run time of quantisation + hex extraction + padding + smoothing on a generated shape
// (the staircase, 4 x 4 triangle pairs per unit square, smoothly displaced by 0.35 voxel units),
// mapped once by PolycubeDeformation (not timed), at two target hex counts.
#include "BenchTimer.h"
#include "PolycubeGenerator.h"

#include "Charts.h"
#include "HexExtraction.h"
#include "HexPadding.h"
#include "HexQuality.h"
#include "HexSmoothing.h"
#include "HexSurfaceDistance.h"
#include "PolycubeDeformation.h"
#include "PolycubeQuantization.h"
#include "Tetrahedralizer.h"

#include <chrono>
#include <cstdio>

using namespace polycube;

int main()
{
  testing::ExactPolycube shape;
  std::string reason;
  if (!testing::MakeVoxelPolycube(testing::shapes::Staircase(), 4, shape, &reason))
  {
    std::printf("generator failed: %s\n", reason.c_str());
    return 1;
  }
  testing::DisplaceSmoothly(shape.mesh, 0.35, 7);
  shape.mesh.BuildAdjacency();
  Tetrahedralizer tetrahedralizer;
  TetMesh tets;
  if (!tetrahedralizer.Tetrahedralize(shape.mesh, tets))
  {
    std::printf("tetrahedralisation failed: %s\n", tetrahedralizer.GetMessage().c_str());
    return 1;
  }
  PolycubeDeformation deformation;
  PolycubeMapResult map;
  const auto start = std::chrono::steady_clock::now();
  if (!deformation.Map(shape.mesh, shape.labels, tets, map))
  {
    std::printf("map failed: %s\n", map.message.c_str());
    return 1;
  }
  std::printf("staircase, %d triangles, %d tets, map %.2f s (not timed below)\n", shape.mesh.NumberOfTriangles(),
    map.mesh.NumberOfTets(), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (int target : { 3000, 20000 })
  {
    PolycubeQuantization quantization;
    quantization.SetTargetHexCount(target);
    QuantizedPolycube q;
    HexExtractionResult hexes;
    HexMesh padded, smoothed;
    double tq = 0, te = 0, tp = 0, ts = 0;
    const double total = testing::MedianSeconds(3, [&]() {
      auto t0 = std::chrono::steady_clock::now();
      quantization.Quantize(shape.mesh, map, q);
      auto t1 = std::chrono::steady_clock::now();
      HexExtraction().Extract(map, q, hexes);
      auto t2 = std::chrono::steady_clock::now();
      padded = hexes.mesh;
      HexPaddingResult layer;
      HexPadding().Pad(padded, layer);
      auto t3 = std::chrono::steady_clock::now();
      smoothed = padded;
      HexSmoothing().Smooth(smoothed, shape.mesh, shape.labels);
      auto t4 = std::chrono::steady_clock::now();
      tq = std::chrono::duration<double>(t1 - t0).count();
      te = std::chrono::duration<double>(t2 - t1).count();
      tp = std::chrono::duration<double>(t3 - t2).count();
      ts = std::chrono::duration<double>(t4 - t3).count();
    });
    if (!hexes.ok)
    {
      std::printf("target %d: %s\n", target, hexes.message.c_str());
      continue;
    }
    const HexQualityStatistics a = ComputeHexQuality(hexes.mesh), b = ComputeHexQuality(padded),
                               c = ComputeHexQuality(smoothed);
    const double h = ComputeHexSurfaceDistance(smoothed, shape.mesh).relativeHausdorff;
    std::printf("target %5d: %6d hexes (padded %6d)  SJ min/mean extracted %.3f/%.3f padded %.3f/%.3f smoothed "
                "%.3f/%.3f  inverted %d  Hausdorff %.2e  %.3f s (quantise %.4f extract %.3f pad %.3f smooth %.3f)\n",
      target, hexes.mesh.NumberOfHexes(), smoothed.NumberOfHexes(), a.minimum, a.mean, b.minimum, b.mean, c.minimum,
      c.mean, c.inverted, h, total, tq, te, tp, ts);
  }
  return 0;
}
