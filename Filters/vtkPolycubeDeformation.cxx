#include "vtkPolycubeDeformation.h"

#include "PolycubeArrayNames.h"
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

namespace
{
namespace names = polycube::names;
using A = vtkPolycubeSurfaceAdapter;

// Output 0: the tets at their original positions with their polycube coordinates, distortion
// per tet, the map's figures and the labeled boundary the hex extraction needs (points 0..n-1
// are the boundary's vertices; see PolycubeArrayNames.h).
void WriteTets(const polycube::DeformationResult& stage, vtkUnstructuredGrid* output)
{
  const polycube::PolycubeMapResult& map = stage.map;
  const polycube::TetMesh& tets = map.mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(tets.NumberOfPoints());
  vtkNew<vtkDoubleArray> polycubeCoordinates;
  polycubeCoordinates->SetName(names::PolycubeCoordinates);
  polycubeCoordinates->SetNumberOfComponents(3);
  polycubeCoordinates->SetNumberOfTuples(tets.NumberOfPoints());
  for (int i = 0; i < tets.NumberOfPoints(); ++i)
  {
    const Eigen::Vector3d& p = tets.points[i];
    points->SetPoint(i, p.x(), p.y(), p.z());
    const Eigen::Vector3d& q = map.points[i];
    polycubeCoordinates->SetTuple3(i, q.x(), q.y(), q.z());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(tets.NumberOfTets(), 4 * tets.NumberOfTets());
  for (const polycube::Tet& t : tets.tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    cells->InsertNextCell(4, ids);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
  output->GetPointData()->AddArray(polycubeCoordinates);
  auto addCellArray = [&](const char* name, const std::vector<double>& values) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), array->GetPointer(0));
    output->GetCellData()->AddArray(array);
  };
  addCellArray(names::VolumeRatio, map.tetDeterminant);
  addCellArray(names::Stretch, map.tetStretch);
  addCellArray(names::ConformalDistortion, map.tetConformal);
  output->GetCellData()->SetActiveScalars(names::Stretch);
  vtkFieldData* fields = output->GetFieldData();
  A::SetField(fields, names::NumberOfTets, tets.NumberOfTets());
  A::SetField(fields, names::InvertedTets, map.invertedTets);
  A::SetField(fields, names::FlippedBoundaryTriangles, map.flippedBoundaryTriangles);
  A::SetField(fields, names::PlanarityError, map.planarityError);
  A::SetField(fields, names::MinVolumeRatio, map.minDeterminant);
  A::SetField(fields, names::MaxVolumeRatio, map.maxDeterminant);
  A::SetField(fields, names::MeanStretch, map.meanStretch);
  A::SetField(fields, names::MaxStretch, map.maxStretch);
  A::SetField(fields, names::MeanConformalDistortion, map.meanConformal);
  A::SetField(fields, names::MaxConformalDistortion, map.maxConformal);
  A::SetField(fields, names::DeformationSeconds, map.seconds);
  A::SetField(fields, names::MapValid, static_cast<int>(stage.mapValid));
  A::SetField(fields, names::RelabeledTriangles, stage.relabeledTriangles);
  A::SetField(fields, names::InsertedSurfacePoints, stage.insertedSurfacePoints);
  A::SetField(fields, names::StraightenedEdges, map.straightenedEdges);
  A::SetField(fields, names::CornerSplits, stage.record.cornerSplits);
  A::SetField(fields, names::TetrahedralizationSeconds, stage.record.tetrahedralizationSeconds);
  A::SetField(fields, names::ArapSeconds, map.arapSeconds);
  A::SetField(fields, names::UntangleSeconds, map.untangleSeconds);
  A::SetField(fields, names::ArapIterations, map.arapIterations);
  A::SetField(fields, names::LbfgsIterations, map.lbfgsIterations);
  const polycube::TriangleMesh& surface = stage.surface;
  vtkNew<vtkIntArray> boundaryTriangles;
  boundaryTriangles->SetName(names::BoundaryTriangles);
  boundaryTriangles->SetNumberOfComponents(3);
  boundaryTriangles->SetNumberOfTuples(surface.NumberOfTriangles());
  for (int t = 0; t < surface.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      boundaryTriangles->SetTypedComponent(t, k, surface.Tri(t)[k]);
    }
  }
  fields->AddArray(boundaryTriangles);
  fields->AddArray(A::MakeIntArray(names::BoundaryLabels, stage.labels));
}

// Output 1: the polycube surface (surface points keep their ids: 0..n-1 of the tet mesh).
void WritePolycubeSurface(const polycube::DeformationResult& stage, vtkPolyData* output)
{
  const polycube::TriangleMesh& surface = stage.surface;
  const polycube::PolycubeMapResult& map = stage.map;
  vtkNew<vtkPoints> polycubePoints;
  polycubePoints->SetDataTypeToDouble();
  polycubePoints->SetNumberOfPoints(surface.NumberOfPoints());
  vtkNew<vtkDoubleArray> original;
  original->SetName(names::OriginalCoordinates);
  original->SetNumberOfComponents(3);
  original->SetNumberOfTuples(surface.NumberOfPoints());
  for (int i = 0; i < surface.NumberOfPoints(); ++i)
  {
    const Eigen::Vector3d& q = map.points[i];
    polycubePoints->SetPoint(i, q.x(), q.y(), q.z());
    const polycube::Vec3& p = surface.Point(i);
    original->SetTuple3(i, p.x(), p.y(), p.z());
  }
  A::MeshToPolyData(surface, output);
  output->SetPoints(polycubePoints);
  output->GetPointData()->AddArray(original);
  output->GetCellData()->AddArray(A::MakeIntArray(names::PolycubeLabel, stage.labels));
  output->GetCellData()->AddArray(A::MakeIntArray(names::ChartId, map.charts.triangleChart));
  output->GetCellData()->SetActiveScalars(names::PolycubeLabel);
  vtkNew<vtkDoubleArray> planes;
  planes->SetName(names::ChartPlane);
  for (double v : map.chartPlane)
  {
    planes->InsertNextValue(v);
  }
  output->GetFieldData()->AddArray(planes);
}
} // namespace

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
    if (!A::PrepareLabeledSurface(input, this->LabelArrayName.c_str(), mesh, validation, labels, error))
    {
      return fail(error);
    }
    A::EmitWarnings(this, validation);
    this->UpdateProgress(0.02);
    const polycube::DeformationResult stage =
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
    WriteTets(stage, tetOutput);
    WritePolycubeSurface(stage, surfaceOutput);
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
