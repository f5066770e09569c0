#include "DeformationStage.h"

#include "Tetrahedralizer.h"
#include "ValidityChecker.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace polycube
{
namespace
{

std::string JoinFailures(const std::vector<std::string>& failures)
{
  std::string reasons;
  for (const std::string& failure : failures)
  {
    reasons += (reasons.empty() ? "" : "; ") + failure;
  }
  return reasons;
}

// Why the map is unusable, naming the charts that collapsed.
std::string MapFailure(const PolycubeMapResult& map)
{
  std::string message = "polycube map failed: " + map.message;
  if (!map.collapsedCharts.empty())
  {
    message += " (charts";
    for (int c : map.collapsedCharts)
    {
      message += " " + std::to_string(c);
    }
    message += ")";
  }
  return message;
}

} // namespace

DeformationResult RunDeformation(const TriangleMesh& surface, const std::vector<int>& labels,
  const DeformationOptions& options, const std::function<bool(double)>& progress)
{
  DeformationResult result;
  result.surface = surface;
  result.labels = labels;
  if (options.requireValidLabeling)
  {
    ValidityChecker checker;
    const ValidityReport& report = checker.Evaluate(result.surface, result.labels);
    if (!report.enhancedValid)
    {
      result.message = "the labeling is not valid by the validity theorem (validity energy " +
        std::to_string(report.validityEnergy) + "): " + JoinFailures(report.failures) +
        ". Optimise it first (Polycube Label Optimizer)";
      return result;
    }
  }

  // Triangles whose three vertices lie on one plane of another axis would be flattened by the
  // map: relabel them where that keeps the labeling valid, split the rest (labels inherited).
  const int relabeled = PolycubeDeformation::RelabelDegenerateTriangles(result.surface, result.labels);
  const int inserted = PolycubeDeformation::RefineDegenerateTriangles(result.surface, result.labels);
  result.relabeledTriangles = std::max(relabeled, 0);
  result.insertedSurfacePoints = std::max(inserted, 0);
  if (relabeled > 0 || inserted > 0)
  {
    result.warnings.push_back("repaired triangles that the map would flatten: " +
      std::to_string(result.relabeledTriangles) + " relabeled, " + std::to_string(result.insertedSurfacePoints) +
      " points inserted by splits");
  }

  Tetrahedralizer tetrahedralizer;
  tetrahedralizer.SetQualityRatio(options.qualityRatio);
  tetrahedralizer.SetMaxVolume(options.maximumTetVolume);
  tetrahedralizer.SetEdgeLengthFactor(options.edgeLengthFactor);
  tetrahedralizer.SetMinimumEdgeFraction(options.minimumEdgeFraction);
  PolycubeDeformation deformation;
  deformation.SetMaxArapIterations(options.maximumArapIterations);
  deformation.SetMaxUntangleIterations(options.maximumUntangleIterations);
  deformation.SetVolumeWeight(options.volumeWeight);
  deformation.SetNumberOfThreads(options.numberOfThreads);
  deformation.SetBoundaryWeight(options.boundaryWeight);
  deformation.SetPreconditionedRefinement(options.preconditionedRefinement);
  if (progress)
  {
    deformation.SetProgressCallback(progress);
  }
  std::string problem;
  if (!deformation.TetrahedralizeAndMap(
        tetrahedralizer, result.surface, result.labels, result.map, &result.record, &problem))
  {
    result.message = problem;
    return result;
  }
  if (result.map.aborted)
  {
    result.aborted = true;
    result.message = "deformation aborted";
    return result;
  }
  const TetrahedralizeAndMapRecord& record = result.record;
  const PolycubeMapResult& map = result.map;
  if (record.cornerSplits > 0)
  {
    result.warnings.push_back("the first map had " + std::to_string(record.firstInvertedTets) + " inverted tets and " +
      std::to_string(record.firstFlippedBoundaryTriangles) + " flipped boundary triangles; split " +
      std::to_string(record.cornerSplits) + " triangles spanning chart corners and mapped again: " +
      std::to_string(map.invertedTets) + " and " + std::to_string(map.flippedBoundaryTriangles));
  }
  result.mapValid = map.ok;
  const int defects = map.invertedTets + map.flippedBoundaryTriangles;
  const bool nearlyInjective = !map.ok && !map.points.empty() && defects > 0 &&
    defects <= options.maximumDefectFraction * map.mesh.NumberOfTets();
  if (nearlyInjective)
  {
    // A handful of inverted elements at tight corners: the hex stage and its smoothing can still
    // produce a valid mesh, so hand the map on, flagged.
    result.warnings.push_back("the map has " + std::to_string(map.invertedTets) + " inverted tets and " +
      std::to_string(map.flippedBoundaryTriangles) + " flipped boundary triangles (" + map.message +
      "); passing it on with MapValid = 0 (within MaximumDefectFraction)");
  }
  else if (!map.ok)
  {
    result.message = MapFailure(map);
    return result;
  }
  result.ok = true;
  return result;
}

} // namespace polycube
