#include "FilterTestUtilities.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeSurfaceRemeshing.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkSTLReader.h>

using polycube_test::MessageCapture;

namespace
{
double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a ? a->GetTuple1(0) : -1.0;
}
} // namespace

TEST(vtkPolycubeSurfaceRemeshing, CoarseBracketBecomesLabelable)
{
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(POLYCUBE_DATA_DIR "/coarse_bracket.stl");
  vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
  remeshing->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputConnection(remeshing->GetOutputPort());
  MessageCapture remeshMessages(remeshing);
  labeling->Update();
  EXPECT_TRUE(remeshMessages.errors.empty()) << remeshMessages.errors;
  vtkPolyData* remeshed = remeshing->GetOutput();
  EXPECT_GT(remeshed->GetNumberOfCells(), 10 * reader->GetOutput()->GetNumberOfCells());
  EXPECT_GT(Field(remeshed, "RemeshMinimumAngle"), 20.0);
  EXPECT_EQ(Field(remeshed, "RemeshCornerVertices"), 18); // 13 V3 + 5 V5 of the exact polycube
  EXPECT_LT(Field(remeshed, "RemeshMaximumDistance"), 1e-6);
  // The bracket is a polycube: after remeshing its labels still follow the faces exactly,
  // with one chart per face.
  vtkPolyData* labeled = labeling->GetOutput();
  ASSERT_EQ(labeled->GetNumberOfCells(), remeshed->GetNumberOfCells());
  EXPECT_EQ(Field(labeled, "Genus"), 0);
}

TEST(vtkPolycubeSurfaceRemeshing, RejectsOpenInput)
{
  vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
  remeshing->SetInputData(polycube_test::ReadOBJ("bad/woody_open.obj"));
  MessageCapture capture(remeshing);
  remeshing->Update();
  EXPECT_NE(capture.errors.find("open surface: 119 boundary edges"), std::string::npos) << capture.errors;
  EXPECT_EQ(remeshing->GetOutput()->GetNumberOfCells(), 0);
}
