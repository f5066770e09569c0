#include "vtkPolycubeSurfaceRemeshing.h"

#include "PolycubeArrayNames.h"

#include "SurfaceRemesher.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPolycubeSurfaceRemeshing);

using A = vtkPolycubeSurfaceAdapter;

vtkPolycubeSurfaceRemeshing::vtkPolycubeSurfaceRemeshing() = default;

int vtkPolycubeSurfaceRemeshing::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The setters clamp ranges, but NaN passes a clamp.
  const polycube::RemeshOptions& options = this->Options;
  if (std::isnan(options.targetEdgeLength) || std::isnan(options.featureAngleDegrees) ||
    std::isnan(options.pruneFeatureLength))
  {
    vtkErrorMacro(<< "TargetEdgeLength, FeatureAngle and PruneFeatureLength must be numbers (got "
                  << options.targetEdgeLength << ", " << options.featureAngleDegrees << ", "
                  << options.pruneFeatureLength << ")");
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

    polycube::TriangleMesh remeshed;
    const polycube::RemeshResult result = polycube::RemeshSurface(mesh, options, remeshed);
    if (!result.ok)
    {
      vtkErrorMacro(<< "remeshing failed: " << result.message);
      output->Initialize();
      return 0;
    }
    this->UpdateProgress(0.95);

    polycube_vtk::WriteRemeshing(remeshed, result, output);
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "remeshing failed: " << e.what());
    output->Initialize();
    return 0;
  }
}

void vtkPolycubeSurfaceRemeshing::SetTargetEdgeLength(double value)
{
  A::SetOption(this, this->Options.targetEdgeLength, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeSurfaceRemeshing::SetFeatureAngle(double value)
{
  A::SetOption(this, this->Options.featureAngleDegrees, A::Clamp<double>(value, 1.0, 179.0));
}

void vtkPolycubeSurfaceRemeshing::SetNumberOfIterations(int value)
{
  A::SetOption(this, this->Options.iterations, A::Clamp<int>(value, 0, 100));
}

void vtkPolycubeSurfaceRemeshing::SetPruneFeatureLength(double value)
{
  A::SetOption(this, this->Options.pruneFeatureLength, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeSurfaceRemeshing::SetMaximumNumberOfTriangles(int value)
{
  A::SetOption(this, this->Options.maxTriangles, A::Clamp<int>(value, 1, VTK_INT_MAX));
}

void vtkPolycubeSurfaceRemeshing::SetCollapseShortEdges(bool value)
{
  A::SetOption(this, this->Options.collapseShortEdges, value);
}

double vtkPolycubeSurfaceRemeshing::GetTargetEdgeLength()
{
  return this->Options.targetEdgeLength;
}

double vtkPolycubeSurfaceRemeshing::GetFeatureAngle()
{
  return this->Options.featureAngleDegrees;
}

int vtkPolycubeSurfaceRemeshing::GetNumberOfIterations()
{
  return this->Options.iterations;
}

bool vtkPolycubeSurfaceRemeshing::GetCollapseShortEdges()
{
  return this->Options.collapseShortEdges;
}

double vtkPolycubeSurfaceRemeshing::GetPruneFeatureLength()
{
  return this->Options.pruneFeatureLength;
}

int vtkPolycubeSurfaceRemeshing::GetMaximumNumberOfTriangles()
{
  return this->Options.maxTriangles;
}

void vtkPolycubeSurfaceRemeshing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->GetTargetEdgeLength() << "\n";
  os << indent << "FeatureAngle: " << this->GetFeatureAngle() << "\n";
  os << indent << "NumberOfIterations: " << this->GetNumberOfIterations() << "\n";
  os << indent << "CollapseShortEdges: " << (this->GetCollapseShortEdges() ? "On" : "Off") << "\n";
  os << indent << "PruneFeatureLength: " << this->GetPruneFeatureLength() << "\n";
  os << indent << "MaximumNumberOfTriangles: " << this->GetMaximumNumberOfTriangles() << "\n";
}
