#include "vtkPolycubeHexExtraction.h"

#include "PolycubeArrayNames.h"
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
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPolycubeHexExtraction);

using A = vtkPolycubeSurfaceAdapter;

namespace
{
// Reads the tets, their polycube coordinates and the labeled boundary written by
// vtkPolycubeDeformation (see PolycubeArrayNames.h). Returns an empty string or the reason the
// input is unusable.
std::string ReadInput(vtkUnstructuredGrid* input, polycube::HexStageInput& stage)
{
  namespace names = polycube::names;
  if (!input || input->GetNumberOfCells() == 0)
  {
    return "empty input: expected the tetrahedra of Polycube Deformation";
  }
  vtkDataArray* coordinates = input->GetPointData()->GetArray(names::PolycubeCoordinates);
  if (!coordinates || coordinates->GetNumberOfComponents() != 3)
  {
    return "no 3-component point array 'PolycubeCoordinates': connect the output of Polycube Deformation";
  }
  vtkDataArray* triangles =
    vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray(names::BoundaryTriangles));
  vtkDataArray* boundaryLabels =
    vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray(names::BoundaryLabels));
  if (!triangles || triangles->GetNumberOfComponents() != 3 || !boundaryLabels ||
    boundaryLabels->GetNumberOfTuples() != triangles->GetNumberOfTuples())
  {
    return "no field arrays 'BoundaryTriangles' and 'BoundaryLabels': connect the output of Polycube Deformation";
  }
  polycube::TetMesh& tets = stage.tets;
  const vtkIdType np = input->GetNumberOfPoints();
  tets.points.resize(np);
  stage.polycubePoints.resize(np);
  int nonFinite = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3], q[3];
    input->GetPoint(i, p);
    coordinates->GetTuple(i, q);
    tets.points[i] = Eigen::Vector3d(p[0], p[1], p[2]);
    stage.polycubePoints[i] = Eigen::Vector3d(q[0], q[1], q[2]);
    nonFinite += !(tets.points[i].allFinite() && stage.polycubePoints[i].allFinite());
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
  const int nt = static_cast<int>(triangles->GetNumberOfTuples());
  std::vector<polycube::Triangle> tris(nt);
  stage.labels.resize(nt);
  int maxIndex = -1, badLabels = 0;
  for (int t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      tris[t][k] = static_cast<int>(triangles->GetComponent(t, k));
      maxIndex = std::max(maxIndex, tris[t][k]);
    }
    stage.labels[t] = static_cast<int>(boundaryLabels->GetTuple1(t));
    badLabels += stage.labels[t] < 0 || stage.labels[t] > 5;
  }
  if (maxIndex >= np || badLabels > 0)
  {
    return "corrupt boundary arrays (" + std::to_string(badLabels) + " labels outside 0..5)";
  }
  std::vector<polycube::Vec3> surfacePoints(tets.points.begin(), tets.points.begin() + (maxIndex + 1));
  stage.surface.SetGeometry(std::move(surfacePoints), std::move(tris));
  stage.surface.BuildAdjacency();
  tets.numberOfSurfacePoints = maxIndex + 1;
  return std::string();
}

// The hexes in VTK node order with their integer grid coordinates.
vtkSmartPointer<vtkUnstructuredGrid> HexesToGrid(const polycube::HexMesh& hexes)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(hexes.NumberOfPoints());
  vtkNew<vtkDoubleArray> grid;
  grid->SetName(polycube::names::PolycubeGridCoordinates);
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
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->SetPoints(points);
  mesh->SetCells(VTK_HEXAHEDRON, cells);
  mesh->GetPointData()->AddArray(grid);
  return mesh;
}

