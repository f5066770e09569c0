#include "vtkPolycubeInitialLabeling.h"

#include "Charts.h"
#include "InitialLabeling.h"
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

vtkPolycubeInitialLabeling::vtkPolycubeInitialLabeling() = default;

int vtkPolycubeInitialLabeling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The setters clamp ranges, but NaN passes a clamp and would make every energy NaN.
  if (!std::isfinite(this->Fidelity) || !std::isfinite(this->Compactness))
  {
    vtkErrorMacro(<< "Fidelity and Compactness must be finite (got " << this->Fidelity << ", " << this->Compactness
                  << ")");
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

    polycube::LabelingOptions options;
    options.method = this->Method == CLOSEST_AXIS ? polycube::LabelingOptions::Method::ClosestAxis
                                                  : polycube::LabelingOptions::Method::GraphCut;
    options.fidelity = this->Fidelity;
    options.compactness = this->Compactness;
    options.weightByEdgeLength = this->WeightByEdgeLength;
    options.weightByArea = this->WeightByArea;
    options.maximumSweeps = this->MaximumSweeps;
    const polycube::LabelingResult result = polycube::InitialLabeling::Compute(mesh, options);
    this->UpdateProgress(0.9);

    vtkPolycubeSurfaceAdapter::CopySurface(
      input, mesh, report.flippedInward || report.reorientedConsistently, output);
    output->GetCellData()->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray("PolycubeLabel", result.labels));
    output->GetCellData()->SetActiveScalars("PolycubeLabel");

    vtkFieldData* fields = output->GetFieldData();
    vtkPolycubeSurfaceAdapter::SetField(fields, "LabelingDataEnergy", result.dataEnergy);
    vtkPolycubeSurfaceAdapter::SetField(fields, "LabelingSmoothnessEnergy", result.smoothnessEnergy);
    vtkPolycubeSurfaceAdapter::SetField(fields, "LabelingEnergy", result.TotalEnergy());
    vtkPolycubeSurfaceAdapter::SetField(fields, "LabelingSweeps", result.sweeps);
    vtkPolycubeSurfaceAdapter::SetField(
      fields, "NumberOfCharts", polycube::ComputeCharts(mesh, result.labels).NumberOfCharts());
    vtkPolycubeSurfaceAdapter::SetField(fields, "Genus", report.genus);
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "labeling failed: " << e.what());
    output->Initialize();
    return 0;
  }
}

void vtkPolycubeInitialLabeling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == CLOSEST_AXIS ? "ClosestAxis" : "GraphCut") << "\n";
  os << indent << "Fidelity: " << this->Fidelity << "\n";
  os << indent << "Compactness: " << this->Compactness << "\n";
  os << indent << "WeightByEdgeLength: " << (this->WeightByEdgeLength ? "On" : "Off") << "\n";
  os << indent << "WeightByArea: " << (this->WeightByArea ? "On" : "Off") << "\n";
  os << indent << "MaximumSweeps: " << this->MaximumSweeps << "\n";
}
