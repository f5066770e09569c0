// Benchmark of LabelOptimizer::Run with the default options (or those below) on 2
// threads, from the graph-cut labeling of each real model: median wall-clock seconds of 3 runs
// (the runs are identical, the seed being fixed), and the charts, corners, Ev, fidelity,
// distortion Ew (after / before) and realisability defects (opposite edges / charts missing an
// axis / flattened triangles, RealisabilityChecker) of the result; then what each kind of
// variation did (LabelOptimizer::OperatorRecord).
#include "BenchTimer.h"
#include "InitialLabeling.h"
#include "LabelOptimizer.h"
#include "MeshValidator.h"
#include "RealisabilityChecker.h"
#include "TestMeshIO.h"
#include "ValidityChecker.h"

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  // --search-distortion: Ew in the fitness during the search (Options::distortionInSearch);
  // --no-realisable: the theorem alone decides validity (Options::requireRealisable off).
  bool searchDistortion = false, requireRealisable = true;
  for (int i = 1; i < argc; ++i)
  {
    searchDistortion = searchDistortion || std::string(argv[i]) == "--search-distortion";
    requireRealisable = requireRealisable && std::string(argv[i]) != "--no-realisable";
  }
  const char* models[] = { "fandisk.obj", "rocker-arm.obj", "spot.obj", "mambo_B0.obj" };
  std::vector<std::string> operatorRows;
  std::printf("%-16s %9s %9s %6s %6s %6s %7s %5s %7s %7s %7s %7s %7s %8s %6s %10s\n", "model", "triangles", "median_s", "valid",
    "gens", "charts", "corners", "Ev", "startEv", "fidel", "startEf", "Ew", "startEw", "changed", "evals", "opp/ax/fl");
  for (const char* model : models)
  {
    polycube::TriangleMesh mesh;
    if (!polycube::testing::ReadMesh(std::string(POLYCUBE_DATA_DIR) + "/" + model, mesh) ||
      !polycube::MeshValidator().CheckAndOrient(mesh).IsValid())
    {
      std::printf("%-16s cannot be read\n", model);
      return 1;
    }
    const std::vector<int> start = polycube::InitialLabeling::Compute(mesh, polycube::LabelingOptions()).labels;
    polycube::LabelOptimizer::Options options;
    options.numberOfThreads = 2;
    options.distortionInSearch = searchDistortion;
    options.requireRealisable = requireRealisable;
    const polycube::LabelOptimizer optimizer(options);
    polycube::LabelOptimizer::Result result;
    const double seconds = polycube::testing::MedianSeconds(3, [&]() { result = optimizer.Run(mesh, start); });
    polycube::ValidityChecker checker;
    const polycube::ValidityReport& r = checker.Evaluate(mesh, result.labels);
    polycube::RealisabilityChecker realisability;
    const polycube::RealisabilityReport& q = realisability.Evaluate(mesh, result.labels);
    const std::string defects =
      std::to_string(q.oppositeEdges) + "/" + std::to_string(q.chartsMissingAxis) + "/" + std::to_string(q.flattenedTriangles);
    std::printf("%-16s %9d %9.2f %6s %6d %6d %7d %5d %7d %7.4f %7.4f %7.4f %7.4f %8d %6lld %10s\n", model, mesh.NumberOfTriangles(),
      seconds, result.valid ? "yes" : "no", result.generations, r.numberOfCharts, r.numberOfCorners, r.validityEnergy,
      result.startFitness.validityEnergy, result.fitness.fidelity, result.startFitness.fidelity, result.fitness.distortion, result.startDistortion,
      result.changedTriangles,
      result.evaluations, defects.c_str());
    for (int op = 0; op < static_cast<int>(polycube::LabelOptimizer::Operator::Count); ++op)
    {
      const polycube::LabelOptimizer::OperatorRecord& o = result.operators[op];
      char row[200];
      std::snprintf(row, sizeof(row), "%-16s %-22s %9lld %9lld %8.1f %9lld %9lld", model,
        polycube::LabelOptimizer::OperatorName(static_cast<polycube::LabelOptimizer::Operator>(op)), o.children,
        o.survived, o.children > 0 ? 100.0 * o.survived / o.children : 0.0, o.validityDrops, o.bestValidityDrops);
      operatorRows.push_back(row);
    }
  }
  // What each kind of variation did: children made with it, kept by the immune sort (and the
  // acceptance rate), with a lower validity term than their parent, lowering the best one.
  std::printf("\n%-16s %-22s %9s %9s %8s %9s %9s\n", "model", "operator", "children", "kept", "kept_%", "Ev_drops",
    "best_drops");
  for (const std::string& row : operatorRows)
  {
    std::printf("%s\n", row.c_str());
  }
  return 0;
}
