#include "vtkPolycubeSurfaceAdapter.h"

#include "PolycubeArrayNames.h"

#include "Labels.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <limits>

void vtkPolycubeSurfaceAdapter::Convert(vtkPolyData* input, polycube::TriangleMesh& mesh, int& nonTriangleCells)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::vector<polycube::Vec3> points(static_cast<size_t>(numberOfPoints));
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    points[i] = polycube::Vec3(p[0], p[1], p[2]);
  }
  nonTriangleCells = static_cast<int>(input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips());
  std::vector<polycube::Triangle> triangles;
  if (vtkCellArray* polys = input->GetPolys())
  {
    triangles.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
    {
      // Polygons are fan-split so that the validator can still report the other defects of
      // the surface; the caller rejects them anyway.
      // An id that int cannot hold becomes -1 (reported as referring to no point) instead of
      // wrapping around onto a real point.
      auto id = [](vtkIdType v) { return v >= 0 && v <= std::numeric_limits<int>::max() ? static_cast<int>(v) : -1; };
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        triangles.push_back({ id(pts[0]), id(pts[k]), id(pts[k + 1]) });
      }
      nonTriangleCells += npts != 3;
    }
  }
  mesh.SetGeometry(std::move(points), std::move(triangles));
}

bool vtkPolycubeSurfaceAdapter::PrepareSurface(vtkPolyData* input, polycube::TriangleMesh& mesh,
  polycube::ValidationReport& report, std::string& error)
{
  if (!input)
  {
    error = "no input surface";
    return false;
  }
  int nonTriangleCells = 0;
  Convert(input, mesh, nonTriangleCells);
  report = polycube::MeshValidator().CheckAndOrient(mesh);
  if (nonTriangleCells > 0)
  {
    report.nonTriangleCells = nonTriangleCells;
    report.errors.insert(report.errors.begin(),
      std::to_string(nonTriangleCells) + " non-triangle cell" + (nonTriangleCells == 1 ? "" : "s") +
        " (vertices, lines, strips, quads or polygons): triangulate the surface first");
  }
  if (!report.IsValid())
  {
    error = "invalid surface: " + report.ErrorSummary();
    return false;
  }
  return true;
}

bool vtkPolycubeSurfaceAdapter::ReadLabels(vtkPolyData* input, const char* arrayName, std::vector<int>& labels,
  std::string& error)
{
  vtkDataArray* array = input->GetCellData()->GetArray(arrayName);
  if (!array && input->GetCellData()->GetAbstractArray(arrayName))
  {
    error = std::string("cell array '") + arrayName + "' is a " +
      input->GetCellData()->GetAbstractArray(arrayName)->GetClassName() +
      ", not a numeric array: expected one integer label 0..5 per triangle";
    return false;
  }
  if (!array)
  {
    error = std::string("no cell array '") + arrayName + "': label the surface first (Polycube Initial Labeling)";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    error = std::string("cell array '") + arrayName + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components (expected 1)";
    return false;
  }
  const vtkIdType n = array->GetNumberOfTuples();
  if (n != input->GetNumberOfCells())
  {
    error = std::string("cell array '") + arrayName + "' has " + std::to_string(n) + " values for " +
      std::to_string(input->GetNumberOfCells()) + " cells";
    return false;
  }
  labels.resize(static_cast<size_t>(n));
  int fractional = 0, outOfRange = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double value = array->GetTuple1(i);
    if (!(value == std::floor(value)))
    {
      ++fractional;
      labels[i] = -1;
    }
    else if (!(value >= 0 && value < polycube::NumberOfLabels)) // before the cast: beyond int it is UB
    {
      ++outOfRange;
      labels[i] = -1;
    }
    else
    {
      labels[i] = static_cast<int>(value);
    }
  }
  if (fractional + outOfRange > 0)
  {
    error = std::string("invalid labeling in '") + arrayName + "': ";
    if (fractional > 0)
    {
      error += std::to_string(fractional) + " non-integer value" + (fractional == 1 ? "" : "s");
    }
    if (outOfRange > 0)
    {
      error += std::string(fractional > 0 ? ", " : "") + std::to_string(outOfRange) + " value" +
        (outOfRange == 1 ? "" : "s") + " outside 0..5";
    }
    return false;
  }
  return true;
}

void vtkPolycubeSurfaceAdapter::EmitWarnings(vtkObject* filter, const polycube::ValidationReport& report)
{
  for (const std::string& warning : report.warnings)
  {
    vtkWarningWithObjectMacro(filter, << warning);
  }
}

