#include "vtkPolycubeMesher.h"

#include "PolycubeArrayNames.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <exception>

vtkStandardNewMacro(vtkPolycubeMesher);

using A = vtkPolycubeSurfaceAdapter;

namespace
{
namespace names = polycube::names;

// One row per attempt.
void WriteAttempts(const polycube::SearchResult& search, vtkTable* table)
{
  table->Initialize();
  vtkNew<vtkIntArray> attempt, meshed, passed, hexes, inverted;
  vtkNew<vtkDoubleArray> seconds, minimum, hausdorff;
  vtkNew<vtkStringArray> change, message;
  attempt->SetName("Attempt");
  change->SetName("Change");
  meshed->SetName("Meshed");
  passed->SetName("Passed");
  seconds->SetName("Seconds");
  hexes->SetName("Hexes");
  inverted->SetName(names::InvertedHexes);
  minimum->SetName(names::MinScaledJacobian);
  hausdorff->SetName(names::RelativeHausdorffDistance);
  message->SetName("Message");
  for (const polycube::SearchAttempt& a : search.attempts)
  {
    attempt->InsertNextValue(a.index);
    change->InsertNextValue(a.change);
    meshed->InsertNextValue(a.meshed ? 1 : 0);
    passed->InsertNextValue(a.passed ? 1 : 0);
    seconds->InsertNextValue(a.seconds);
    hexes->InsertNextValue(a.hexes);
    inverted->InsertNextValue(a.invertedHexes);
    minimum->InsertNextValue(a.minimumScaledJacobian);
    hausdorff->InsertNextValue(a.relativeHausdorff);
    message->InsertNextValue(a.message);
  }
  for (vtkAbstractArray* column : std::initializer_list<vtkAbstractArray*>{ attempt, change, meshed, passed, seconds,
         hexes, inverted, minimum, hausdorff, message })
  {
    table->AddColumn(column);
  }
}
} // namespace

vtkPolycubeMesher::vtkPolycubeMesher()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(3);
}

vtkPolyData* vtkPolycubeMesher::GetLabelingOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkPolycubeMesher::GetAttemptsOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

int vtkPolycubeMesher::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPolycubeMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  static const char* const types[] = { "vtkUnstructuredGrid", "vtkPolyData", "vtkTable" };
  info->Set(vtkDataObject::DATA_TYPE_NAME(), types[port]);
  return 1;
}

int vtkPolycubeMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* hexOutput = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* labelOutput = vtkPolyData::GetData(outputVector, 1);
  vtkTable* attempts = vtkTable::GetData(outputVector, 2);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    hexOutput->Initialize();
    labelOutput->Initialize();
    return 0;
  };
  try
  {
    polycube::TriangleMesh mesh;
    polycube::ValidationReport checks;
    std::string error;
    if (!polycube_vtk::ReadSurfaceMesh(input, mesh, checks, error))
    {
      return fail(error);
    }
    A::EmitWarnings(this, checks);
    polycube::PipelineSearch search(this->Pipeline, this->Search);
    search.SetProgressCallback([this](int, const std::string& stage, double progress) {
      // The running attempt's progress: optimisation, deformation and extraction take about a
      // third of an attempt each.
      const double offset = stage == "optimize" ? 0.0 : (stage == "deform" ? 1.0 / 3 : 2.0 / 3);
      this->UpdateProgress(std::min(0.99, offset + progress / 3));
      return !this->GetAbortExecute();
    });
    const polycube::SearchResult result = search.Run(mesh);
    WriteAttempts(result, attempts);
    const polycube::PipelineResult& best = result.best;
    for (const std::string& warning : best.warnings)
    {
      vtkWarningMacro(<< warning);
    }
    if (!best.ok)
    {
      return fail("no hex mesh after " + std::to_string(result.attempts.size()) + " attempt(s); the best one failed in " +
        best.failedStage + ": " + best.message);
    }
    polycube::QualityVerdict verdict;
    if (!polycube_vtk::WriteHexes(best.hexes, result.attempts[result.bestAttempt - 1].options.hex, hexOutput, verdict))
    {
      return fail("vtkMeshQuality produced no Quality array");
    }
    polycube_vtk::WriteAxisFrame(result.frame, hexOutput->GetFieldData());
    A::SetField(hexOutput->GetFieldData(), "BestAttempt", result.bestAttempt);
    A::SetField(hexOutput->GetFieldData(), "Attempts", static_cast<int>(result.attempts.size()));
    // The labeling as the stage filters write it (input's data, or the remeshed surface's).
    vtkSmartPointer<vtkPolyData> labelingInput = input;
    const bool remeshed = best.remeshing.ok;
    if (remeshed)
    {
      labelingInput = vtkSmartPointer<vtkPolyData>::New();
      polycube_vtk::WriteRemeshing(best.surface, best.remeshing, labelingInput);
    }
    const polycube::ValidationReport& surfaceChecks = remeshed ? best.surfaceValidation : checks;
    vtkNew<vtkPolyData> labeled;
    polycube_vtk::WriteLabeling(labelingInput, best.surface,
      surfaceChecks.flippedInward || surfaceChecks.reorientedConsistently, surfaceChecks.genus, best.options.labeling,
      best.labeling, labeled);
    vtkNew<vtkTable> runTable;
    polycube_vtk::WriteOptimization(
      labeled, names::PolycubeLabel, best.surface, false, best.optimization, best.validity, labelOutput, runTable);
    polycube_vtk::WriteAxisFrame(result.frame, labelOutput->GetFieldData());
    if (!verdict.passed)
    {
      std::string summary;
      for (const std::string& failure : verdict.failures)
      {
        summary += (summary.empty() ? "" : "; ") + failure;
      }
      vtkWarningMacro(<< "the best of " << result.attempts.size()
                      << " attempt(s) fails the quality gates: " << summary);
    }
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("meshing failed: ") + e.what());
  }
}

