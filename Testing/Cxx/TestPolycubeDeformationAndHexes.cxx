#include "FilterTestUtilities.h"
#include "Labels.h"
#include "PolycubeGenerator.h"
#include "vtkPolycubeDeformation.h"
#include "vtkPolycubeHexExtraction.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <vector>

using polycube_test::MessageCapture;

namespace
{
double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a ? a->GetTuple1(0) : -1e9;
}

vtkSmartPointer<vtkPolyData> Labeled(const polycube::testing::ExactPolycube& exact)
{
  return polycube_test::ToLabeledPolyData(exact.mesh, exact.labels);
}

// A voxel staircase at scale 3, smoothly displaced, and hex extraction of its map at 1500
// target hexes (the deformation filter stays alive through the pipeline connection).
vtkSmartPointer<vtkPolycubeHexExtraction> DisplacedStaircaseHexes()
{
  polycube::testing::ExactPolycube exact;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Staircase(), 3, exact));
  polycube::testing::DisplaceSmoothly(exact.mesh, 0.3, 5);
  vtkNew<vtkPolycubeDeformation> deformation;
  deformation->SetInputData(Labeled(exact));
  auto hexes = vtkSmartPointer<vtkPolycubeHexExtraction>::New();
  hexes->SetInputConnection(deformation->GetOutputPort(0));
  hexes->SetTargetHexCount(1500);
  return hexes;
}
} // namespace

TEST(vtkPolycubeHexExtraction, ExactLShapeGivesPerfectCubes)
{
  polycube::testing::ExactPolycube exact;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::LShape(), 2, exact));
  vtkNew<vtkPolycubeDeformation> deformation;
  deformation->SetInputData(Labeled(exact));
  vtkNew<vtkPolycubeHexExtraction> hexes;
  hexes->SetInputConnection(deformation->GetOutputPort(0));
  hexes->SetScale(2.0); // 2 hexes per voxel edge
  hexes->SmoothingOff();
  MessageCapture deformationMessages(deformation);
  MessageCapture hexMessages(hexes);
  hexes->Update();
  ASSERT_TRUE(deformationMessages.errors.empty()) << deformationMessages.errors;
  ASSERT_TRUE(hexMessages.errors.empty()) << hexMessages.errors;

  vtkUnstructuredGrid* tets = deformation->GetOutput();
  EXPECT_GT(tets->GetNumberOfCells(), 0);
  EXPECT_EQ(Field(tets, "InvertedTets"), 0);
  EXPECT_LT(Field(tets, "PlanarityError"), 1e-9);
  EXPECT_NEAR(Field(tets, "MaxStretch"), 1.0, 1e-6);
  ASSERT_NE(tets->GetPointData()->GetArray("PolycubeCoordinates"), nullptr);
  ASSERT_NE(tets->GetCellData()->GetArray("Stretch"), nullptr);
  EXPECT_EQ(deformation->GetPolycubeSurfaceOutput()->GetNumberOfCells(), exact.mesh.NumberOfTriangles());

  vtkUnstructuredGrid* mesh = hexes->GetOutput();
  EXPECT_EQ(mesh->GetNumberOfCells(), 3 * 8); // 3 voxels, 2^3 hexes each
  EXPECT_EQ(Field(mesh, "NumberOfHexes"), 24);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(mesh->GetCellType(c), VTK_HEXAHEDRON);
  }
  vtkDataArray* sj = mesh->GetCellData()->GetArray("ScaledJacobian");
  ASSERT_NE(sj, nullptr);
  for (vtkIdType c = 0; c < sj->GetNumberOfTuples(); ++c)
  {
    EXPECT_NEAR(sj->GetTuple1(c), 1.0, 1e-9);
  }
  EXPECT_EQ(Field(mesh, "InvertedHexes"), 0);
  EXPECT_LT(Field(mesh, "RelativeHausdorffDistance"), 1e-9);
  // Smoothing off: its counters are zero.
  EXPECT_EQ(Field(mesh, "SmoothingSweeps"), 0);
  EXPECT_EQ(Field(mesh, "OptimizationSweeps"), 0);
  EXPECT_GE(Field(mesh, "ExtractionSeconds"), 0.0);
  // Automatic padding (the default) left out the layer: the cubes are perfect without it.
  EXPECT_EQ(hexes->GetPaddingMode(), 2);
  EXPECT_EQ(Field(mesh, "Padded"), 0);
  EXPECT_EQ(Field(mesh, "PaddingHexes"), 0);
  // Forced on: one hex per boundary quad of the 24 cubes (3 voxels' boundary: 14 unit squares
  // of 4 quads), the surface unchanged.
  hexes->SetPaddingModeToOn();
  hexes->Update();
  EXPECT_EQ(Field(mesh, "Padded"), 1);
  EXPECT_EQ(Field(mesh, "NumberOfHexes"), 24 + 14 * 4);
  EXPECT_EQ(Field(mesh, "PaddingHexes"), 14 * 4);
  EXPECT_EQ(Field(mesh, "InvertedHexes"), 0);
  EXPECT_LT(Field(mesh, "RelativeHausdorffDistance"), 1e-9);
  // Smoothing on: the perfect grid has nothing to move, but every pass ran its first sweep and
  // nothing was fitted (no quad is off the surface).
  hexes->SmoothingOn();
  hexes->SetPaddingModeToOff();
  hexes->Update();
  EXPECT_EQ(Field(mesh, "NumberOfHexes"), 24);
  EXPECT_GE(Field(mesh, "SmoothingSweeps"), 1);
  EXPECT_GE(Field(mesh, "OptimizationSweeps"), 1);
  EXPECT_EQ(Field(mesh, "FittedMoves"), 0);
  EXPECT_GE(Field(mesh, "FittingSweeps"), 1);
}

