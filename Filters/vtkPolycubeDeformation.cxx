#include "vtkPolycubeDeformation.h"

#include "PolycubeDeformation.h"
#include "Tetrahedralizer.h"
#include "ValidityChecker.h"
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
    if (!vtkPolycubeSurfaceAdapter::PrepareLabeledSurface(
          input, this->LabelArrayName.c_str(), mesh, validation, labels, error))
    {
      return fail(error);
    }
    vtkPolycubeSurfaceAdapter::EmitWarnings(this, validation);
    if (this->RequireValidLabeling)
    {
      polycube::ValidityChecker checker;
      const polycube::ValidityReport& report = checker.Evaluate(mesh, labels);
      if (!report.enhancedValid)
      {
        std::string reasons;
        for (const std::string& f : report.failures)
        {
          reasons += (reasons.empty() ? "" : "; ") + f;
        }
        return fail("the labeling is not valid by the validity theorem (validity energy " +
          std::to_string(report.validityEnergy) + "): " + reasons +
          ". Optimise it first (Polycube Label Optimizer)");
      }
    }
    this->UpdateProgress(0.02);

    // Triangles whose three vertices lie on one plane of another axis would be flattened by the
    // map: relabel them where that keeps the labeling valid, split the rest (labels inherited;
    // the surface triangulation is then finer than the input's).
    const int relabeled = polycube::PolycubeDeformation::RelabelDegenerateTriangles(mesh, labels);
    const int inserted = polycube::PolycubeDeformation::RefineDegenerateTriangles(mesh, labels);
    if (relabeled > 0 || inserted > 0)
    {
      vtkWarningMacro(<< "repaired triangles that the map would flatten: " << std::max(relabeled, 0)
                      << " relabeled, " << std::max(inserted, 0) << " points inserted by splits");
    }

    polycube::Tetrahedralizer tetrahedralizer;
    tetrahedralizer.SetQualityRatio(this->QualityRatio);
    tetrahedralizer.SetMaxVolume(this->MaximumTetVolume);
    tetrahedralizer.SetEdgeLengthFactor(this->EdgeLengthFactor);
    tetrahedralizer.SetMinimumEdgeFraction(this->MinimumEdgeFraction);
    polycube::PolycubeDeformation deformation;
    deformation.SetMaxArapIterations(this->MaximumArapIterations);
    deformation.SetMaxUntangleIterations(this->MaximumUntangleIterations);
    deformation.SetVolumeWeight(this->VolumeWeight);
    deformation.SetNumberOfThreads(this->NumberOfThreads);
    deformation.SetBoundaryWeight(this->BoundaryWeight);
    deformation.SetPreconditionedRefinement(this->PreconditionedRefinement);
    deformation.SetProgressCallback([this](double progress) {
      this->UpdateProgress(0.1 + 0.85 * progress);
      return !this->GetAbortExecute();
    });
    polycube::PolycubeMapResult map;
    polycube::TetrahedralizeAndMapRecord record;
    std::string problem;
    if (!deformation.TetrahedralizeAndMap(tetrahedralizer, mesh, labels, map, &record, &problem))
    {
      return fail(problem);
    }
    if (map.aborted || this->GetAbortExecute())
    {
      return fail("deformation aborted");
    }
    const bool mapped = map.ok;
    const int cornerSplits = record.cornerSplits;
    const double tetSeconds = record.tetrahedralizationSeconds;
    if (cornerSplits > 0)
    {
      vtkWarningMacro(<< "the first map had " << record.firstInvertedTets << " inverted tets and "
                      << record.firstFlippedBoundaryTriangles << " flipped boundary triangles; split " << cornerSplits
                      << " triangles spanning chart corners and mapped again: " << map.invertedTets << " and "
                      << map.flippedBoundaryTriangles);
    }
    const int defects = map.invertedTets + map.flippedBoundaryTriangles;
    const bool nearlyInjective = !mapped && !map.points.empty() && defects > 0 &&
      defects <= this->MaximumDefectFraction * map.mesh.NumberOfTets();
    if (nearlyInjective)
    {
      // A handful of inverted elements at tight corners: hex extraction and its smoothing can
      // still produce a valid mesh, so hand the map on, flagged.
      vtkWarningMacro(<< "the map has " << map.invertedTets << " inverted tets and " << map.flippedBoundaryTriangles
                      << " flipped boundary triangles (" << map.message
                      << "); passing it on with MapValid = 0 (within MaximumDefectFraction)");
    }
    else if (!mapped)
    {
      std::string message = "polycube map failed: " + map.message;
      if (!map.collapsedCharts.empty())
      {
        message += " (charts";
        for (int c : map.collapsedCharts)
        {
          message += " " + std::to_string(c);
        }
        message += ")";
      }
      return fail(message);
    }

    // Output 0: tets at original positions with polycube coordinates.
    const polycube::TetMesh& mapped_mesh = map.mesh;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(mapped_mesh.NumberOfPoints());
    vtkNew<vtkDoubleArray> polycubeCoordinates;
    polycubeCoordinates->SetName("PolycubeCoordinates");
    polycubeCoordinates->SetNumberOfComponents(3);
    polycubeCoordinates->SetNumberOfTuples(mapped_mesh.NumberOfPoints());
    for (int i = 0; i < mapped_mesh.NumberOfPoints(); ++i)
    {
      const Eigen::Vector3d& p = mapped_mesh.points[i];
      points->SetPoint(i, p.x(), p.y(), p.z());
      const Eigen::Vector3d& q = map.points[i];
      polycubeCoordinates->SetTuple3(i, q.x(), q.y(), q.z());
    }
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(mapped_mesh.NumberOfTets(), 4 * mapped_mesh.NumberOfTets());
    for (const polycube::Tet& t : mapped_mesh.tets)
    {
      const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
      cells->InsertNextCell(4, ids);
    }
    tetOutput->Initialize();
    tetOutput->SetPoints(points);
    tetOutput->SetCells(VTK_TETRA, cells);
    tetOutput->GetPointData()->AddArray(polycubeCoordinates);
    auto addCellArray = [&](const char* name, const std::vector<double>& values) {
      vtkNew<vtkDoubleArray> array;
      array->SetName(name);
      array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
      std::copy(values.begin(), values.end(), array->GetPointer(0));
      tetOutput->GetCellData()->AddArray(array);
    };
    addCellArray("VolumeRatio", map.tetDeterminant);
    addCellArray("Stretch", map.tetStretch);
    addCellArray("ConformalDistortion", map.tetConformal);
    tetOutput->GetCellData()->SetActiveScalars("Stretch");
    vtkFieldData* fields = tetOutput->GetFieldData();
    using A = vtkPolycubeSurfaceAdapter;
    A::SetField(fields, "NumberOfTets", mapped_mesh.NumberOfTets());
    A::SetField(fields, "InvertedTets", map.invertedTets);
    A::SetField(fields, "FlippedBoundaryTriangles", map.flippedBoundaryTriangles);
    A::SetField(fields, "PlanarityError", map.planarityError);
    A::SetField(fields, "MinVolumeRatio", map.minDeterminant);
    A::SetField(fields, "MaxVolumeRatio", map.maxDeterminant);
    A::SetField(fields, "MeanStretch", map.meanStretch);
    A::SetField(fields, "MaxStretch", map.maxStretch);
    A::SetField(fields, "MeanConformalDistortion", map.meanConformal);
    A::SetField(fields, "MaxConformalDistortion", map.maxConformal);
    A::SetField(fields, "DeformationSeconds", map.seconds);
    A::SetField(fields, "MapValid", static_cast<int>(mapped));
    A::SetField(fields, "RelabeledTriangles", std::max(relabeled, 0));
    A::SetField(fields, "InsertedSurfacePoints", std::max(inserted, 0));
    A::SetField(fields, "StraightenedEdges", map.straightenedEdges);
    A::SetField(fields, "CornerSplits", cornerSplits);
    A::SetField(fields, "TetrahedralizationSeconds", tetSeconds);
    A::SetField(fields, "ArapSeconds", map.arapSeconds);
    A::SetField(fields, "UntangleSeconds", map.untangleSeconds);
    A::SetField(fields, "ArapIterations", map.arapIterations);
    A::SetField(fields, "LbfgsIterations", map.lbfgsIterations);
    // The labeled boundary travels with the tets so that hex extraction needs only this output:
    // points 0..n-1 are the surface vertices, BoundaryTriangles index them.
    vtkNew<vtkIntArray> boundaryTriangles;
    boundaryTriangles->SetName("BoundaryTriangles");
    boundaryTriangles->SetNumberOfComponents(3);
    boundaryTriangles->SetNumberOfTuples(mesh.NumberOfTriangles());
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        boundaryTriangles->SetTypedComponent(t, k, mesh.Tri(t)[k]);
      }
    }
    fields->AddArray(boundaryTriangles);
    fields->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray("BoundaryLabels", labels));

    // Output 1: the polycube surface (surface points keep their ids: 0..n-1 of the tet mesh).
    vtkNew<vtkPoints> polycubePoints;
    polycubePoints->SetDataTypeToDouble();
    polycubePoints->SetNumberOfPoints(mesh.NumberOfPoints());
    vtkNew<vtkDoubleArray> original;
    original->SetName("OriginalCoordinates");
    original->SetNumberOfComponents(3);
    original->SetNumberOfTuples(mesh.NumberOfPoints());
    for (int i = 0; i < mesh.NumberOfPoints(); ++i)
    {
      const Eigen::Vector3d& q = map.points[i];
      polycubePoints->SetPoint(i, q.x(), q.y(), q.z());
      const polycube::Vec3& p = mesh.Point(i);
      original->SetTuple3(i, p.x(), p.y(), p.z());
    }
    vtkPolycubeSurfaceAdapter::MeshToPolyData(mesh, surfaceOutput);
    surfaceOutput->SetPoints(polycubePoints);
    surfaceOutput->GetPointData()->AddArray(original);
    surfaceOutput->GetCellData()->AddArray(vtkPolycubeSurfaceAdapter::MakeIntArray("PolycubeLabel", labels));
    surfaceOutput->GetCellData()->AddArray(
      vtkPolycubeSurfaceAdapter::MakeIntArray("ChartId", map.charts.triangleChart));
    surfaceOutput->GetCellData()->SetActiveScalars("PolycubeLabel");
    vtkNew<vtkDoubleArray> planes;
    planes->SetName("ChartPlane");
    for (double v : map.chartPlane)
    {
      planes->InsertNextValue(v);
    }
    surfaceOutput->GetFieldData()->AddArray(planes);
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("deformation failed: ") + e.what());
  }
}

void vtkPolycubeDeformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "QualityRatio: " << this->QualityRatio << "\n";
  os << indent << "MaximumTetVolume: " << this->MaximumTetVolume << "\n";
  os << indent << "EdgeLengthFactor: " << this->EdgeLengthFactor << "\n";
  os << indent << "MinimumEdgeFraction: " << this->MinimumEdgeFraction << "\n";
  os << indent << "MaximumArapIterations: " << this->MaximumArapIterations << "\n";
  os << indent << "MaximumUntangleIterations: " << this->MaximumUntangleIterations << "\n";
  os << indent << "VolumeWeight: " << this->VolumeWeight << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MaximumDefectFraction: " << this->MaximumDefectFraction << "\n";
  os << indent << "BoundaryWeight: " << this->BoundaryWeight << "\n";
  os << indent << "PreconditionedRefinement: " << (this->PreconditionedRefinement ? "On" : "Off") << "\n";
  os << indent << "RequireValidLabeling: " << (this->RequireValidLabeling ? "On" : "Off") << "\n";
  os << indent << "LabelArrayName: " << this->LabelArrayName << "\n";
}
