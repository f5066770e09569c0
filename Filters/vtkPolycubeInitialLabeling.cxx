#include "vtkPolycubeInitialLabeling.h"

#include "PolycubeArrayNames.h"

#include "Charts.h"
#include "InitialLabeling.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPolycubeInitialLabeling);

using A = vtkPolycubeSurfaceAdapter;

vtkPolycubeInitialLabeling::vtkPolycubeInitialLabeling() = default;

int vtkPolycubeInitialLabeling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The setters clamp ranges, but NaN passes a clamp and would make every energy NaN.
  if (!std::isfinite(this->Options.fidelity) || !std::isfinite(this->Options.compactness))
  {
    vtkErrorMacro(<< "Fidelity and Compactness must be finite (got " << this->Options.fidelity << ", "
                  << this->Options.compactness << ")");
    output->Initialize();
    return 0;
  }
  try
  {
    polycube::TriangleMesh mesh;
    polycube::ValidationReport report;
    std::string error;
    if (!vtkPolycubeSurfaceAdapter::PrepareSurface(input, mesh, report, error))
    {
      vtkErrorMacro(<< error);
      output->Initialize();
      return 0;
    }
    vtkPolycubeSurfaceAdapter::EmitWarnings(this, report);
    this->UpdateProgress(0.1);

    const polycube::LabelingResult result = polycube::InitialLabeling::Compute(mesh, this->Options);
    this->UpdateProgress(0.9);

    polycube_vtk::WriteLabeling(
      input, mesh, report.flippedInward || report.reorientedConsistently, report.genus, this->Options, result, output);
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "labeling failed: " << e.what());
    output->Initialize();
    return 0;
  }
}

void vtkPolycubeInitialLabeling::SetFidelity(double value)
{
  A::SetOption(this, this->Options.fidelity, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeInitialLabeling::SetCompactness(double value)
{
  A::SetOption(this, this->Options.compactness, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeInitialLabeling::SetMaximumSweeps(int value)
{
  A::SetOption(this, this->Options.maximumSweeps, A::Clamp<int>(value, 1, 100));
}

void vtkPolycubeInitialLabeling::SetWeightByEdgeLength(bool value)
{
  A::SetOption(this, this->Options.weightByEdgeLength, value);
}

void vtkPolycubeInitialLabeling::SetWeightByArea(bool value)
{
  A::SetOption(this, this->Options.weightByArea, value);
}

double vtkPolycubeInitialLabeling::GetFidelity()
{
  return this->Options.fidelity;
}

double vtkPolycubeInitialLabeling::GetCompactness()
{
  return this->Options.compactness;
}

bool vtkPolycubeInitialLabeling::GetWeightByEdgeLength()
{
  return this->Options.weightByEdgeLength;
}

bool vtkPolycubeInitialLabeling::GetWeightByArea()
{
  return this->Options.weightByArea;
}

int vtkPolycubeInitialLabeling::GetMaximumSweeps()
{
  return this->Options.maximumSweeps;
}

void vtkPolycubeInitialLabeling::SetMethod(int method)
{
  A::SetOption(this, this->Options.method,
    A::Clamp(method, static_cast<int>(GRAPH_CUT), static_cast<int>(CLOSEST_AXIS)) == CLOSEST_AXIS
      ? polycube::LabelingOptions::Method::ClosestAxis
      : polycube::LabelingOptions::Method::GraphCut);
}

int vtkPolycubeInitialLabeling::GetMethod()
{
  return this->Options.method == polycube::LabelingOptions::Method::ClosestAxis ? CLOSEST_AXIS : GRAPH_CUT;
}

void vtkPolycubeInitialLabeling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->GetMethod() == CLOSEST_AXIS ? "ClosestAxis" : "GraphCut") << "\n";
  os << indent << "Fidelity: " << this->GetFidelity() << "\n";
  os << indent << "Compactness: " << this->GetCompactness() << "\n";
  os << indent << "WeightByEdgeLength: " << (this->GetWeightByEdgeLength() ? "On" : "Off") << "\n";
  os << indent << "WeightByArea: " << (this->GetWeightByArea() ? "On" : "Off") << "\n";
  os << indent << "MaximumSweeps: " << this->GetMaximumSweeps() << "\n";
}
