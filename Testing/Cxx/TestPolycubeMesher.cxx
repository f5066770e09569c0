// vtkPolycubeMesher: the whole searching pipeline as one VTK filter -- its outputs (hexes with
// the quality gates' verdict, the labeling, one row per attempt), its retries, and its failures.
#include "FilterTestUtilities.h"

#include "PolycubeGenerator.h"
#include "vtkPolycubeDeformation.h"
#include "vtkPolycubeHexExtraction.h"
#include "vtkPolycubeMesher.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{

vtkSmartPointer<vtkPolyData> LShape()
{
  polycube::testing::ExactPolycube polycube;
  std::string why;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 4, polycube, &why));
  return polycube_test::ToPolyData(polycube.mesh);
}

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1.0;
}

} // namespace

TEST(Mesher, MeshesAnExactPolycubeInOneAttempt)
{
  vtkNew<vtkPolycubeMesher> mesher;
  mesher->SetInputData(LShape());
  mesher->SetTargetHexCount(3000); // (at a few hundred the flat faces' distance is not certified)
  polycube_test::MessageCapture capture(mesher);
  mesher->Update();
  ASSERT_TRUE(capture.errors.empty()) << capture.errors;
  vtkUnstructuredGrid* hexes = mesher->GetOutput();
  EXPECT_GT(hexes->GetNumberOfCells(), 100);
  ASSERT_NE(hexes->GetCellData()->GetArray("ScaledJacobian"), nullptr);
  EXPECT_EQ(Field(hexes, "QualityGatesPassed"), 1.0);
  EXPECT_EQ(Field(hexes, "InvertedHexes"), 0.0);
  EXPECT_EQ(Field(hexes, "BestAttempt"), 1.0);
  EXPECT_EQ(Field(hexes, "Attempts"), 1.0);
  vtkPolyData* labeling = mesher->GetLabelingOutput();
  EXPECT_EQ(labeling->GetNumberOfCells(), LShape()->GetNumberOfCells());
  EXPECT_NE(labeling->GetCellData()->GetArray("PolycubeLabel"), nullptr);
  EXPECT_EQ(Field(labeling, "EnhancedValid"), 1.0);
  vtkTable* attempts = mesher->GetAttemptsOutput();
  ASSERT_EQ(attempts->GetNumberOfRows(), 1);
  EXPECT_EQ(attempts->GetValueByName(0, "Change").ToString(), "the given options");
  EXPECT_EQ(attempts->GetValueByName(0, "Passed").ToInt(), 1);
}

// A model turned 45 degrees about z is meshed in the frame of its faces (AutomaticAxes) and its
// outputs come back in its own frame: the hexes fill its bounding box, field data names the
// polycube's axes. The input is left as it was.
TEST(Mesher, MeshesATurnedModelInItsOwnAxes)
{
  vtkSmartPointer<vtkPolyData> turned = LShape();
  const double c = std::sqrt(0.5);
  for (vtkIdType i = 0; i < turned->GetNumberOfPoints(); ++i)
  {
    double p[3];
    turned->GetPoint(i, p);
    turned->GetPoints()->SetPoint(i, c * (p[0] - p[1]), c * (p[0] + p[1]), p[2]);
  }
  double given[6];
  turned->GetBounds(given);
  vtkNew<vtkPolycubeMesher> mesher;
  EXPECT_TRUE(mesher->GetAutomaticAxes());
  mesher->SetInputData(turned);
  mesher->SetTargetHexCount(3000);
  mesher->SetMaximumAttempts(1);
  polycube_test::MessageCapture capture(mesher);
  mesher->Update();
  ASSERT_TRUE(capture.errors.empty()) << capture.errors;
  vtkUnstructuredGrid* hexes = mesher->GetOutput();
  EXPECT_EQ(Field(hexes, "QualityGatesPassed"), 1.0);
  EXPECT_NEAR(Field(hexes, "AxesTurnedDegrees"), 45.0, 1e-3);
  vtkDataArray* axes = hexes->GetFieldData()->GetArray("PolycubeAxes");
  ASSERT_NE(axes, nullptr);
  ASSERT_EQ(axes->GetNumberOfComponents(), 9);
  // Row 0, the polycube's x axis, is one of the turned model's two horizontal axes (both lie 45
  // degrees from its own x).
  EXPECT_NEAR(axes->GetComponent(0, 0), c, 1e-6);
  EXPECT_NEAR(std::abs(axes->GetComponent(0, 1)), c, 1e-6);
  EXPECT_NEAR(axes->GetComponent(0, 8), 1.0, 1e-6);
  EXPECT_NE(mesher->GetLabelingOutput()->GetFieldData()->GetArray("PolycubeAxes"), nullptr);
  double meshed[6];
  hexes->GetBounds(meshed);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(meshed[i], given[i], 0.02) << i;
  double after[6];
  turned->GetBounds(after);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(after[i], given[i]);
  mesher->AutomaticAxesOff();
  mesher->Update();
  EXPECT_EQ(Field(mesher->GetOutput(), "AxesTurnedDegrees"), 0.0);
}

