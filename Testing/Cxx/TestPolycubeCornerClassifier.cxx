#include "FilterTestUtilities.h"
#include "PolycubeGenerator.h"
#include "vtkPolycubeCornerClassifier.h"
#include "vtkPolycubeInitialLabeling.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

using polycube_test::MessageCapture;

namespace
{
double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a ? a->GetTuple1(0) : -1e9;
}

vtkSmartPointer<vtkPolyData> ExactPolycube(const std::vector<polycube::testing::Voxel>& voxels, int subdivisions,
  polycube::testing::ExactPolycube& exact)
{
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(voxels, subdivisions, exact));
  return polycube_test::ToLabeledPolyData(exact.mesh, exact.labels);
}
} // namespace

TEST(vtkPolycubeCornerClassifier, FourConnectedV6IsValidOnlyByTheTheorem)
{
  polycube::testing::ExactPolycube exact;
  vtkSmartPointer<vtkPolyData> surface = ExactPolycube(polycube::testing::shapes::FourConnectedV6(), 2, exact);
  vtkNew<vtkPolycubeCornerClassifier> classifier;
  classifier->SetInputData(surface);
  classifier->Update();
  vtkPolyData* out = classifier->GetOutput();
  EXPECT_EQ(Field(out, "nV3"), exact.truth.nV3);
  EXPECT_EQ(Field(out, "nV5"), exact.truth.nV5);
  EXPECT_EQ(Field(out, "nV6"), 1);
  EXPECT_EQ(Field(out, "nV6Connectivity4"), 1);
  EXPECT_EQ(Field(out, "NumberOfCharts"), exact.truth.numberOfCharts);
  EXPECT_EQ(Field(out, "EnhancedValid"), 1);
  EXPECT_EQ(Field(out, "ValidityEnergy"), 0);
  EXPECT_EQ(Field(out, "TraditionalValid"), 0);

  // Point arrays agree with the truth vertex by vertex.
  vtkIntArray* cornerType = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("CornerType"));
  ASSERT_NE(cornerType, nullptr);
  for (vtkIdType v = 0; v < cornerType->GetNumberOfTuples(); ++v)
  {
    EXPECT_EQ(cornerType->GetValue(v), exact.truth.cornerType[v]) << "vertex " << v;
  }
  ASSERT_NE(out->GetCellData()->GetArray("ChartId"), nullptr);

  // Loops: one polyline per truth loop, every residual zero.
  vtkPolyData* loops = classifier->GetLoopsOutput();
  EXPECT_EQ(loops->GetNumberOfCells(), static_cast<vtkIdType>(exact.truth.loops.size()));
  vtkIntArray* residual = vtkIntArray::SafeDownCast(loops->GetCellData()->GetArray("LoopResidual"));
  ASSERT_NE(residual, nullptr);
  for (vtkIdType c = 0; c < residual->GetNumberOfTuples(); ++c)
  {
    EXPECT_EQ(residual->GetValue(c), 0);
  }
  for (const char* name : { "ChartId", "PolycubeLabel", "LoopDelta", "T1", "T2", "T3", "T4" })
  {
    EXPECT_NE(loops->GetCellData()->GetArray(name), nullptr) << name;
  }
  // Corners: one point per corner.
  vtkPolyData* corners = classifier->GetCornersOutput();
  EXPECT_EQ(corners->GetNumberOfPoints(), exact.truth.nV3 + exact.truth.nV5 + exact.truth.nV6);
}

TEST(vtkPolycubeCornerClassifier, GraphCutFandiskReportsItsFailures)
{
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputData(polycube_test::ReadOBJ("fandisk.obj"));
  vtkNew<vtkPolycubeCornerClassifier> classifier;
  classifier->SetInputConnection(labeling->GetOutputPort());
  classifier->Update();
  vtkPolyData* out = classifier->GetOutput();
  EXPECT_EQ(Field(out, "Genus"), 0);
  const double ev = Field(out, "ValidityEnergy");
  EXPECT_GE(ev, 0);
  vtkStringArray* failures = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("ValidityFailures"));
  ASSERT_NE(failures, nullptr);
  EXPECT_EQ(ev == 0, failures->GetNumberOfValues() == 0);
  EXPECT_EQ(Field(out, "EnhancedValid") == 1, ev == 0);
}

TEST(vtkPolycubeCornerClassifier, RejectsBadLabelings)
{
  polycube::testing::ExactPolycube exact;
  vtkSmartPointer<vtkPolyData> surface = ExactPolycube(polycube::testing::shapes::Cube(), 1, exact);
  auto expectError = [](vtkPolyData* input, const std::string& text) {
    vtkNew<vtkPolycubeCornerClassifier> classifier;
    classifier->SetInputData(input);
    MessageCapture capture(classifier);
    classifier->Update();
    EXPECT_NE(capture.errors.find(text), std::string::npos) << "expected '" << text << "', got: " << capture.errors;
    EXPECT_EQ(classifier->GetOutput()->GetNumberOfCells(), 0);
  };
  {
    vtkNew<vtkPolyData> unlabeled;
    unlabeled->ShallowCopy(surface);
    unlabeled->GetCellData()->RemoveArray("PolycubeLabel");
    expectError(unlabeled, "no cell array 'PolycubeLabel'");
  }
  {
    vtkNew<vtkPolyData> outOfRange;
    outOfRange->DeepCopy(surface);
    auto* labels = vtkIntArray::SafeDownCast(outOfRange->GetCellData()->GetArray("PolycubeLabel"));
    labels->SetValue(0, 7);
    labels->SetValue(1, -1);
    expectError(outOfRange, "2 values outside 0..5");
  }
  {
    vtkNew<vtkPolyData> fractional;
    fractional->ShallowCopy(surface);
    vtkNew<vtkDoubleArray> labels;
    labels->SetName("PolycubeLabel");
    for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
    {
      labels->InsertNextValue(c == 3 ? 2.5 : 0.0);
    }
    fractional->GetCellData()->AddArray(labels);
    expectError(fractional, "1 non-integer value");
  }
  {
    vtkNew<vtkPolyData> twoComponents;
    twoComponents->ShallowCopy(surface);
    vtkNew<vtkIntArray> labels;
    labels->SetName("PolycubeLabel");
    labels->SetNumberOfComponents(2);
    labels->SetNumberOfTuples(surface->GetNumberOfCells());
    labels->Fill(0);
    twoComponents->GetCellData()->AddArray(labels);
    expectError(twoComponents, "has 2 components");
  }
}