// The stage's figures as field data, and the per-hex surface deviation.
void AddStageArrays(const polycube::HexStageResult& stage, vtkUnstructuredGrid* output)
{
  namespace names = polycube::names;
  using A = vtkPolycubeSurfaceAdapter;
  const polycube::HexMesh& hexes = stage.built.extraction.mesh;
  const polycube::HexSurfaceDistanceResult& distance = stage.distance;
  // Where the boundary leaves the surface, per hex (threshold it in ParaView to see every spot,
  // not only the worst).
  vtkNew<vtkDoubleArray> deviation;
  deviation->SetName(names::SurfaceDeviation);
  deviation->SetNumberOfTuples(hexes.NumberOfHexes());
  for (int h = 0; h < hexes.NumberOfHexes(); ++h)
  {
    deviation->SetValue(h, h < static_cast<int>(distance.hexDeviation.size()) ? distance.hexDeviation[h] : 0.0);
  }
  output->GetCellData()->AddArray(deviation);
  vtkFieldData* fields = output->GetFieldData();
  A::SetField(fields, names::HausdorffDistance, distance.hausdorff);
  A::SetField(fields, names::RelativeHausdorffDistance, distance.relativeHausdorff);
  A::SetField(fields, names::HausdorffUncertainty, distance.certifiedTolerance);
  A::SetField(fields, names::RelativeHausdorffUncertainty, distance.relativeCertifiedTolerance);
  A::SetField(fields, names::HausdorffCertified, distance.certified ? 1 : 0);
  vtkNew<vtkDoubleArray> where;
  where->SetName(names::HausdorffPoint);
  where->SetNumberOfComponents(3);
  where->InsertNextTuple(distance.hausdorffPoint.data());
  fields->AddArray(where);
  A::SetField(fields, names::HexScale, stage.quantized.scale);
  vtkNew<vtkIntArray> extents;
  extents->SetName(names::GridExtents);
  for (int e : stage.quantized.Extents())
  {
    extents->InsertNextValue(e);
  }
  fields->AddArray(extents);
  const polycube::HexMeshBuilderResult& built = stage.built;
  A::SetField(fields, names::Padded, built.padded ? 1 : 0);
  A::SetField(fields, names::PaddingHexes, built.extraction.paddingHexes);
  // What the smoothing did (0 when it is off), to see where the hex stage's time went.
  A::SetField(fields, names::SmoothingSweeps, built.smoothing.sweeps);
  A::SetField(fields, names::FittingSweeps, built.smoothing.fittingSweeps);
  A::SetField(fields, names::FittedMoves, built.smoothing.fittedMoves);
  A::SetField(fields, names::FinalFittedMoves, built.smoothing.finalFittedMoves);
  A::SetField(fields, names::OptimizationSweeps, built.smoothing.optimizationSweeps);
  A::SetField(fields, names::OptimizedMoves, built.smoothing.optimizedMoves);
  A::SetField(fields, names::InversionRepairSweeps, built.smoothing.inversionRepairSweeps);
  A::SetField(fields, names::ExtractionSeconds, built.seconds);
}
} // namespace

int vtkPolycubeHexExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace names = polycube::names;
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    output->Initialize();
    return 0;
  };
  try
  {
    polycube::HexStageInput stageInput;
    const std::string problem = ReadInput(input, stageInput);
    if (!problem.empty())
    {
      return fail(problem);
    }
    const polycube::HexStageResult stage = polycube::RunHexStage(stageInput, this->Options, [this](double progress) {
      this->UpdateProgress(0.8 * progress);
      return !this->GetAbortExecute();
    });
    for (const std::string& warning : stage.warnings)
    {
      vtkWarningMacro(<< warning);
    }
    if (stage.aborted || this->GetAbortExecute())
    {
      return fail("hex extraction aborted");
    }
    if (!stage.ok)
    {
      return fail(stage.message);
    }
    const polycube::HexMesh& hexes = stage.built.extraction.mesh;
    this->UpdateProgress(0.8);

    // The scaled Jacobian the product reports is Verdict's.
    vtkNew<vtkMeshQuality> quality;
    quality->SetInputData(HexesToGrid(hexes));
    quality->SetHexQualityMeasureToScaledJacobian();
    quality->SaveCellQualityOn();
    quality->Update();
    output->ShallowCopy(quality->GetOutput());
    vtkDataArray* sj = output->GetCellData()->GetArray("Quality");
    if (!sj)
    {
      return fail("vtkMeshQuality produced no Quality array");
    }
    sj->SetName(names::ScaledJacobian);
    output->GetCellData()->SetActiveScalars(names::ScaledJacobian);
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
    vtkFieldData* fields = output->GetFieldData();
    using A = vtkPolycubeSurfaceAdapter;
    A::SetField(fields, names::NumberOfHexes, hexes.NumberOfHexes());
    A::SetField(fields, names::MinScaledJacobian, minimum);
    A::SetField(fields, names::MeanScaledJacobian, hexes.NumberOfHexes() ? sum / hexes.NumberOfHexes() : 0.0);
    A::SetField(fields, names::MaxScaledJacobian, maximum);
    A::SetField(fields, names::InvertedHexes, inverted);
    AddStageArrays(stage, output);
    // The verdict on the reported (Verdict) figures.
    const polycube::QualityVerdict verdict = polycube::EvaluateQualityGates(this->Options, inverted, stage.distance);
    A::SetField(fields, names::QualityGatesPassed, verdict.passed ? 1 : 0);
    vtkNew<vtkStringArray> failures;
    failures->SetName(names::QualityGateFailures);
    std::string summary;
    for (const std::string& failure : verdict.failures)
    {
      failures->InsertNextValue(failure);
      summary += (summary.empty() ? "" : "; ") + failure;
    }
    fields->AddArray(failures);
    if (!verdict.passed)
    {
      vtkWarningMacro(<< "the hex mesh fails its quality gates: " << summary);
    }
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::exception& e)
  {
    return fail(std::string("hex extraction failed: ") + e.what());
  }
}

void vtkPolycubeHexExtraction::SetTargetHexCount(int value)
{
  A::SetOption(this, this->Options.targetHexCount, A::Clamp<int>(value, 1, 100000000));
}