bool vtkPolycubeSurfaceAdapter::PrepareLabeledSurface(vtkPolyData* input, const char* arrayName,
  polycube::TriangleMesh& mesh, polycube::ValidationReport& report, std::vector<int>& labels, std::string& error,
  Eigen::Matrix3d* axes)
{
  if (!PrepareSurface(input, mesh, report, error) || !ReadLabels(input, arrayName, labels, error))
  {
    return false;
  }
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  if (vtkDataArray* field = input->GetFieldData()->GetArray(polycube::names::PolycubeAxes))
  {
    bool finite = field->GetNumberOfComponents() == 9 && field->GetNumberOfTuples() >= 1;
    for (int k = 0; finite && k < 9; ++k)
    {
      rotation(k / 3, k % 3) = field->GetComponent(0, k);
      finite = std::isfinite(rotation(k / 3, k % 3));
    }
    if (!finite || (rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      std::abs(rotation.determinant() - 1.0) > 1e-6)
    {
      error = std::string("field data ") + polycube::names::PolycubeAxes + " is not a rotation (9 values, row-major)";
      return false;
    }
    polycube::TurnPoints(rotation, mesh.MutablePoints());
  }
  if (axes)
  {
    *axes = rotation;
  }
  return true;
}

void vtkPolycubeSurfaceAdapter::CopySurface(vtkPolyData* input, const polycube::TriangleMesh& mesh, bool reoriented,
  vtkPolyData* output)
{
  output->ShallowCopy(input);
  if (!reoriented)
  {
    return;
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.NumberOfTriangles(), 3 * mesh.NumberOfTriangles());
  for (const polycube::Triangle& t : mesh.Triangles())
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
}

void vtkPolycubeSurfaceAdapter::MeshToPolyData(const polycube::TriangleMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    const polycube::Vec3& p = mesh.Point(i);
    points->SetPoint(i, p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(mesh.NumberOfTriangles(), 3 * mesh.NumberOfTriangles());
  for (const polycube::Triangle& t : mesh.Triangles())
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
}

vtkSmartPointer<vtkIntArray> vtkPolycubeSurfaceAdapter::MakeIntArray(const char* name, const std::vector<int>& values)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

void vtkPolycubeSurfaceAdapter::SetField(vtkFieldData* fields, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->RemoveArray(name);
  fields->AddArray(array);
}

void vtkPolycubeSurfaceAdapter::SetField(vtkFieldData* fields, const char* name, int value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->RemoveArray(name);
  fields->AddArray(array);
}

void vtkPolycubeSurfaceAdapter::SetField(vtkFieldData* fields, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fields->RemoveArray(name);
  fields->AddArray(array);
}

void vtkPolycubeSurfaceAdapter::AddValidityArrays(const polycube::ValidityReport& r, vtkPolyData* surface)
{
  using A = vtkPolycubeSurfaceAdapter;
  surface->GetCellData()->AddArray(A::MakeIntArray(polycube::names::ChartId, r.charts.triangleChart));
  surface->GetPointData()->AddArray(A::MakeIntArray(polycube::names::CornerType, r.cornerType));
  surface->GetPointData()->AddArray(A::MakeIntArray(polycube::names::CornerConnectivity, r.cornerConnectivity));
  surface->GetPointData()->AddArray(A::MakeIntArray(polycube::names::TurningPoint, r.turningPoint));
  vtkFieldData* fields = surface->GetFieldData();
  A::SetField(fields, polycube::names::nV3, r.nV3);
  A::SetField(fields, polycube::names::nV5, r.nV5);
  A::SetField(fields, polycube::names::nV6, r.nV6);
  A::SetField(fields, polycube::names::nV6Connectivity3, r.nV6ByConnectivity[3]);
  A::SetField(fields, polycube::names::nV6Connectivity4, r.nV6ByConnectivity[4]);
  A::SetField(fields, polycube::names::nV6Connectivity6, r.nV6ByConnectivity[6]);
  A::SetField(fields, polycube::names::nErrorVertices, r.nErrorVertices);
  A::SetField(fields, polycube::names::nTurningPoints, r.nTurningPoints);
  A::SetField(fields, polycube::names::Genus, r.genus);
  A::SetField(fields, polycube::names::NumberOfCharts, r.numberOfCharts);
  A::SetField(fields, polycube::names::NumberOfLoops, static_cast<int>(r.loops.size()));
  A::SetField(fields, polycube::names::NumberOfCorners, r.numberOfCorners);
  A::SetField(fields, polycube::names::Condition1, static_cast<int>(r.condition1));
  A::SetField(fields, polycube::names::Condition2, static_cast<int>(r.condition2));
  A::SetField(fields, polycube::names::Condition3, static_cast<int>(r.condition3));
  A::SetField(fields, polycube::names::EnhancedValid, static_cast<int>(r.enhancedValid));
  A::SetField(fields, polycube::names::TraditionalValid, static_cast<int>(r.traditionalValid));
  A::SetField(fields, polycube::names::InvalidityScore, r.invalidityScore);
  A::SetField(fields, polycube::names::ValidityEnergy, r.validityEnergy);
  vtkNew<vtkStringArray> failures;
  failures->SetName(polycube::names::ValidityFailures);
  for (const std::string& f : r.failures)
  {
    failures->InsertNextValue(f);
  }
  fields->RemoveArray(polycube::names::ValidityFailures);
  fields->AddArray(failures);
}
