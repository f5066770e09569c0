#include "FilterTestUtilities.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeLabelOptimizer.h"

#include <gtest/gtest.h>

#include <string>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkStaticCleanPolyData.h>
#include <vtkStringArray.h>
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

  // Per generation, what each kind of variation did; over the rows, the run's totals.
  vtkDataArray* operators = vtkDataArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("OptimizerOperators"));
  vtkStringArray* operatorNames =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("OptimizerOperatorNames"));
  ASSERT_NE(operators, nullptr);
  ASSERT_NE(operatorNames, nullptr);
  double children = 0.0;
  for (vtkIdType op = 0; op < operators->GetNumberOfTuples(); ++op)
  {
    const char* components[] = { "Children", "Kept", "ValidityDrops", "BestValidityDrops" };
    for (int c = 0; c < 4; ++c)
    {
      const std::string name = std::string(components[c]) + ": " + operatorNames->GetValue(op);
      vtkAbstractArray* column = table->GetColumnByName(name.c_str());
      ASSERT_NE(column, nullptr) << name;
      double sum = 0.0;
      for (vtkIdType row = 0; row <= last; ++row)
      {
        sum += table->GetValueByName(row, name.c_str()).ToDouble();
      }
      EXPECT_EQ(sum, operators->GetComponent(op, c)) << name;
      children += c == 0 ? sum : 0.0;
    }
  }
  EXPECT_GT(children, 0.0);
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
