// Extreme and non-finite filter parameters on a valid surface: every run either succeeds with a
// sound output or fails with an error naming the parameter; none crashes or hangs, and the
// input is never modified. (The setters clamp ranges, but NaN passes a clamp.)
#include "BadCorpus.h"
#include "ReliabilityTestUtilities.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeSurfaceRemeshing.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

#include <functional>
#include <limits>

using namespace polycube_reliability;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double Huge = std::numeric_limits<double>::max();

// Runs `filter` on the corpus cube; returns the run after checking the input is untouched and
// that a failure came with a message and an empty output.
FilterRun RunOnCube(vtkAlgorithm* filter)
{
  vtkSmartPointer<vtkPolyData> cube = MakeCorpusCase("coordinates_1e12");
  const InputFingerprint before = Fingerprint(cube);
  FilterRun run = RunFilter(filter, cube);
  EXPECT_EQ(Fingerprint(cube), before);
  if (run.failed)
  {
    EXPECT_FALSE(run.errors.empty());
    EXPECT_EQ(run.output->GetNumberOfCells(), 0);
  }
  return run;
}

void ExpectLabelsValid(const FilterRun& run)
{
  ASSERT_FALSE(run.failed) << run.errors;
  vtkDataArray* labels = run.output->GetCellData()->GetArray("PolycubeLabel");
  ASSERT_NE(labels, nullptr);
  ASSERT_EQ(labels->GetNumberOfTuples(), 48);
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    EXPECT_GE(labels->GetTuple1(i), 0);
    EXPECT_LE(labels->GetTuple1(i), 5);
  }
}
} // namespace

TEST(BadParameters, LabelingWeights)
{
  for (double fidelity : { 0.0, 1e-300, 1e300, Huge, NaN })
  {
    for (double compactness : { 0.0, 1e300, Huge, NaN })
    {
      SCOPED_TRACE("fidelity " + std::to_string(fidelity) + " compactness " + std::to_string(compactness));
      vtkNew<vtkPolycubeInitialLabeling> labeling;
      labeling->SetFidelity(fidelity);
      labeling->SetCompactness(compactness);
      const FilterRun run = RunOnCube(labeling);
      if (std::isnan(fidelity) || std::isnan(compactness))
      {
        ASSERT_TRUE(run.failed);
        EXPECT_NE(run.errors.find("Fidelity and Compactness must be finite"), std::string::npos) << run.errors;
      }
      else
      {
        ExpectLabelsValid(run); // huge weights overflow nothing that matters: labels stay 0..5
      }
    }
  }
}

TEST(BadParameters, RemeshingEdgeLength)
{
  for (double length : { 1e-300, 5e-2, 1e300, Huge, NaN })
  {
    SCOPED_TRACE("target edge length " + std::to_string(length));
    vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
    remeshing->SetTargetEdgeLength(length * 1e12); // the cube is 1e12 wide
    remeshing->SetNumberOfIterations(2);
    const FilterRun run = RunOnCube(remeshing);
    if (length == 5e-2)
    {
      EXPECT_FALSE(run.failed) << run.errors;
    }
    else if (length == 1e-300)
    {
      ASSERT_TRUE(run.failed);
      EXPECT_NE(run.errors.find("triangles"), std::string::npos) << run.errors;
    }
    else if (std::isnan(length))
    {
      ASSERT_TRUE(run.failed);
      EXPECT_NE(run.errors.find("must be numbers"), std::string::npos) << run.errors;
    }
    else if (!run.failed)
    {
      EXPECT_GT(run.output->GetNumberOfCells(), 0);
    }
  }
}

TEST(BadParameters, RemeshingFeatureAngle)
{
  for (double angle : { -5.0, 0.0, 1.0, 179.0, 400.0, NaN })
  {
    SCOPED_TRACE("feature angle " + std::to_string(angle));
    vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
    remeshing->SetFeatureAngle(angle);
    remeshing->SetNumberOfIterations(1);
    const FilterRun run = RunOnCube(remeshing);
    if (std::isfinite(angle))
    {
      EXPECT_FALSE(run.failed) << run.errors; // clamped to [1, 179]
    }
    else
    {
      EXPECT_TRUE(run.failed);
    }
  }
}
