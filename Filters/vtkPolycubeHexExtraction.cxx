#include "vtkPolycubeHexExtraction.h"

#include "PolycubeArrayNames.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMeshQuality.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPolycubeHexExtraction);

using A = vtkPolycubeSurfaceAdapter;


int vtkPolycubeHexExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace names = polycube::names;
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    output->Initialize();
    return 0;
  };
  try
  {
    polycube::HexStageInput stageInput;
    const std::string problem = polycube_vtk::ReadHexStageInput(input, stageInput);
    if (!problem.empty())
    {
      return fail(problem);
    }
    const polycube::HexStageResult stage = polycube::RunHexStage(stageInput, this->Options, [this](double progress) {
      this->UpdateProgress(0.8 * progress);
      return !this->GetAbortExecute();
    });
    for (const std::string& warning : stage.warnings)
    {
      vtkWarningMacro(<< warning);
    }
    if (stage.aborted || this->GetAbortExecute())
    {
      return fail("hex extraction aborted");
    }
    if (!stage.ok)
    {
      return fail(stage.message);
    }
    this->UpdateProgress(0.8);
    polycube::QualityVerdict verdict;
    if (!polycube_vtk::WriteHexes(stage, this->Options, output, verdict))
    {
      return fail("vtkMeshQuality produced no Quality array");
    }
    if (!verdict.passed)
    {
      std::string summary;
      for (const std::string& failure : verdict.failures)
      {
        summary += (summary.empty() ? "" : "; ") + failure;
      }
      vtkWarningMacro(<< "the hex mesh fails its quality gates: " << summary);
    }
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("hex extraction failed: ") + e.what());
  }
}

void vtkPolycubeHexExtraction::SetTargetHexCount(int value)
{
  A::SetOption(this, this->Options.targetHexCount, A::Clamp<int>(value, 1, 100000000));
}