TEST(vtkPolycubeHexExtraction, DisplacedStaircaseHasNoInvertedHex)
{
  vtkSmartPointer<vtkPolycubeHexExtraction> hexes = DisplacedStaircaseHexes();
  MessageCapture hexMessages(hexes);
  hexes->Update();
  ASSERT_TRUE(hexMessages.errors.empty()) << hexMessages.errors;
  vtkUnstructuredGrid* mesh = hexes->GetOutput();
  EXPECT_GT(Field(mesh, "NumberOfHexes"), 750);
  EXPECT_LT(Field(mesh, "NumberOfHexes"), 3000);
  EXPECT_EQ(Field(mesh, "InvertedHexes"), 0);
  EXPECT_GT(Field(mesh, "MinScaledJacobian"), 0.2);
  EXPECT_GT(Field(mesh, "MeanScaledJacobian"), 0.85);
  EXPECT_LT(Field(mesh, "RelativeHausdorffDistance"), 0.01);
  std::printf("displaced staircase: %g hexes, scaled Jacobian min %.3f mean %.3f, Hausdorff %.2e of the diagonal\n",
    Field(mesh, "NumberOfHexes"), Field(mesh, "MinScaledJacobian"), Field(mesh, "MeanScaledJacobian"),
    Field(mesh, "RelativeHausdorffDistance"));
}

// An abort request during the smoothing (ParaView's stop button sets AbortExecute from a
// progress observer) ends the filter after the current sweep with an error and no output.
TEST(vtkPolycubeHexExtraction, AbortDuringSmoothingStopsWithAnError)
{
  vtkSmartPointer<vtkPolycubeHexExtraction> hexes = DisplacedStaircaseHexes();
  std::vector<double> seen;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&seen);
  observer->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void* callData) {
    const double progress = *static_cast<double*>(callData);
    static_cast<std::vector<double>*>(clientData)->push_back(progress);
    if (progress > 0.12)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  hexes->AddObserver(vtkCommand::ProgressEvent, observer);
  MessageCapture hexMessages(hexes);
  hexes->Update();
  EXPECT_NE(hexMessages.errors.find("aborted"), std::string::npos) << hexMessages.errors;
  EXPECT_EQ(hexes->GetOutput()->GetNumberOfCells(), 0);
  // Progress was reported inside the smoothing (between 0.1 and 0.8), not only at its ends.
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](double p) { return p > 0.1 && p < 0.8; }));
}

TEST(vtkPolycubeDeformation, RefusesInvalidLabelingWithReasons)
{
  polycube::testing::ExactPolycube exact;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(), 2, exact));
  exact.labels[0] = polycube::OppositeLabel(exact.labels[0]);
  vtkNew<vtkPolycubeDeformation> deformation;
  deformation->SetInputData(Labeled(exact));
  MessageCapture capture(deformation);
  deformation->Update();
  EXPECT_NE(capture.errors.find("not valid by the validity theorem"), std::string::npos) << capture.errors;
  EXPECT_EQ(deformation->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkPolycubeHexExtraction, RejectsInputWithoutPolycubeCoordinates)
{
  vtkNew<vtkUnstructuredGrid> tets;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(0, 0, 1);
  tets->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  tets->InsertNextCell(VTK_TETRA, 4, ids);
  vtkNew<vtkPolycubeHexExtraction> hexes;
  hexes->SetInputData(tets);
  MessageCapture capture(hexes);
  hexes->Update();
  EXPECT_NE(capture.errors.find("PolycubeCoordinates"), std::string::npos) << capture.errors;
  EXPECT_EQ(hexes->GetOutput()->GetNumberOfCells(), 0);
}

TEST(vtkPolycubeHexExtraction, RejectsAMapWithInvertedTets)
{
  // The map of the exact cube, mirrored in x: every tet is inverted in the polycube domain.
  polycube::testing::ExactPolycube exact;
  ASSERT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(), 2, exact));
  vtkNew<vtkPolycubeDeformation> deformation;
  deformation->SetInputData(Labeled(exact));
  deformation->Update();
  vtkNew<vtkUnstructuredGrid> mirrored;
  mirrored->DeepCopy(deformation->GetOutput());
  vtkDataArray* coordinates = mirrored->GetPointData()->GetArray("PolycubeCoordinates");
  ASSERT_NE(coordinates, nullptr);
  for (vtkIdType i = 0; i < coordinates->GetNumberOfTuples(); ++i)
  {
    coordinates->SetComponent(i, 0, -coordinates->GetComponent(i, 0));
  }
  vtkNew<vtkPolycubeHexExtraction> hexes;
  hexes->SetInputData(mirrored);
  MessageCapture capture(hexes);
  hexes->Update();
  EXPECT_NE(capture.errors.find("tetrahedra are inverted or flat in the polycube domain"), std::string::npos)
    << capture.errors;
  EXPECT_EQ(hexes->GetOutput()->GetNumberOfCells(), 0);
}
