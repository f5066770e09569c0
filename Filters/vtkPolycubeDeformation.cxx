#include "vtkPolycubeDeformation.h"

#include "PolycubeArrayNames.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataObject.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <exception>

vtkStandardNewMacro(vtkPolycubeDeformation);

vtkPolycubeDeformation::vtkPolycubeDeformation()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

vtkPolyData* vtkPolycubeDeformation::GetPolycubeSurfaceOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkPolycubeDeformation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPolycubeDeformation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

using A = vtkPolycubeSurfaceAdapter;

int vtkPolycubeDeformation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* tetOutput = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* surfaceOutput = vtkPolyData::GetData(outputVector, 1);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    tetOutput->Initialize();
    surfaceOutput->Initialize();
    return 0;
  };
  try
  {
    polycube::TriangleMesh mesh;
    polycube::ValidationReport validation;
    std::vector<int> labels;
    std::string error;
    Eigen::Matrix3d axes;
    if (!A::PrepareLabeledSurface(input, this->LabelArrayName.c_str(), mesh, validation, labels, error, &axes))
    {
      return fail(error);
    }
    A::EmitWarnings(this, validation);
    this->UpdateProgress(0.02);
    polycube::DeformationResult stage =
      polycube::RunDeformation(mesh, labels, this->Options, [this](double progress) {
        this->UpdateProgress(0.1 + 0.85 * progress);
        return !this->GetAbortExecute();
      });
    for (const std::string& warning : stage.warnings)
    {
      vtkWarningMacro(<< warning);
    }
    if (stage.aborted || this->GetAbortExecute())
    {
      return fail("deformation aborted");
    }
    if (!stage.ok)
    {
      return fail(stage.message);
    }
    // The tets and the surface at their positions in the input's frame.
    polycube::TurnPoints(axes.transpose(), stage.map.mesh.points);
    polycube::TurnPoints(axes.transpose(), stage.surface.MutablePoints());
    polycube_vtk::WriteDeformation(stage, tetOutput, surfaceOutput);
    if (vtkDataArray* field = input->GetFieldData()->GetArray(polycube::names::PolycubeAxes))
    {
      tetOutput->GetFieldData()->AddArray(field);
      surfaceOutput->GetFieldData()->AddArray(field);
    }
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("deformation failed: ") + e.what());
  }
}

void vtkPolycubeDeformation::SetQualityRatio(double value)
{
  A::SetOption(this, this->Options.qualityRatio, A::Clamp<double>(value, 1.1, 10.0));
}

void vtkPolycubeDeformation::SetMaximumTetVolume(double value)
{
  A::SetOption(this, this->Options.maximumTetVolume, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeDeformation::SetEdgeLengthFactor(double value)
{
  A::SetOption(this, this->Options.edgeLengthFactor, A::Clamp<double>(value, 0.05, 100.0));
}

void vtkPolycubeDeformation::SetMinimumEdgeFraction(double value)
{
  A::SetOption(this, this->Options.minimumEdgeFraction, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeDeformation::SetMaximumArapIterations(int value)
{
  A::SetOption(this, this->Options.maximumArapIterations, A::Clamp<int>(value, 0, 10000));
}

void vtkPolycubeDeformation::SetMaximumUntangleIterations(int value)
{
  A::SetOption(this, this->Options.maximumUntangleIterations, A::Clamp<int>(value, 0, 10000));
}

void vtkPolycubeDeformation::SetVolumeWeight(double value)
{
  A::SetOption(this, this->Options.volumeWeight, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeDeformation::SetBoundaryWeight(double value)
{
  A::SetOption(this, this->Options.boundaryWeight, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeDeformation::SetMaximumDefectFraction(double value)
{
  A::SetOption(this, this->Options.maximumDefectFraction, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeDeformation::SetNumberOfThreads(int value)
{
  A::SetOption(this, this->Options.numberOfThreads, A::Clamp<int>(value, 1, 256));
}

void vtkPolycubeDeformation::SetPreconditionedRefinement(bool value)
{
  A::SetOption(this, this->Options.preconditionedRefinement, value);
}

void vtkPolycubeDeformation::SetRequireValidLabeling(bool value)
{
  A::SetOption(this, this->Options.requireValidLabeling, value);
}

double vtkPolycubeDeformation::GetQualityRatio()
{
  return this->Options.qualityRatio;
}

double vtkPolycubeDeformation::GetMaximumTetVolume()
{
  return this->Options.maximumTetVolume;
}

double vtkPolycubeDeformation::GetEdgeLengthFactor()
{
  return this->Options.edgeLengthFactor;
}

double vtkPolycubeDeformation::GetMinimumEdgeFraction()
{
  return this->Options.minimumEdgeFraction;
}

int vtkPolycubeDeformation::GetMaximumArapIterations()
{
  return this->Options.maximumArapIterations;
}

int vtkPolycubeDeformation::GetMaximumUntangleIterations()
{
  return this->Options.maximumUntangleIterations;
}

double vtkPolycubeDeformation::GetVolumeWeight()
{
  return this->Options.volumeWeight;
}

double vtkPolycubeDeformation::GetBoundaryWeight()
{
  return this->Options.boundaryWeight;
}

bool vtkPolycubeDeformation::GetPreconditionedRefinement()
{
  return this->Options.preconditionedRefinement;
}

double vtkPolycubeDeformation::GetMaximumDefectFraction()
{
  return this->Options.maximumDefectFraction;
}

int vtkPolycubeDeformation::GetNumberOfThreads()
{
  return this->Options.numberOfThreads;
}

bool vtkPolycubeDeformation::GetRequireValidLabeling()
{
  return this->Options.requireValidLabeling;
}

void vtkPolycubeDeformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QualityRatio: " << this->GetQualityRatio() << "\n";
  os << indent << "MaximumTetVolume: " << this->GetMaximumTetVolume() << "\n";
  os << indent << "EdgeLengthFactor: " << this->GetEdgeLengthFactor() << "\n";
  os << indent << "MinimumEdgeFraction: " << this->GetMinimumEdgeFraction() << "\n";
  os << indent << "MaximumArapIterations: " << this->GetMaximumArapIterations() << "\n";
  os << indent << "MaximumUntangleIterations: " << this->GetMaximumUntangleIterations() << "\n";
  os << indent << "VolumeWeight: " << this->GetVolumeWeight() << "\n";
  os << indent << "NumberOfThreads: " << this->GetNumberOfThreads() << "\n";
  os << indent << "MaximumDefectFraction: " << this->GetMaximumDefectFraction() << "\n";
  os << indent << "BoundaryWeight: " << this->GetBoundaryWeight() << "\n";
  os << indent << "PreconditionedRefinement: " << (this->GetPreconditionedRefinement() ? "On" : "Off") << "\n";
  os << indent << "RequireValidLabeling: " << (this->GetRequireValidLabeling() ? "On" : "Off") << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
}
