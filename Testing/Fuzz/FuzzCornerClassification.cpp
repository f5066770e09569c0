// Fuzz target (b): corner classification of random labelings on random exact polycubes.
//
// Input layout: byte 0 = seed of a random face-connected voxel union, byte 1 = its voxel count
// (1..12 in a 3^3 box), byte 2 = options (bit 0 general valence, bit 1 displace the surface
// smoothly, bit 2 one subdivision more); then one byte per triangle overriding its exact label:
// 0..5 set that label, 6 and 7 set invalid labels (-1, 6), any other value keeps the exact
// label. Missing bytes keep the exact labels.
//
// Oracle: with every label exact, the checker must find the generator's ground truth (valid,
// same V3/V5/V6 counts and genus). For every labeling: no crash, one entry per point, and the
// same report from a fresh checker as from a reused one (no state leaks between evaluations).
#include "FuzzInput.h"
#include "PolycubeGenerator.h"
#include "ValidityChecker.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <tuple>

using namespace polycube;

namespace
{
void Require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FuzzCornerClassification: invariant violated: %s\n", what);
    std::abort();
  }
}

bool SameReport(const ValidityReport& a, const ValidityReport& b)
{
  return a.cornerType == b.cornerType && a.cornerConnectivity == b.cornerConnectivity &&
    a.turningPoint == b.turningPoint && a.nV3 == b.nV3 && a.nV5 == b.nV5 && a.nV6 == b.nV6 &&
    a.enhancedValid == b.enhancedValid && a.traditionalValid == b.traditionalValid &&
    a.invalidityScore == b.invalidityScore && a.validityEnergy == b.validityEnergy && a.failures == b.failures;
}

// Generating a polycube costs more than classifying it: keep the ones seen.
const testing::ExactPolycube* Polycube(int seed, int count, bool displace, int subdivisions)
{
  using Key = std::tuple<int, int, bool, int>;
  static std::map<Key, std::unique_ptr<testing::ExactPolycube>> cache;
  const Key key(seed, count, displace, subdivisions);
  auto it = cache.find(key);
  if (it != cache.end())
  {
    return it->second.get();
  }
  auto polycube = std::make_unique<testing::ExactPolycube>();
  const std::vector<testing::Voxel> voxels = testing::RandomVoxelUnion(seed, count, 3);
  if (!testing::MakeVoxelPolycube(voxels, subdivisions, *polycube))
  {
    polycube.reset(); // non-manifold unions are skipped
  }
  else if (displace)
  {
    testing::DisplaceSmoothly(polycube->mesh, 0.1, seed);
  }
  if (cache.size() > 4096)
  {
    cache.clear();
  }
  return (cache[key] = std::move(polycube)).get();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  polycube_fuzz::FuzzInput in(data, size);
  const int seed = in.Byte();
  const int count = 1 + in.Byte() % 12;
  const int flags = in.Byte();
  const testing::ExactPolycube* polycube = Polycube(seed, count, flags & 2, 1 + ((flags >> 2) & 1));
  if (!polycube)
  {
    return 0;
  }
  const TriangleMesh& mesh = polycube->mesh;
  std::vector<int> labels = polycube->labels;
  bool exact = true;
  for (int& label : labels)
  {
    if (in.Remaining() == 0)
    {
      break;
    }
    const int b = in.Byte();
    const int wanted = b < 6 ? b : (b == 6 ? -1 : (b == 7 ? 6 : label));
    exact = exact && wanted == label;
    label = wanted;
  }

  ValidityChecker::Options options;
  options.generalValence = flags & 1;
  static ValidityChecker reused;
  reused.SetOptions(options);
  const ValidityReport& report = reused.Evaluate(mesh, labels);
  Require(static_cast<int>(report.cornerType.size()) == mesh.NumberOfPoints(), "one corner type per point");
  ValidityChecker fresh(options);
  Require(SameReport(fresh.Evaluate(mesh, labels), report), "a reused checker gives another report");
  if (exact)
  {
    const testing::PolycubeTruth& truth = polycube->truth;
    Require(report.enhancedValid, "an exact polycube labeling is valid");
    Require(report.genus == truth.genus, "genus of an exact polycube");
    Require(report.nV3 == truth.nV3 && report.nV5 == truth.nV5 && report.nV6 == truth.nV6,
      "corner counts of an exact polycube");
  }
  return 0;
}