void vtkPolycubeHexExtraction::SetScale(double value)
{
  A::SetOption(this, this->Options.scale, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeHexExtraction::SetTargetHexSize(double value)
{
  A::SetOption(this, this->Options.targetHexSize, A::Clamp<double>(value, 0.0, VTK_DOUBLE_MAX));
}

void vtkPolycubeHexExtraction::SetPaddingThickness(double value)
{
  A::SetOption(this, this->Options.paddingThickness, A::Clamp<double>(value, 0.05, 0.45));
}

void vtkPolycubeHexExtraction::SetSmoothingIterations(int value)
{
  A::SetOption(this, this->Options.smoothingIterations, A::Clamp<int>(value, 0, 1000));
}

void vtkPolycubeHexExtraction::SetOptimizationIterations(int value)
{
  A::SetOption(this, this->Options.optimizationIterations, A::Clamp<int>(value, 0, 10000));
}

void vtkPolycubeHexExtraction::SetInversionRepairIterations(int value)
{
  A::SetOption(this, this->Options.inversionRepairIterations, A::Clamp<int>(value, 0, 10000));
}

void vtkPolycubeHexExtraction::SetOptimizationThreshold(double value)
{
  A::SetOption(this, this->Options.optimizationThreshold, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeHexExtraction::SetFittingTolerance(double value)
{
  A::SetOption(this, this->Options.fittingTolerance, A::Clamp<double>(value, 0.0, 1.0));
}

void vtkPolycubeHexExtraction::SetFittingIterations(int value)
{
  A::SetOption(this, this->Options.fittingIterations, A::Clamp<int>(value, 0, 1000));
}

void vtkPolycubeHexExtraction::SetKeepExtents(bool value)
{
  A::SetOption(this, this->Options.keepExtents, value);
}

void vtkPolycubeHexExtraction::SetSmoothing(bool value)
{
  A::SetOption(this, this->Options.smoothing, value);
}

void vtkPolycubeHexExtraction::SetFinalFitting(bool value)
{
  A::SetOption(this, this->Options.finalFitting, value);
}

int vtkPolycubeHexExtraction::GetTargetHexCount()
{
  return this->Options.targetHexCount;
}

double vtkPolycubeHexExtraction::GetScale()
{
  return this->Options.scale;
}

double vtkPolycubeHexExtraction::GetTargetHexSize()
{
  return this->Options.targetHexSize;
}

bool vtkPolycubeHexExtraction::GetKeepExtents()
{
  return this->Options.keepExtents;
}

double vtkPolycubeHexExtraction::GetPaddingThickness()
{
  return this->Options.paddingThickness;
}

bool vtkPolycubeHexExtraction::GetSmoothing()
{
  return this->Options.smoothing;
}

int vtkPolycubeHexExtraction::GetSmoothingIterations()
{
  return this->Options.smoothingIterations;
}

int vtkPolycubeHexExtraction::GetOptimizationIterations()
{
  return this->Options.optimizationIterations;
}

int vtkPolycubeHexExtraction::GetInversionRepairIterations()
{
  return this->Options.inversionRepairIterations;
}

double vtkPolycubeHexExtraction::GetOptimizationThreshold()
{
  return this->Options.optimizationThreshold;
}

double vtkPolycubeHexExtraction::GetFittingTolerance()
{
  return this->Options.fittingTolerance;
}

int vtkPolycubeHexExtraction::GetFittingIterations()
{
  return this->Options.fittingIterations;
}

bool vtkPolycubeHexExtraction::GetFinalFitting()
{
  return this->Options.finalFitting;
}

void vtkPolycubeHexExtraction::SetMaximumInvertedHexes(int value)
{
  A::SetOption(this, this->Options.maximumInvertedHexes, A::Clamp(value, 0, VTK_INT_MAX));
}

int vtkPolycubeHexExtraction::GetMaximumInvertedHexes()
{
  return this->Options.maximumInvertedHexes;
}

void vtkPolycubeHexExtraction::SetMaximumRelativeHausdorff(double value)
{
  A::SetOption(this, this->Options.maximumRelativeHausdorff, A::Clamp(value, 0.0, VTK_DOUBLE_MAX));
}

double vtkPolycubeHexExtraction::GetMaximumRelativeHausdorff()
{
  return this->Options.maximumRelativeHausdorff;
}

void vtkPolycubeHexExtraction::SetPaddingMode(int mode)
{
  A::SetOption(this, this->Options.paddingMode, static_cast<polycube::PaddingMode>(A::Clamp(mode, 0, 2)));
}

int vtkPolycubeHexExtraction::GetPaddingMode()
{
  return static_cast<int>(this->Options.paddingMode);
}

void vtkPolycubeHexExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetHexCount: " << this->GetTargetHexCount() << "\n";
  os << indent << "Scale: " << this->GetScale() << "\n";
  os << indent << "TargetHexSize: " << this->GetTargetHexSize() << "\n";
  os << indent << "KeepExtents: " << (this->GetKeepExtents() ? "On" : "Off") << "\n";
  static const char* const paddingModes[] = { "Off", "On", "Automatic" };
  os << indent << "PaddingMode: " << paddingModes[this->GetPaddingMode()] << "\n";
  os << indent << "PaddingThickness: " << this->GetPaddingThickness() << "\n";
  os << indent << "Smoothing: " << (this->GetSmoothing() ? "On" : "Off") << "\n";
  os << indent << "SmoothingIterations: " << this->GetSmoothingIterations() << "\n";
  os << indent << "OptimizationIterations: " << this->GetOptimizationIterations() << "\n";
  os << indent << "InversionRepairIterations: " << this->GetInversionRepairIterations() << "\n";
  os << indent << "OptimizationThreshold: " << this->GetOptimizationThreshold() << "\n";
  os << indent << "FittingTolerance: " << this->GetFittingTolerance() << "\n";
  os << indent << "FittingIterations: " << this->GetFittingIterations() << "\n";
  os << indent << "FinalFitting: " << (this->GetFinalFitting() ? "on" : "off") << "\n";
  os << indent << "MaximumInvertedHexes: " << this->GetMaximumInvertedHexes() << "\n";
  os << indent << "MaximumRelativeHausdorff: " << this->GetMaximumRelativeHausdorff() << "\n";
}
