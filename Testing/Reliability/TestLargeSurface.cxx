// A 2M-triangle surface (a finely subdivided sphere, generated here) through the labeling and
// the corner classifier: both must finish within a bounded time with a sound result. Label
// "large"; the measured times are printed (see Documentation/Reliability.md).
#include "BadCorpus.h"
#include "ReliabilityTestUtilities.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkPolyData.h>

#include <iostream>

using namespace polycube_reliability;

namespace
{
// Generous bounds for a loaded 2-core CI machine (measured times are far below, see the doc).
constexpr double LabelSecondsBound = 120;
constexpr double ClassifySecondsBound = 60;
} // namespace

TEST(LargeSurface, SphereOf2MTriangles)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSubdividedSphere(408);
  ASSERT_EQ(sphere->GetNumberOfCells(), 12 * 408 * 408);
  const InputFingerprint before = Fingerprint(sphere);

  const FilterRun labeled = RunFilter(MakeFilter("label"), sphere);
  ASSERT_FALSE(labeled.failed) << labeled.errors;
  EXPECT_EQ(labeled.output->GetNumberOfCells(), sphere->GetNumberOfCells());
  EXPECT_EQ(Field(labeled.output, "Genus"), 0);
  // A sphere labels into the six caps of a cube.
  EXPECT_EQ(Field(labeled.output, "NumberOfCharts"), 6);
  EXPECT_LT(labeled.seconds, LabelSecondsBound);

  const FilterRun classified = RunFilter(MakeFilter("validate"), vtkPolyData::SafeDownCast(labeled.output));
  ASSERT_FALSE(classified.failed) << classified.errors;
  EXPECT_EQ(Field(classified.output, "nV3"), 8);
  EXPECT_EQ(Field(classified.output, "EnhancedValid"), 1);
  EXPECT_LT(classified.seconds, ClassifySecondsBound);
  EXPECT_EQ(Fingerprint(sphere), before);
  std::cout << "2M-triangle sphere (" << sphere->GetNumberOfCells() << " triangles): label " << labeled.seconds
            << " s, classify " << classified.seconds << " s\n";
}
