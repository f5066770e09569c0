// Determinism of the VTK filters: label -> validate and remesh give bit-identical outputs when
// run twice and under different VTK SMP thread counts (1 and 2).
#include "ReliabilityTestUtilities.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>

#include <cstring>

using namespace polycube_reliability;

namespace
{

vtkSmartPointer<vtkPolyData> Read(const std::string& name)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  const std::string path = std::string(POLYCUBE_DATA_DIR) + "/" + name;
  if (name.substr(name.size() - 3) == "stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  reader->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)));
  return data;
}

// The raw bytes of a numeric array.
std::string Bytes(vtkDataArray* array)
{
  if (!array)
  {
    return "missing";
  }
  const char* p = static_cast<const char*>(array->GetVoidPointer(0));
  return std::string(p, p + array->GetNumberOfValues() * array->GetDataTypeSize());
}

// Points, every cell/point/field array of `data`, as bytes.
std::string Serialize(vtkPolyData* data)
{
  std::string s = Bytes(data->GetPoints() ? data->GetPoints()->GetData() : nullptr);
  for (vtkFieldData* fields : { static_cast<vtkFieldData*>(data->GetCellData()),
         static_cast<vtkFieldData*>(data->GetPointData()), data->GetFieldData() })
  {
    for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
    {
      if (vtkDataArray* array = fields->GetArray(a))
      {
        s += std::string(array->GetName() ? array->GetName() : "") + ":" + Bytes(array);
      }
    }
  }
  return s;
}

// Output of `command` on `input` with `threads` SMP threads.
std::string RunWithThreads(const std::string& command, vtkPolyData* input, int threads)
{
  vtkSMPTools::Initialize(threads);
  const FilterRun run = RunFilter(MakeFilter(command), input);
  EXPECT_FALSE(run.failed) << run.errors;
  return Serialize(vtkPolyData::SafeDownCast(run.output));
}

void ExpectDeterministic(const std::string& command, vtkPolyData* input)
{
  const std::string reference = RunWithThreads(command, input, 1);
  ASSERT_GT(reference.size(), 1000u);
  EXPECT_TRUE(RunWithThreads(command, input, 1) == reference) << command << ": two runs differ";
  EXPECT_TRUE(RunWithThreads(command, input, 2) == reference) << command << ": 1 and 2 threads differ";
  vtkSMPTools::Initialize(0);
}

} // namespace

TEST(FilterDeterminism, LabelThenValidateFandisk)
{
  vtkSmartPointer<vtkPolyData> surface = Read("fandisk.obj");
  ExpectDeterministic("label", surface);
  const FilterRun labeled = RunFilter(MakeFilter("label"), surface);
  ASSERT_FALSE(labeled.failed) << labeled.errors;
  ExpectDeterministic("validate", vtkPolyData::SafeDownCast(labeled.output));
}

TEST(FilterDeterminism, LabelThenValidateRockerArm)
{
  vtkSmartPointer<vtkPolyData> surface = Read("rocker-arm.obj");
  ExpectDeterministic("label", surface);
  const FilterRun labeled = RunFilter(MakeFilter("label"), surface);
  ASSERT_FALSE(labeled.failed) << labeled.errors;
  ExpectDeterministic("validate", vtkPolyData::SafeDownCast(labeled.output));
}

TEST(FilterDeterminism, RemeshCoarseBracket)
{
  ExpectDeterministic("remesh", Read("coarse_bracket.stl"));
}
