#include "vtkPolycubeSurfaceRemeshing.h"

#include "SurfaceRemesher.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPolycubeSurfaceRemeshing);

vtkPolycubeSurfaceRemeshing::vtkPolycubeSurfaceRemeshing() = default;

int vtkPolycubeSurfaceRemeshing::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The setters clamp ranges, but NaN passes a clamp.
  if (std::isnan(this->TargetEdgeLength) || std::isnan(this->FeatureAngle) || std::isnan(this->PruneFeatureLength))
  {
    vtkErrorMacro(<< "TargetEdgeLength, FeatureAngle and PruneFeatureLength must be numbers (got "
                  << this->TargetEdgeLength << ", " << this->FeatureAngle << ", " << this->PruneFeatureLength << ")");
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
    this->UpdateProgress(0.05);

    polycube::RemeshOptions options;
    options.targetEdgeLength = this->TargetEdgeLength;
    options.featureAngleDegrees = this->FeatureAngle;
    options.iterations = this->NumberOfIterations;
    options.collapseShortEdges = this->CollapseShortEdges;
    options.pruneFeatureLength = this->PruneFeatureLength;
    options.maxTriangles = this->MaximumNumberOfTriangles;
    polycube::TriangleMesh remeshed;
    const polycube::RemeshResult result = polycube::RemeshSurface(mesh, options, remeshed);
    if (!result.ok)
    {
      vtkErrorMacro(<< "remeshing failed: " << result.message);
      output->Initialize();
      return 0;
    }
    this->UpdateProgress(0.95);

    vtkPolycubeSurfaceAdapter::MeshToPolyData(remeshed, output);
    vtkFieldData* fields = output->GetFieldData();
    vtkPolycubeSurfaceAdapter::SetField(fields, "RemeshTargetEdgeLength", result.targetEdgeLength);
    vtkPolycubeSurfaceAdapter::SetField(fields, "RemeshMinimumAngle", result.minAngleDegrees);
    vtkPolycubeSurfaceAdapter::SetField(fields, "RemeshFeatureEdges", result.featureEdges);
    vtkPolycubeSurfaceAdapter::SetField(fields, "RemeshCornerVertices", result.cornerVertices);
    vtkPolycubeSurfaceAdapter::SetField(fields, "RemeshMaximumDistance", result.maxDistanceToInput);
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "remeshing failed: " << e.what());
    output->Initialize();
    return 0;
  }
}

void vtkPolycubeSurfaceRemeshing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "CollapseShortEdges: " << (this->CollapseShortEdges ? "On" : "Off") << "\n";
  os << indent << "PruneFeatureLength: " << this->PruneFeatureLength << "\n";
  os << indent << "MaximumNumberOfTriangles: " << this->MaximumNumberOfTriangles << "\n";
}
