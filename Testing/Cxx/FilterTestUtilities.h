// Shared helpers of the filter tests: reading models, capturing VTK error messages, and
// building vtkPolyData from core meshes.
#pragma once

#include "TriangleMesh.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace polycube_test
{

/// Collects the error and warning messages an algorithm emits during one Update().
class MessageCapture
{
public:
  explicit MessageCapture(vtkAlgorithm* algorithm)
    : algorithm(algorithm)
  {
    this->callback->SetCallback(&MessageCapture::OnEvent);
    this->callback->SetClientData(this);
    this->errorTag = algorithm->AddObserver(vtkCommand::ErrorEvent, this->callback);
    this->warningTag = algorithm->AddObserver(vtkCommand::WarningEvent, this->callback);
    this->executiveTag = algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->callback);
  }
  ~MessageCapture()
  {
    this->algorithm->RemoveObserver(this->errorTag);
    this->algorithm->RemoveObserver(this->warningTag);
    this->algorithm->GetExecutive()->RemoveObserver(this->executiveTag);
  }
  std::string errors;
  std::string warnings;

private:
  static void OnEvent(vtkObject*, unsigned long event, void* self, void* text)
  {
    auto* capture = static_cast<MessageCapture*>(self);
    (event == vtkCommand::ErrorEvent ? capture->errors : capture->warnings) += static_cast<const char*>(text);
  }
  vtkAlgorithm* algorithm;
  vtkNew<vtkCallbackCommand> callback;
  unsigned long errorTag, warningTag, executiveTag;
};

inline vtkSmartPointer<vtkPolyData> ReadOBJ(const std::string& name)
{
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName((std::string(POLYCUBE_DATA_DIR) + "/" + name).c_str());
  reader->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(reader->GetOutput());
  return surface;
}

inline vtkSmartPointer<vtkPolyData> ToPolyData(const polycube::TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const polycube::Vec3& p : mesh.Points())
  {
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  for (const polycube::Triangle& t : mesh.Triangles())
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

/// A surface with its labels as cell array PolycubeLabel.
inline vtkSmartPointer<vtkPolyData> ToLabeledPolyData(const polycube::TriangleMesh& mesh, const std::vector<int>& labels)
{
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(mesh);
  vtkNew<vtkIntArray> array;
  array->SetName("PolycubeLabel");
  for (int l : labels)
  {
    array->InsertNextValue(l);
  }
  surface->GetCellData()->AddArray(array);
  return surface;
}

} // namespace polycube_test
