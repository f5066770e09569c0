#include "ReliabilityTestUtilities.h"

#include "vtkPolycubeCornerClassifier.h"
#include "vtkPolycubeDeformation.h"
#include "vtkPolycubeLabelOptimizer.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeSurfaceRemeshing.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <chrono>
#include <limits>

namespace polycube_reliability
{
namespace
{
void OnMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* run = static_cast<FilterRun*>(clientData);
  const char* text = callData ? static_cast<const char*>(callData) : "";
  if (event == vtkCommand::ErrorEvent)
  {
    run->failed = true;
    run->errors += text;
  }
  else
  {
    run->warnings += text;
  }
}
} // namespace

vtkSmartPointer<vtkAlgorithm> MakeFilter(const std::string& command)
{
  if (command == "label")
  {
    return vtkSmartPointer<vtkPolycubeInitialLabeling>::New();
  }
  if (command == "remesh")
  {
    return vtkSmartPointer<vtkPolycubeSurfaceRemeshing>::New();
  }
  if (command == "validate")
  {
    return vtkSmartPointer<vtkPolycubeCornerClassifier>::New();
  }
  if (command == "optimize")
  {
    return vtkSmartPointer<vtkPolycubeLabelOptimizer>::New();
  }
  if (command == "deform")
  {
    return vtkSmartPointer<vtkPolycubeDeformation>::New();
  }
  return nullptr;
}

FilterRun RunFilter(vtkAlgorithm* filter, vtkPolyData* input)
{
  FilterRun run;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&OnMessage);
  callback->SetClientData(&run);
  filter->SetInputDataObject(0, input);
  const unsigned long e = filter->AddObserver(vtkCommand::ErrorEvent, callback);
  const unsigned long w = filter->AddObserver(vtkCommand::WarningEvent, callback);
  const unsigned long x = filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  filter->RemoveObserver(e);
  filter->RemoveObserver(w);
  filter->GetExecutive()->RemoveObserver(x);
  run.output = vtkSmartPointer<vtkPolyData>::New();
  if (vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0)))
  {
    run.output = vtkSmartPointer<vtkDataSet>::Take(out->NewInstance());
    run.output->DeepCopy(out);
  }
  return run;
}

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

} // namespace polycube_reliability