// The mesher's labeling of a turned model names the turned frame's axes (PolycubeAxes); the
// stage filters read it, so the labeling maps and meshes again stage by stage, in the input's
// frame. A PolycubeAxes that is not a rotation is refused.
TEST(Mesher, ItsLabelingOfATurnedModelMeshesAgainStageByStage)
{
  vtkSmartPointer<vtkPolyData> turned = LShape();
  const double c = std::cos(0.5), s = std::sin(0.5);
  for (vtkIdType i = 0; i < turned->GetNumberOfPoints(); ++i)
  {
    double p[3];
    turned->GetPoint(i, p);
    turned->GetPoints()->SetPoint(i, c * p[0] - s * p[2], p[1], s * p[0] + c * p[2]);
  }
  vtkNew<vtkPolycubeMesher> mesher;
  mesher->SetInputData(turned);
  mesher->SetTargetHexCount(3000);
  mesher->SetMaximumAttempts(1);
  mesher->Update();
  EXPECT_GT(Field(mesher->GetOutput(), "AxesTurnedDegrees"), 28.0);
  vtkNew<vtkPolyData> labeling;
  labeling->DeepCopy(mesher->GetLabelingOutput());
  vtkNew<vtkPolycubeDeformation> deformation;
  deformation->SetInputData(labeling);
  vtkNew<vtkPolycubeHexExtraction> extraction;
  extraction->SetInputConnection(deformation->GetOutputPort(0));
  extraction->SetTargetHexCount(3000);
  polycube_test::MessageCapture deformationMessages(deformation), extractionMessages(extraction);
  extraction->Update();
  ASSERT_TRUE(deformationMessages.errors.empty()) << deformationMessages.errors;
  ASSERT_TRUE(extractionMessages.errors.empty()) << extractionMessages.errors;
  vtkUnstructuredGrid* hexes = extraction->GetOutput();
  EXPECT_EQ(Field(hexes, "QualityGatesPassed"), 1.0);
  EXPECT_EQ(Field(hexes, "InvertedHexes"), 0.0);
  double given[6], meshed[6], tets[6];
  turned->GetBounds(given);
  hexes->GetBounds(meshed);
  deformation->GetOutput()->GetBounds(tets);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(meshed[i], given[i], 0.02) << i;
    EXPECT_NEAR(tets[i], given[i], 1e-9) << i;
  }
  EXPECT_NE(deformation->GetOutput()->GetFieldData()->GetArray("PolycubeAxes"), nullptr);

  vtkDataArray* axes = labeling->GetFieldData()->GetArray("PolycubeAxes");
  ASSERT_NE(axes, nullptr);
  axes->SetComponent(0, 0, 2.0);
  labeling->Modified();
  polycube_test::MessageCapture refused(deformation);
  deformation->Update();
  EXPECT_NE(refused.errors.find("PolycubeAxes is not a rotation"), std::string::npos) << refused.errors;
}

TEST(Mesher, RetriesAndReportsTheGateItMisses)
{
  vtkNew<vtkPolycubeMesher> mesher;
  mesher->SetInputData(LShape());
  mesher->SetTargetHexCount(300);
  mesher->SetMaximumRelativeHausdorff(0.0); // an exact L meshes within 0.0 only by luck
  mesher->SetMaximumAttempts(2);
  polycube_test::MessageCapture capture(mesher);
  mesher->Update();
  vtkUnstructuredGrid* hexes = mesher->GetOutput();
  vtkTable* attempts = mesher->GetAttemptsOutput();
  if (Field(hexes, "QualityGatesPassed") == 1.0)
  {
    GTEST_SKIP() << "the mesh is exactly on the surface";
  }
  ASSERT_EQ(attempts->GetNumberOfRows(), 2);
  EXPECT_EQ(attempts->GetValueByName(1, "Change").ToString(), "remeshed");
  EXPECT_GT(hexes->GetNumberOfCells(), 0); // the best attempt's mesh is still the output
  EXPECT_NE(capture.warnings.find("fails the quality gates: Hausdorff distance"), std::string::npos)
    << capture.warnings;
}

TEST(Mesher, FailsOnAnOpenSurfaceNamingTheDefect)
{
  // A unit cube (2 x 2 squares per face) with one triangle left out.
  polycube::testing::ExactPolycube polycube;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube({ { 0, 0, 0 } }, 2, polycube));
  vtkSmartPointer<vtkPolyData> cube = polycube_test::ToPolyData(polycube.mesh);
  vtkNew<vtkCellArray> polys;
  for (int t = 1; t < polycube.mesh.NumberOfTriangles(); ++t)
  {
    const polycube::Triangle& tri = polycube.mesh.Tri(t);
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> holed;
  holed->SetPoints(cube->GetPoints());
  holed->SetPolys(polys);
  vtkNew<vtkPolycubeMesher> mesher;
  mesher->SetInputData(holed);
  polycube_test::MessageCapture capture(mesher);
  mesher->Update();
  EXPECT_NE(capture.errors.find("open surface: 3 boundary edges"), std::string::npos) << capture.errors;
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
}