void vtkPolycubeMesher::SetRemesh(bool value)
{
  A::SetOption(this, this->Pipeline.remesh, value);
}

bool vtkPolycubeMesher::GetRemesh()
{
  return this->Pipeline.remesh;
}

void vtkPolycubeMesher::SetTargetHexCount(int value)
{
  A::SetOption(this, this->Pipeline.hex.targetHexCount, A::Clamp(value, 1, 100000000));
}

int vtkPolycubeMesher::GetTargetHexCount()
{
  return this->Pipeline.hex.targetHexCount;
}

void vtkPolycubeMesher::SetSeed(int seed)
{
  // As vtkPolycubeLabelOptimizer: the 32-bit value in the core's 64-bit seed.
  A::SetOption(this, this->Pipeline.optimization.seed, static_cast<std::uint64_t>(static_cast<unsigned int>(seed)));
}

int vtkPolycubeMesher::GetSeed()
{
  return static_cast<int>(static_cast<unsigned int>(this->Pipeline.optimization.seed));
}

void vtkPolycubeMesher::SetTimeBudget(double seconds)
{
  A::SetOption(this, this->Search.timeBudgetSeconds, A::Clamp(seconds, 0.0, VTK_DOUBLE_MAX));
}

double vtkPolycubeMesher::GetTimeBudget()
{
  return this->Search.timeBudgetSeconds;
}

void vtkPolycubeMesher::SetMaximumAttempts(int value)
{
  A::SetOption(this, this->Search.maximumAttempts, A::Clamp(value, 1, 100));
}

int vtkPolycubeMesher::GetMaximumAttempts()
{
  return this->Search.maximumAttempts;
}

void vtkPolycubeMesher::SetAutomaticAxes(bool value)
{
  A::SetOption(this, this->Search.axisFrame, value);
}

bool vtkPolycubeMesher::GetAutomaticAxes()
{
  return this->Search.axisFrame;
}

void vtkPolycubeMesher::SetMaximumInvertedHexes(int value)
{
  A::SetOption(this, this->Pipeline.hex.maximumInvertedHexes, A::Clamp(value, 0, VTK_INT_MAX));
}

int vtkPolycubeMesher::GetMaximumInvertedHexes()
{
  return this->Pipeline.hex.maximumInvertedHexes;
}

void vtkPolycubeMesher::SetMaximumRelativeHausdorff(double value)
{
  A::SetOption(this, this->Pipeline.hex.maximumRelativeHausdorff, A::Clamp(value, 0.0, VTK_DOUBLE_MAX));
}

double vtkPolycubeMesher::GetMaximumRelativeHausdorff()
{
  return this->Pipeline.hex.maximumRelativeHausdorff;
}

void vtkPolycubeMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Remesh: " << (this->GetRemesh() ? "On" : "Off") << "\n";
  os << indent << "TargetHexCount: " << this->GetTargetHexCount() << "\n";
  os << indent << "Seed: " << this->GetSeed() << "\n";
  os << indent << "TimeBudget: " << this->GetTimeBudget() << "\n";
  os << indent << "MaximumAttempts: " << this->GetMaximumAttempts() << "\n";
  os << indent << "AutomaticAxes: " << (this->GetAutomaticAxes() ? "On" : "Off") << "\n";
  os << indent << "MaximumInvertedHexes: " << this->GetMaximumInvertedHexes() << "\n";
  os << indent << "MaximumRelativeHausdorff: " << this->GetMaximumRelativeHausdorff() << "\n";
}
