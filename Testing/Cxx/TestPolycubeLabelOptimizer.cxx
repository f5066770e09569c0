#include "FilterTestUtilities.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeLabelOptimizer.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkStaticCleanPolyData.h>
#include <vtkTable.h>

using polycube_test::MessageCapture;

namespace
{
double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a ? a->GetTuple1(0) : -1e9;
}
} // namespace

TEST(vtkPolycubeLabelOptimizer, SpotBecomesValidAndTheRunTableShowsIt)
{
  // spot.obj has texture seams that VTK's reader splits: weld them first.
  vtkNew<vtkStaticCleanPolyData> weld;
  weld->SetInputData(polycube_test::ReadOBJ("spot.obj"));
  weld->SetTolerance(0.0);
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputConnection(weld->GetOutputPort());
  vtkNew<vtkPolycubeLabelOptimizer> optimizer;
  optimizer->SetInputConnection(labeling->GetOutputPort());
  MessageCapture capture(optimizer);
  optimizer->Update();
  ASSERT_TRUE(capture.errors.empty()) << capture.errors;
  vtkPolyData* out = optimizer->GetOutput();
  EXPECT_EQ(Field(out, "OptimizerValid"), 1);
  EXPECT_EQ(Field(out, "EnhancedValid"), 1);
  EXPECT_EQ(Field(out, "ValidityEnergy"), 0);
  EXPECT_GT(Field(labeling->GetOutput(), "NumberOfCharts"), 0);
  ASSERT_NE(out->GetCellData()->GetArray("PolycubeLabel"), nullptr);
  ASSERT_NE(out->GetCellData()->GetArray("ChartId"), nullptr);

  vtkTable* table = optimizer->GetRunTableOutput();
  ASSERT_GT(table->GetNumberOfRows(), 1);
  for (const char* column : { "Generation", "BestFitness", "ValidityEnergy", "Distortion", "Fidelity", "Compactness",
         "Charts", "Seconds" })
  {
    ASSERT_NE(table->GetColumnByName(column), nullptr) << column;
  }
  const vtkIdType last = table->GetNumberOfRows() - 1;
  EXPECT_EQ(table->GetValueByName(last, "ValidityEnergy").ToDouble(), 0.0);
  EXPECT_GT(table->GetValueByName(0, "ValidityEnergy").ToDouble(), 0.0);
}

TEST(vtkPolycubeLabelOptimizer, RejectsMissingLabels)
{
  vtkNew<vtkPolycubeLabelOptimizer> optimizer;
  optimizer->SetInputData(polycube_test::ReadOBJ("fandisk.obj"));
  MessageCapture capture(optimizer);
  optimizer->Update();
  EXPECT_NE(capture.errors.find("no cell array 'PolycubeLabel'"), std::string::npos) << capture.errors;
  EXPECT_EQ(optimizer->GetOutput()->GetNumberOfCells(), 0);
}
