#include "vtkPolycubeCornerClassifier.h"

#include "PolycubeArrayNames.h"

#include "ValidityChecker.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <exception>

vtkStandardNewMacro(vtkPolycubeCornerClassifier);

using A = vtkPolycubeSurfaceAdapter;

vtkPolycubeCornerClassifier::vtkPolycubeCornerClassifier()
{
  this->SetNumberOfOutputPorts(3);
}

vtkPolyData* vtkPolycubeCornerClassifier::GetLoopsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkPolycubeCornerClassifier::GetCornersOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}


int vtkPolycubeCornerClassifier::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* loopsOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* cornersOutput = vtkPolyData::GetData(outputVector, 2);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    surface->Initialize();
    loopsOutput->Initialize();
    cornersOutput->Initialize();
    return 0;
  };
  try
  {
    polycube::TriangleMesh mesh;
    polycube::ValidationReport validation;
    std::vector<int> labels;
    std::string error;
    Eigen::Matrix3d axes;
    if (!vtkPolycubeSurfaceAdapter::PrepareLabeledSurface(
          input, this->LabelArrayName.c_str(), mesh, validation, labels, error, &axes))
    {
      return fail(error);
    }
    vtkPolycubeSurfaceAdapter::EmitWarnings(this, validation);
    polycube::ValidityChecker checker(this->Options);
    const polycube::ValidityReport& report = checker.Evaluate(mesh, labels);
    this->UpdateProgress(0.7);
    polycube::TurnPoints(axes.transpose(), mesh.MutablePoints()); // the corners in the input's frame

    polycube_vtk::WriteClassification(input, mesh, validation.flippedInward || validation.reorientedConsistently,
      report, surface, loopsOutput, cornersOutput);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("corner classification failed: ") + e.what());
  }
}

void vtkPolycubeCornerClassifier::SetGeneralValence(bool value)
{
  A::SetOption(this, this->Options.generalValence, value);
}

bool vtkPolycubeCornerClassifier::GetGeneralValence()
{
  return this->Options.generalValence;
}

void vtkPolycubeCornerClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GeneralValence: " << (this->GetGeneralValence() ? "On" : "Off") << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
}
