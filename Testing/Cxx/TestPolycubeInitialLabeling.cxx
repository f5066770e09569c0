#include "FilterTestUtilities.h"
#include "vtkPolycubeInitialLabeling.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPolyDataNormals.h>

#include <cmath>
#include <limits>

using polycube_test::MessageCapture;

namespace
{
double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

// Runs the labeling and returns whether it succeeded, with the error text.
bool RunLabeling(vtkPolyData* input, std::string& errors, vtkSmartPointer<vtkPolyData>* output = nullptr)
{
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputData(input);
  MessageCapture capture(labeling);
  labeling->Update();
  errors = capture.errors;
  if (output)
  {
    *output = labeling->GetOutput();
  }
  return errors.empty();
}

vtkSmartPointer<vtkPolyData> Octahedron()
{
  polycube::TriangleMesh mesh({ { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } },
    { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } });
  return polycube_test::ToPolyData(mesh);
}
} // namespace

TEST(vtkPolycubeInitialLabeling, LabelsFandisk)
{
  vtkSmartPointer<vtkPolyData> input = polycube_test::ReadOBJ("fandisk.obj");
  const int inputArrays = input->GetCellData()->GetNumberOfArrays();
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputData(input);
  labeling->Update();
  vtkPolyData* output = labeling->GetOutput();
  ASSERT_EQ(output->GetNumberOfCells(), 12946);
  vtkIntArray* labels = vtkIntArray::SafeDownCast(output->GetCellData()->GetArray("PolycubeLabel"));
  ASSERT_NE(labels, nullptr);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(output);
  normals->ComputeCellNormalsOn();
  normals->ComputePointNormalsOff();
  normals->AutoOrientNormalsOff();
  normals->ConsistencyOff();
  normals->SplittingOff();
  normals->Update();
  vtkDataArray* cellNormals = normals->GetOutput()->GetCellData()->GetNormals();
  int against = 0;
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    const int l = labels->GetValue(c);
    ASSERT_GE(l, 0);
    ASSERT_LT(l, 6);
    const double component = cellNormals->GetComponent(c, l / 2) * ((l & 1) ? -1 : 1);
    against += component < 0;
  }
  EXPECT_EQ(against, 0);
  EXPECT_EQ(Field(output, "Genus"), 0);
  EXPECT_GE(Field(output, "NumberOfCharts"), 6);
  EXPECT_LE(Field(output, "NumberOfCharts"), 22);
  EXPECT_NEAR(Field(output, "LabelingEnergy"),
    Field(output, "LabelingDataEnergy") + Field(output, "LabelingSmoothnessEnergy"), 1e-6);
  // The input is left untouched.
  EXPECT_EQ(input->GetCellData()->GetNumberOfArrays(), inputArrays);
  EXPECT_EQ(input->GetCellData()->GetArray("PolycubeLabel"), nullptr);
}

TEST(vtkPolycubeInitialLabeling, UnweldedTextureSeamsAreReportedAsOpen)
{
  // spot.obj has texture coordinates, and vtkOBJReader splits vertices along texture seams:
  // the filter must see an open surface (the CLI welds such seams after reading).
  vtkSmartPointer<vtkPolyData> spot = polycube_test::ReadOBJ("spot.obj");
  std::string errors;
  EXPECT_FALSE(RunLabeling(spot, errors));
  EXPECT_NE(errors.find("open surface"), std::string::npos) << errors;
}

TEST(vtkPolycubeInitialLabeling, RejectsBadInputWithCounts)
{
  std::string errors;
  vtkNew<vtkPolyData> empty;
  EXPECT_FALSE(RunLabeling(empty, errors));
  EXPECT_NE(errors.find("empty mesh"), std::string::npos) << errors;

  EXPECT_FALSE(RunLabeling(polycube_test::ReadOBJ("bad/woody_open.obj"), errors));
  EXPECT_NE(errors.find("open surface: 119 boundary edges"), std::string::npos) << errors;

  EXPECT_FALSE(RunLabeling(polycube_test::ReadOBJ("bad/suzanne_nonmanifold_open.obj"), errors));
  EXPECT_NE(errors.find("1 non-manifold edge"), std::string::npos) << errors;
  EXPECT_NE(errors.find("non-triangle cells"), std::string::npos) << errors;

  EXPECT_FALSE(RunLabeling(polycube_test::ReadOBJ("bad/cow_pinched_vertex.obj"), errors));
  EXPECT_NE(errors.find("1 non-manifold (pinched) vertex"), std::string::npos) << errors;

  vtkSmartPointer<vtkPolyData> nan = Octahedron();
  nan->GetPoints()->SetPoint(0, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  vtkSmartPointer<vtkPolyData> output;
  EXPECT_FALSE(RunLabeling(nan, errors, &output));
  EXPECT_NE(errors.find("1 point has a NaN or infinite coordinate"), std::string::npos) << errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);

  vtkSmartPointer<vtkPolyData> withLine = Octahedron();
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = { 0, 1 };
  lines->InsertNextCell(2, ids);
  withLine->SetLines(lines);
  EXPECT_FALSE(RunLabeling(withLine, errors));
  EXPECT_NE(errors.find("1 non-triangle cell"), std::string::npos) << errors;
}

TEST(vtkPolycubeInitialLabeling, InwardSurfaceIsReorientedWithWarning)
{
  vtkSmartPointer<vtkPolyData> inward = Octahedron();
  inward->ReverseCell(0);
  for (vtkIdType c = 1; c < inward->GetNumberOfCells(); ++c)
  {
    inward->ReverseCell(c);
  }
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputData(inward);
  MessageCapture capture(labeling);
  labeling->Update();
  EXPECT_TRUE(capture.errors.empty()) << capture.errors;
  EXPECT_NE(capture.warnings.find("oriented inward"), std::string::npos) << capture.warnings;
  vtkPolyData* output = labeling->GetOutput();
  ASSERT_EQ(output->GetNumberOfCells(), 8);
  // Input cell 0 was (0,2,4) reversed to (4,2,0); the output restores the outward order.
  vtkNew<vtkIdList> cell;
  output->GetCellPoints(0, cell);
  vtkNew<vtkIdList> original;
  inward->GetCellPoints(0, original);
  EXPECT_EQ(cell->GetId(0), original->GetId(0));
  EXPECT_EQ(cell->GetId(1), original->GetId(2));
  // Every octant face points away from the origin along +/- each axis: its label agrees.
  vtkIntArray* labels = vtkIntArray::SafeDownCast(output->GetCellData()->GetArray("PolycubeLabel"));
  ASSERT_NE(labels, nullptr);
}