void vtkPolycubeHexExtraction::SetScale(double value)
{
  A::SetOption(this, this->Options.scale, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeHexExtraction::SetTargetHexSize(double value)
{
  A::SetOption(this, this->Options.targetHexSize, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeHexExtraction::SetPaddingThickness(double value)
{
  A::SetOption(this, this->Options.paddingThickness, A::Clamp<double>(value, 0.05, 0.45));
}

void vtkPolycubeHexExtraction::SetSecondPaddingThickness(double value)
{
  A::SetOption(this, this->Options.secondPaddingThickness, value <= 0.0 ? 0.0 : A::Clamp<double>(value, 0.05, 0.45));
}

void vtkPolycubeHexExtraction::SetSmoothingIterations(int value)
{
  A::SetOption(this, this->Options.smoothingIterations, A::Clamp<int>(value, 0, 1000));
}

void vtkPolycubeHexExtraction::SetOptimizationIterations(int value)
{
  A::SetOption(this, this->Options.optimizationIterations, A::Clamp<int>(value, 0, 10000));
}

void vtkPolycubeHexExtraction::SetInversionRepairIterations(int value)
{
  A::SetOption(this, this->Options.inversionRepairIterations, A::Clamp<int>(value, 0, 10000));
}

void vtkPolycubeHexExtraction::SetOptimizationThreshold(double value)
{
  A::SetOption(this, this->Options.optimizationThreshold, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeHexExtraction::SetFittingTolerance(double value)
{
  A::SetOption(this, this->Options.fittingTolerance, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeHexExtraction::SetFittingIterations(int value)
{
  A::SetOption(this, this->Options.fittingIterations, A::Clamp<int>(value, 0, 1000));
}

void vtkPolycubeHexExtraction::SetKeepExtents(bool value)
{
  A::SetOption(this, this->Options.keepExtents, value);
}

void vtkPolycubeHexExtraction::SetCollapseThinLayers(bool value)
{
  A::SetOption(this, this->Options.collapseThinLayers, value);
}

void vtkPolycubeHexExtraction::SetSmoothing(bool value)
{
  A::SetOption(this, this->Options.smoothing, value);
}

void vtkPolycubeHexExtraction::SetFinalFitting(bool value)
{
  A::SetOption(this, this->Options.finalFitting, value);
}

void vtkPolycubeHexExtraction::SetCornerOptimization(bool value)
{
  A::SetOption(this, this->Options.cornerOptimization, value);
}

int vtkPolycubeHexExtraction::GetTargetHexCount()
{
  return this->Options.targetHexCount;
}

double vtkPolycubeHexExtraction::GetScale()
{
  return this->Options.scale;
}

double vtkPolycubeHexExtraction::GetTargetHexSize()
{
  return this->Options.targetHexSize;
}

bool vtkPolycubeHexExtraction::GetCollapseThinLayers()
{
  return this->Options.collapseThinLayers;
}

bool vtkPolycubeHexExtraction::GetKeepExtents()
{
  return this->Options.keepExtents;
}

void vtkPolycubeHexExtraction::SetSmoothEdgeAngle(double degrees)
{
  A::SetOption(this, this->Options.smoothEdgeAngle, A::Clamp<double>(degrees, 0.0, 90.0));
}

double vtkPolycubeHexExtraction::GetSmoothEdgeAngle()
{
  return this->Options.smoothEdgeAngle;
}

double vtkPolycubeHexExtraction::GetPaddingThickness()
{
  return this->Options.paddingThickness;
}

double vtkPolycubeHexExtraction::GetSecondPaddingThickness()
{
  return this->Options.secondPaddingThickness;
}

bool vtkPolycubeHexExtraction::GetSmoothing()
{
  return this->Options.smoothing;
}

int vtkPolycubeHexExtraction::GetSmoothingIterations()
{
  return this->Options.smoothingIterations;
}

int vtkPolycubeHexExtraction::GetOptimizationIterations()
{
  return this->Options.optimizationIterations;
}

int vtkPolycubeHexExtraction::GetInversionRepairIterations()
{
  return this->Options.inversionRepairIterations;
}

double vtkPolycubeHexExtraction::GetOptimizationThreshold()
{
  return this->Options.optimizationThreshold;
}

double vtkPolycubeHexExtraction::GetFittingTolerance()
{
  return this->Options.fittingTolerance;
}

int vtkPolycubeHexExtraction::GetFittingIterations()
{
  return this->Options.fittingIterations;
}

bool vtkPolycubeHexExtraction::GetFinalFitting()
{
  return this->Options.finalFitting;
}

bool vtkPolycubeHexExtraction::GetCornerOptimization()
{
  return this->Options.cornerOptimization;
}

void vtkPolycubeHexExtraction::SetMaximumInvertedHexes(int value)
{
  A::SetOption(this, this->Options.maximumInvertedHexes, A::Clamp(value, 0, VTK_INT_MAX));
}

int vtkPolycubeHexExtraction::GetMaximumInvertedHexes()
{
  return this->Options.maximumInvertedHexes;
}

void vtkPolycubeHexExtraction::SetMaximumRelativeHausdorff(double value)
{
  A::SetOption(this, this->Options.maximumRelativeHausdorff, A::Clamp(value, 0.0, VTK_DOUBLE_MAX));
}

double vtkPolycubeHexExtraction::GetMaximumRelativeHausdorff()
{
  return this->Options.maximumRelativeHausdorff;
}

void vtkPolycubeHexExtraction::SetPaddingMode(int mode)
{
  A::SetOption(this, this->Options.paddingMode, static_cast<polycube::PaddingMode>(A::Clamp(mode, 0, 3)));
}

int vtkPolycubeHexExtraction::GetPaddingMode()
{
  return static_cast<int>(this->Options.paddingMode);
}

void vtkPolycubeHexExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetHexCount: " << this->GetTargetHexCount() << "\n";
  os << indent << "Scale: " << this->GetScale() << "\n";
  os << indent << "TargetHexSize: " << this->GetTargetHexSize() << "\n";
  os << indent << "KeepExtents: " << (this->GetKeepExtents() ? "On" : "Off") << "\n";
  os << indent << "CollapseThinLayers: " << (this->GetCollapseThinLayers() ? "On" : "Off") << "\n";
  static const char* const paddingModes[] = { "Off", "On", "Automatic", "Selective" };
  os << indent << "PaddingMode: " << paddingModes[this->GetPaddingMode()] << "\n";
  os << indent << "PaddingThickness: " << this->GetPaddingThickness() << "\n";
  os << indent << "SecondPaddingThickness: " << this->GetSecondPaddingThickness() << "\n";
  os << indent << "SmoothEdgeAngle: " << this->GetSmoothEdgeAngle() << "\n";
  os << indent << "Smoothing: " << (this->GetSmoothing() ? "On" : "Off") << "\n";
  os << indent << "SmoothingIterations: " << this->GetSmoothingIterations() << "\n";
  os << indent << "OptimizationIterations: " << this->GetOptimizationIterations() << "\n";
  os << indent << "InversionRepairIterations: " << this->GetInversionRepairIterations() << "\n";
  os << indent << "OptimizationThreshold: " << this->GetOptimizationThreshold() << "\n";
  os << indent << "FittingTolerance: " << this->GetFittingTolerance() << "\n";
  os << indent << "FittingIterations: " << this->GetFittingIterations() << "\n";
  os << indent << "FinalFitting: " << (this->GetFinalFitting() ? "on" : "off") << "\n";
  os << indent << "CornerOptimization: " << (this->GetCornerOptimization() ? "on" : "off") << "\n";
  os << indent << "MaximumInvertedHexes: " << this->GetMaximumInvertedHexes() << "\n";
  os << indent << "MaximumRelativeHausdorff: " << this->GetMaximumRelativeHausdorff() << "\n";
}
