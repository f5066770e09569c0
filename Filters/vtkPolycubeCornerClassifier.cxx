#include "vtkPolycubeCornerClassifier.h"

#include "PolycubeArrayNames.h"

#include "ValidityChecker.h"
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
    if (!vtkPolycubeSurfaceAdapter::PrepareLabeledSurface(
          input, this->LabelArrayName.c_str(), mesh, validation, labels, error))
    {
      return fail(error);
    }
    vtkPolycubeSurfaceAdapter::EmitWarnings(this, validation);
    polycube::ValidityChecker checker(this->Options);
    const polycube::ValidityReport& report = checker.Evaluate(mesh, labels);
    this->UpdateProgress(0.7);

    // Output 0: the surface with charts and corners.
    vtkPolycubeSurfaceAdapter::CopySurface(
      input, mesh, validation.flippedInward || validation.reorientedConsistently, surface);
    vtkPolycubeSurfaceAdapter::AddValidityArrays(report, surface);
    surface->GetCellData()->SetActiveScalars(polycube::names::ChartId);

    // Output 1: loops as closed polylines over the surface points.
    loopsOutput->Initialize();
    loopsOutput->SetPoints(surface->GetPoints());
    vtkNew<vtkCellArray> lines;
    std::vector<int> chart, label, delta, t1, t2, t3, t4, residual;
    for (const polycube::BoundaryLoop& loop : report.loops)
    {
      if (loop.vertices.empty())
      {
        continue;
      }
      lines->InsertNextCell(static_cast<vtkIdType>(loop.vertices.size() + 1));
      for (int v : loop.vertices)
      {
        lines->InsertCellPoint(v);
      }
      lines->InsertCellPoint(loop.vertices.front());
      chart.push_back(loop.chart);
      label.push_back(loop.label);
      delta.push_back(loop.delta);
      t1.push_back(loop.nT[1]);
      t2.push_back(loop.nT[2]);
      t3.push_back(loop.nT[3]);
      t4.push_back(loop.nT[4]);
      residual.push_back(loop.residual);
    }
    loopsOutput->SetLines(lines);
    vtkCellData* loopData = loopsOutput->GetCellData();
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::ChartId, chart));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::PolycubeLabel, label));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::LoopDelta, delta));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::T1, t1));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::T2, t2));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::T3, t3));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::T4, t4));
    loopData->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::LoopResidual, residual));
    loopData->SetActiveScalars(polycube::names::LoopResidual);

    // Output 2: corner points.
    vtkNew<vtkPoints> cornerPoints;
    cornerPoints->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts;
    std::vector<int> cornerType, cornerConnectivity;
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (report.cornerType[v] != 0)
      {
        const polycube::Vec3& p = mesh.Point(v);
        const vtkIdType id = cornerPoints->InsertNextPoint(p.x(), p.y(), p.z());
        verts->InsertNextCell(1, &id);
        cornerType.push_back(report.cornerType[v]);
        cornerConnectivity.push_back(report.cornerConnectivity[v]);
      }
    }
    cornersOutput->Initialize();
    cornersOutput->SetPoints(cornerPoints);
    cornersOutput->SetVerts(verts);
    cornersOutput->GetPointData()->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::CornerType, cornerType));
    cornersOutput->GetPointData()->AddArray(
      vtkPolycubeSurfaceAdapter::MakeIntArray(polycube::names::CornerConnectivity, cornerConnectivity));
    cornersOutput->GetPointData()->SetActiveScalars(polycube::names::CornerType);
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
