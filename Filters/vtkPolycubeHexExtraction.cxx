#include "vtkPolycubeHexExtraction.h"

#include "Charts.h"
#include "HexMeshBuilder.h"
#include "HexSurfaceDistance.h"
#include "PolycubeQuantization.h"
#include "TetMesh.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMeshQuality.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPolycubeHexExtraction);

namespace
{
// Reads the tets, their polycube coordinates and the labeled boundary written by
// vtkPolycubeDeformation. Returns an empty string or the reason the input is unusable.
std::string ReadInput(vtkUnstructuredGrid* input, polycube::TetMesh& tets, std::vector<Eigen::Vector3d>& polycube,
  polycube::TriangleMesh& surface, std::vector<int>& labels, int& invertedTets)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    return "empty input: expected the tetrahedra of Polycube Deformation";
  }
  vtkDataArray* coordinates = input->GetPointData()->GetArray("PolycubeCoordinates");
  if (!coordinates || coordinates->GetNumberOfComponents() != 3)
  {
    return "no 3-component point array 'PolycubeCoordinates': connect the output of Polycube Deformation";
  }
  vtkDataArray* triangles = vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BoundaryTriangles"));
  vtkDataArray* boundaryLabels = vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BoundaryLabels"));
  if (!triangles || triangles->GetNumberOfComponents() != 3 || !boundaryLabels ||
    boundaryLabels->GetNumberOfTuples() != triangles->GetNumberOfTuples())
  {
    return "no field arrays 'BoundaryTriangles' and 'BoundaryLabels': connect the output of Polycube Deformation";
  }
  const vtkIdType np = input->GetNumberOfPoints();
  tets.points.resize(np);
  polycube.resize(np);
  int nonFinite = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3], q[3];
    input->GetPoint(i, p);
    coordinates->GetTuple(i, q);
    tets.points[i] = Eigen::Vector3d(p[0], p[1], p[2]);
    polycube[i] = Eigen::Vector3d(q[0], q[1], q[2]);
    nonFinite += !(tets.points[i].allFinite() && polycube[i].allFinite());
  }
  if (nonFinite > 0)
  {
    return std::to_string(nonFinite) + " points with a NaN or infinite coordinate";
  }
  int nonTets = 0;
  vtkNew<vtkIdList> ids;
  tets.tets.clear();
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    if (input->GetCellType(c) != VTK_TETRA)
    {
      ++nonTets;
      continue;
    }
    input->GetCellPoints(c, ids);
    tets.tets.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
      static_cast<int>(ids->GetId(2)), static_cast<int>(ids->GetId(3)) });
  }
  if (nonTets > 0)
  {
    return std::to_string(nonTets) + " cells are not tetrahedra";
  }
  int inverted = 0;
  for (const polycube::Tet& t : tets.tets)
  {
    inverted += !(polycube::TetMesh::SignedVolume(polycube, t) > 0);
  }
  invertedTets = inverted;
  // A few inverted tets at tight corners (Polycube Deformation passes such maps on, flagged) only
  // disturb point location locally; many mean the map is unusable.
  if (inverted > 0.01 * static_cast<double>(tets.tets.size()))
  {
    return std::to_string(inverted) + " of " + std::to_string(tets.tets.size()) +
      " tetrahedra are inverted or flat in the polycube domain: the map is not injective (rerun Polycube "
      "Deformation)";
  }
  const int nt = static_cast<int>(triangles->GetNumberOfTuples());
  std::vector<polycube::Triangle> tris(nt);
  labels.resize(nt);
  int maxIndex = -1, badLabels = 0;
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      tris[t][k] = static_cast<int>(triangles->GetComponent(t, k));
      maxIndex = std::max(maxIndex, tris[t][k]);
    }
    labels[t] = static_cast<int>(boundaryLabels->GetTuple1(t));
    badLabels += labels[t] < 0 || labels[t] > 5;
  }
  if (maxIndex >= np || badLabels > 0)
  {
    return "corrupt boundary arrays (" + std::to_string(badLabels) + " labels outside 0..5)";
  }
  std::vector<polycube::Vec3> surfacePoints(tets.points.begin(), tets.points.begin() + (maxIndex + 1));
  surface.SetGeometry(std::move(surfacePoints), std::move(tris));
  surface.BuildAdjacency();
  tets.numberOfSurfacePoints = maxIndex + 1;
  return std::string();
}
} // namespace

int vtkPolycubeHexExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    output->Initialize();
    return 0;
  };
  try
  {
    polycube::TetMesh tets;
    std::vector<Eigen::Vector3d> polycubePoints;
    polycube::TriangleMesh surface;
    std::vector<int> labels;
    int invertedTets = 0;
    const std::string problem = ReadInput(input, tets, polycubePoints, surface, labels, invertedTets);
    if (!problem.empty())
    {
      return fail(problem);
    }
    if (invertedTets > 0)
    {
      vtkWarningMacro(<< invertedTets << " tetrahedra are inverted in the polycube domain; the hexes near them "
                      << "rely on smoothing (check InvertedHexes)");
    }
    const polycube::ChartSet charts = polycube::ComputeCharts(surface, labels);

    polycube::PolycubeQuantization quantization;
    quantization.SetScale(this->Scale);
    quantization.SetTargetHexSize(this->TargetHexSize);
    quantization.SetTargetHexCount(this->TargetHexCount);
    quantization.SetKeepExtents(this->KeepExtents);
    polycube::QuantizedPolycube quantized;
    std::vector<polycube::Vec3> surfacePolycube(polycubePoints.begin(), polycubePoints.begin() + surface.NumberOfPoints());
    if (!quantization.Quantize(surface, charts, surfacePolycube, quantized))
    {
      return fail("quantisation failed: " + quantized.message);
    }
    this->UpdateProgress(0.1);

    polycube::HexMeshBuilder builder;
    builder.SetPaddingMode(static_cast<polycube::PaddingMode>(this->PaddingMode));
    builder.SetPaddingThickness(this->PaddingThickness);
    builder.SetSmoothing(this->Smoothing && this->SmoothingIterations > 0);
    builder.Smoother().SetIterations(this->SmoothingIterations);
    builder.Smoother().SetOptimizationIterations(this->OptimizationIterations);
    builder.Smoother().SetInversionRepairIterations(this->InversionRepairIterations);
    builder.Smoother().SetOptimizationThreshold(this->OptimizationThreshold);
    builder.Smoother().SetFittingTolerance(this->FittingTolerance);
    builder.Smoother().SetFittingIterations(this->FittingIterations);
    builder.Smoother().SetFinalFitting(this->FinalFitting);
    builder.SetProgressCallback([this](double progress) {
      this->UpdateProgress(0.1 + 0.7 * progress);
      return !this->GetAbortExecute();
    });
    polycube::HexMeshBuilderResult built;
    const bool builtOk = builder.Build(tets, polycubePoints, quantized, surface, labels, built);
    if (built.aborted || this->GetAbortExecute())
    {
      return fail("hex extraction aborted");
    }
    if (!builtOk)
    {
      return fail("hex extraction failed: " + built.message);
    }
    polycube::HexMesh& hexes = built.extraction.mesh;
    this->UpdateProgress(0.8);

    // Output: hexahedra in VTK node order.
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(hexes.NumberOfPoints());
    vtkNew<vtkDoubleArray> grid;
    grid->SetName("PolycubeGridCoordinates");
    grid->SetNumberOfComponents(3);
    grid->SetNumberOfTuples(hexes.NumberOfPoints());
    for (int i = 0; i < hexes.NumberOfPoints(); ++i)
    {
      const Eigen::Vector3d& p = hexes.points[i];
      points->SetPoint(i, p.x(), p.y(), p.z());
      for (int d = 0; d < 3; ++d)
      {
        grid->SetTypedComponent(i, d, hexes.polycubePoints[i][d]);
      }
    }
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(hexes.NumberOfHexes(), 8 * hexes.NumberOfHexes());
    for (const polycube::Hex& h : hexes.hexes)
    {
      vtkIdType ids[8];
      std::copy(h.begin(), h.end(), ids);
      cells->InsertNextCell(8, ids);
    }
    vtkNew<vtkUnstructuredGrid> mesh;
    mesh->SetPoints(points);
    mesh->SetCells(VTK_HEXAHEDRON, cells);
    mesh->GetPointData()->AddArray(grid);

    vtkNew<vtkMeshQuality> quality;
    quality->SetInputData(mesh);
    quality->SetHexQualityMeasureToScaledJacobian();
    quality->SaveCellQualityOn();
    quality->Update();
    output->ShallowCopy(quality->GetOutput());
    vtkDataArray* sj = output->GetCellData()->GetArray("Quality");
    if (!sj)
    {
      return fail("vtkMeshQuality produced no Quality array");
    }
    sj->SetName("ScaledJacobian");
    output->GetCellData()->SetActiveScalars("ScaledJacobian");
    output->GetFieldData()->Initialize();

    double minimum = VTK_DOUBLE_MAX, maximum = -VTK_DOUBLE_MAX, sum = 0;
    int inverted = 0;
    for (vtkIdType c = 0; c < sj->GetNumberOfTuples(); ++c)
    {
      const double q = sj->GetTuple1(c);
      // Verdict returns 1e30 for a hex with a collapsed edge: invalid, not perfect.
      const double value = (q > 1.0 + 1e-9 || !std::isfinite(q)) ? -1.0 : q;
      inverted += value <= 0;
      minimum = std::min(minimum, value);
      maximum = std::max(maximum, value);
      sum += value;
    }
    const polycube::HexSurfaceDistanceResult distance = polycube::ComputeHexSurfaceDistance(hexes, surface);
    // Where the boundary leaves the surface, per hex (threshold it in ParaView to see every spot,
    // not only the worst).
    vtkNew<vtkDoubleArray> deviation;
    deviation->SetName("SurfaceDeviation");
    deviation->SetNumberOfTuples(hexes.NumberOfHexes());
    for (int h = 0; h < hexes.NumberOfHexes(); ++h)
    {
      deviation->SetValue(h, h < static_cast<int>(distance.hexDeviation.size()) ? distance.hexDeviation[h] : 0.0);
    }
    output->GetCellData()->AddArray(deviation);
    vtkFieldData* fields = output->GetFieldData();
    using A = vtkPolycubeSurfaceAdapter;
    A::SetField(fields, "NumberOfHexes", hexes.NumberOfHexes());
    A::SetField(fields, "MinScaledJacobian", minimum);
    A::SetField(fields, "MeanScaledJacobian", hexes.NumberOfHexes() ? sum / hexes.NumberOfHexes() : 0.0);
    A::SetField(fields, "MaxScaledJacobian", maximum);
    A::SetField(fields, "InvertedHexes", inverted);
    A::SetField(fields, "HausdorffDistance", distance.hausdorff);
    A::SetField(fields, "RelativeHausdorffDistance", distance.relativeHausdorff);
    A::SetField(fields, "HausdorffUncertainty", distance.certifiedTolerance);
    A::SetField(fields, "RelativeHausdorffUncertainty", distance.relativeCertifiedTolerance);
    A::SetField(fields, "HausdorffCertified", distance.certified ? 1 : 0);
    vtkNew<vtkDoubleArray> where;
    where->SetName("HausdorffPoint");
    where->SetNumberOfComponents(3);
    where->InsertNextTuple(distance.hausdorffPoint.data());
    fields->AddArray(where);
    A::SetField(fields, "HexScale", quantized.scale);
    vtkNew<vtkIntArray> extents;
    extents->SetName("GridExtents");
    for (int e : quantized.Extents())
    {
      extents->InsertNextValue(e);
    }
    fields->AddArray(extents);
    A::SetField(fields, "Padded", built.padded ? 1 : 0);
    A::SetField(fields, "PaddingHexes", built.extraction.paddingHexes);
    // What the smoothing did (0 when it is off), to see where the hex stage's time went.
    A::SetField(fields, "SmoothingSweeps", built.smoothing.sweeps);
    A::SetField(fields, "FittingSweeps", built.smoothing.fittingSweeps);
    A::SetField(fields, "FittedMoves", built.smoothing.fittedMoves);
    A::SetField(fields, "FinalFittedMoves", built.smoothing.finalFittedMoves);
    A::SetField(fields, "OptimizationSweeps", built.smoothing.optimizationSweeps);
    A::SetField(fields, "OptimizedMoves", built.smoothing.optimizedMoves);
    A::SetField(fields, "InversionRepairSweeps", built.smoothing.inversionRepairSweeps);
    A::SetField(fields, "ExtractionSeconds", built.seconds);
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("hex extraction failed: ") + e.what());
  }
}

void vtkPolycubeHexExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetHexCount: " << this->TargetHexCount << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "TargetHexSize: " << this->TargetHexSize << "\n";
  os << indent << "KeepExtents: " << (this->KeepExtents ? "On" : "Off") << "\n";
  static const char* const paddingModes[] = { "Off", "On", "Automatic" };
  os << indent << "PaddingMode: " << paddingModes[this->PaddingMode] << "\n";
  os << indent << "PaddingThickness: " << this->PaddingThickness << "\n";
  os << indent << "Smoothing: " << (this->Smoothing ? "On" : "Off") << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "OptimizationIterations: " << this->OptimizationIterations << "\n";
  os << indent << "InversionRepairIterations: " << this->InversionRepairIterations << "\n";
  os << indent << "OptimizationThreshold: " << this->OptimizationThreshold << "\n";
  os << indent << "FittingTolerance: " << this->FittingTolerance << "\n";
  os << indent << "FittingIterations: " << this->FittingIterations << "\n";
  os << indent << "FinalFitting: " << (this->FinalFitting ? "on" : "off") << "\n";
}
