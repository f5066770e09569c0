#include "PolycubeStageOutputs.h"

#include "Charts.h"
#include "PolycubeArrayNames.h"
#include "vtkPolycubeSurfaceAdapter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace polycube_vtk
{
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

// One operator's record as the components of OptimizerOperators and of the run table's columns:
// children, kept, validity drops, best validity drops.
std::array<double, 4> OperatorCounts(const polycube::LabelOptimizer::OperatorRecord& r)
{
  return { static_cast<double>(r.children), static_cast<double>(r.survived), static_cast<double>(r.validityDrops),
    static_cast<double>(r.bestValidityDrops) };
}
} // namespace

bool ReadSurfaceMesh(
  vtkPolyData* input, polycube::TriangleMesh& mesh, polycube::ValidationReport& report, std::string& error)
{
  return A::PrepareSurface(input, mesh, report, error);
}

void WriteLabeling(vtkPolyData* input, const polycube::TriangleMesh& mesh, bool reoriented, int genus,
  const polycube::LabelingOptions& options, const polycube::LabelingResult& labeling, vtkPolyData* output)
{
  A::CopySurface(input, mesh, reoriented, output);
  output->GetCellData()->AddArray(A::MakeIntArray(names::PolycubeLabel, labeling.labels));
  output->GetCellData()->SetActiveScalars(names::PolycubeLabel);
  vtkFieldData* fields = output->GetFieldData();
  A::SetField(fields, names::LabelingDataEnergy, labeling.dataEnergy);
  A::SetField(fields, names::LabelingSmoothnessEnergy, labeling.smoothnessEnergy);
  A::SetField(fields, names::LabelingEnergy, labeling.TotalEnergy());
  A::SetField(fields, names::LabelingSweeps, labeling.sweeps);
  A::SetField(fields, names::NumberOfCharts, polycube::ComputeCharts(mesh, labeling.labels).NumberOfCharts());
  A::SetField(fields, names::Genus, genus);
  A::SetField(fields, names::LabelingFidelity, options.fidelity);
  A::SetField(fields, names::LabelingCompactness, options.compactness);
}

void WriteClassification(vtkPolyData* input, const polycube::TriangleMesh& mesh, bool reoriented,
  const polycube::ValidityReport& report, vtkPolyData* surface, vtkPolyData* loopsOutput, vtkPolyData* cornersOutput)
{
  // The surface with charts and corners.
  A::CopySurface(input, mesh, reoriented, surface);
  A::AddValidityArrays(report, surface);
  surface->GetCellData()->SetActiveScalars(names::ChartId);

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
  loopData->AddArray(A::MakeIntArray(names::ChartId, chart));
  loopData->AddArray(A::MakeIntArray(names::PolycubeLabel, label));
  loopData->AddArray(A::MakeIntArray(names::LoopDelta, delta));
  loopData->AddArray(A::MakeIntArray(names::T1, t1));
  loopData->AddArray(A::MakeIntArray(names::T2, t2));
  loopData->AddArray(A::MakeIntArray(names::T3, t3));
  loopData->AddArray(A::MakeIntArray(names::T4, t4));
  loopData->AddArray(A::MakeIntArray(names::LoopResidual, residual));
  loopData->SetActiveScalars(names::LoopResidual);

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
  cornersOutput->GetPointData()->AddArray(A::MakeIntArray(names::CornerType, cornerType));
  cornersOutput->GetPointData()->AddArray(
    A::MakeIntArray(names::CornerConnectivity, cornerConnectivity));
  cornersOutput->GetPointData()->SetActiveScalars(names::CornerType);
}

void WriteOptimization(vtkPolyData* input, const char* inputLabelArray, const polycube::TriangleMesh& mesh,
  bool reoriented, const polycube::LabelOptimizer::Result& result, const polycube::ValidityReport& report,
  vtkPolyData* output, vtkTable* table)
{
  A::CopySurface(input, mesh, reoriented, output);
  output->GetCellData()->RemoveArray(inputLabelArray);
  output->GetCellData()->AddArray(A::MakeIntArray(names::PolycubeLabel, result.labels));
  A::AddValidityArrays(report, output);
  output->GetCellData()->SetActiveScalars(names::PolycubeLabel);
  vtkFieldData* fields = output->GetFieldData();
  A::SetField(fields, names::OptimizerFitness, result.fitness.total);
  A::SetField(fields, names::OptimizerDistortion, result.fitness.distortion);
  A::SetField(fields, names::OptimizerStartDistortion, result.startDistortion);
  A::SetField(fields, names::OptimizerFidelity, result.fitness.fidelity);
  A::SetField(fields, names::OptimizerCompactness, result.fitness.compactness);
  A::SetField(fields, names::OptimizerGenerations, result.generations);
  A::SetField(fields, names::OptimizerRestarts, result.restarts);
  A::SetField(fields, names::OptimizerEvaluations, static_cast<double>(result.evaluations));
  A::SetField(fields, names::OptimizerChangedTriangles, result.changedTriangles);
  A::SetField(fields, names::OptimizerTurningBoundaries, result.turningBoundariesAfter);
  A::SetField(fields, names::OptimizerRepairedTriangles, result.repairedTriangles);
  A::SetField(fields, names::OptimizerFacingAwayRepairs, result.facingAwayClustersRepaired);
  A::SetField(fields, names::OptimizerOverlapSteps, result.chartOverlapRepair.steps);
  const double gap = polycube::LabelOptimizer::Options().chartOverlapGapFraction * mesh.BoundingBoxDiagonal();
  A::SetField(fields, names::OptimizerOverlappingCharts,
    static_cast<int>(polycube::FindChartOverlaps(mesh, result.labels, gap).size()));
  A::SetField(fields, names::OptimizerSeconds, result.seconds);
  A::SetField(fields, names::OptimizerValid, static_cast<int>(result.valid));
  A::SetField(fields, names::OptimizerProxyTriangles, result.proxyTriangles);
  A::SetField(fields, names::OptimizerProxyGenerations, result.proxyGenerations);
  // What each kind of variation did (LabelOptimizer::OperatorRecord).
  auto operators = vtkSmartPointer<vtkDoubleArray>::New();
  operators->SetName(names::OptimizerOperators);
  operators->SetNumberOfComponents(4);
  const char* components[] = { "Children", "Kept", "ValidityDrops", "BestValidityDrops" };
  for (int c = 0; c < 4; ++c)
  {
    operators->SetComponentName(c, components[c]);
  }
  auto operatorNames = vtkSmartPointer<vtkStringArray>::New();
  operatorNames->SetName(names::OptimizerOperatorNames);
  for (size_t op = 0; op < result.operators.size(); ++op)
  {
    operators->InsertNextTuple(OperatorCounts(result.operators[op]).data());
    operatorNames->InsertNextValue(
      polycube::LabelOptimizer::OperatorName(static_cast<polycube::LabelOptimizer::Operator>(op)));
  }
  fields->RemoveArray(names::OptimizerOperators);
  fields->RemoveArray(names::OptimizerOperatorNames);
  fields->AddArray(operators);
  fields->AddArray(operatorNames);

  // The run table, one row per generation.
  table->Initialize();
  const char* names[] = { names::Generation, names::BestFitness, names::ValidityEnergy, names::Distortion, names::Fidelity, names::Compactness,
    names::Charts, names::Seconds };
  std::vector<vtkSmartPointer<vtkDoubleArray>> columns;
  for (const char* name : names)
  {
    auto column = vtkSmartPointer<vtkDoubleArray>::New();
    column->SetName(name);
    column->SetNumberOfTuples(static_cast<vtkIdType>(result.history.size()));
    columns.push_back(column);
    table->AddColumn(column);
  }
  // Then, per kind of variation, what this generation's children did: "Children: crossover",
  // "Kept: crossover", ... (the components of OptimizerOperators, per generation).
  const size_t fixedColumns = columns.size();
  for (size_t op = 0; op < result.operators.size(); ++op)
  {
    const std::string name = polycube::LabelOptimizer::OperatorName(static_cast<polycube::LabelOptimizer::Operator>(op));
    for (const char* component : components)
    {
      auto column = vtkSmartPointer<vtkDoubleArray>::New();
      column->SetName((std::string(component) + ": " + name).c_str());
      column->SetNumberOfTuples(static_cast<vtkIdType>(result.history.size()));
      column->Fill(0.0);
      columns.push_back(column);
      table->AddColumn(column);
    }
  }
  for (size_t i = 0; i < result.history.size(); ++i)
  {
    const auto& record = result.history[i];
    const double values[] = { static_cast<double>(record.generation), record.best.total,
      static_cast<double>(record.best.validityEnergy), record.best.distortion, record.best.fidelity,
      record.best.compactness, static_cast<double>(record.best.charts), record.seconds };
    for (size_t c = 0; c < fixedColumns; ++c)
    {
      columns[c]->SetValue(static_cast<vtkIdType>(i), values[c]);
    }
    for (size_t op = 0; op < record.operators.size() && op < result.operators.size(); ++op)
    {
      const std::array<double, 4> counts = OperatorCounts(record.operators[op]);
      for (size_t c = 0; c < counts.size(); ++c)
      {
        columns[fixedColumns + 4 * op + c]->SetValue(static_cast<vtkIdType>(i), counts[c]);
      }
    }
  }
}

void WriteRemeshing(const polycube::TriangleMesh& remeshed, const polycube::RemeshResult& result, vtkPolyData* output)
{
  A::MeshToPolyData(remeshed, output);
  vtkFieldData* fields = output->GetFieldData();
  A::SetField(fields, names::RemeshTargetEdgeLength, result.targetEdgeLength);
  A::SetField(fields, names::RemeshMinimumAngle, result.minAngleDegrees);
  A::SetField(fields, names::RemeshFeatureEdges, result.featureEdges);
  A::SetField(fields, names::RemeshCornerVertices, result.cornerVertices);
  A::SetField(fields, names::RemeshMaximumDistance, result.maxDistanceToInput);
}

void WriteDeformation(const polycube::DeformationResult& stage, vtkUnstructuredGrid* tets, vtkPolyData* polycubeSurface)
{
  WriteTets(stage, tets);
  WritePolycubeSurface(stage, polycubeSurface);
}

// Reads the tets, their polycube coordinates and the labeled boundary written by
// vtkPolycubeDeformation (see PolycubeArrayNames.h). Returns an empty string or the reason the
// input is unusable.
std::string ReadHexStageInput(vtkUnstructuredGrid* input, polycube::HexStageInput& stage)
{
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
namespace
{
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
  const polycube::HexMeshBuilderResult& built = stage.built;
  vtkNew<vtkIntArray> extents;
  extents->SetName(names::GridExtents);
  const std::array<int, 3> quantizedExtents = stage.quantized.Extents();
  for (int d = 0; d < 3; ++d)
  {
    extents->InsertNextValue(quantizedExtents[d] - built.extraction.layers.collapsedPerAxis[d]);
  }
  fields->AddArray(extents);
  A::SetField(fields, names::CollapsedLayers, built.extraction.layers.collapsed);
  A::SetField(fields, names::Padded, built.padded ? 1 : 0);
  A::SetField(fields, names::PaddingHexes, built.extraction.paddingHexes);
  A::SetField(fields, names::PaddedSelectively, built.paddedSelectively ? 1 : 0);
  A::SetField(fields, names::PaddingThickness, built.paddingThickness);
  vtkNew<vtkIntArray> paddedCharts;
  paddedCharts->SetName(names::PaddedCharts);
  paddedCharts->InsertNextValue(
    built.paddedSelectively ? built.selection.selectedCharts : (built.padded ? built.selection.charts : 0));
  paddedCharts->InsertNextValue(built.selection.charts);
  fields->AddArray(paddedCharts);
  // What the smoothing did (0 when it is off), to see where the hex stage's time went.
  A::SetField(fields, names::SmoothingSweeps, built.smoothing.sweeps);
  A::SetField(fields, names::FittingSweeps, built.smoothing.fittingSweeps);
  A::SetField(fields, names::FittedMoves, built.smoothing.fittedMoves);
  A::SetField(fields, names::FinalFittedMoves, built.smoothing.finalFittedMoves);
  A::SetField(fields, names::OptimizationSweeps, built.smoothing.optimizationSweeps);
  A::SetField(fields, names::OptimizedMoves, built.smoothing.optimizedMoves);
  A::SetField(fields, names::InversionRepairSweeps, built.smoothing.inversionRepairSweeps);
  A::SetField(fields, names::CornerPassMoves, built.smoothing.cornerPassMoves);
  A::SetField(fields, names::MovedCorners, built.smoothing.movedCorners);
  A::SetField(fields, names::ExtractionSeconds, built.seconds);
}
} // namespace

void WriteAxisFrame(const polycube::AxisFrameResult& frame, vtkFieldData* fields)
{
  vtkNew<vtkDoubleArray> axes;
  axes->SetName(names::PolycubeAxes);
  axes->SetNumberOfComponents(9);
  double rows[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rows[3 * i + j] = frame.rotation(i, j);
  axes->InsertNextTuple(rows);
  fields->AddArray(axes);
  A::SetField(fields, names::AxesTurnedDegrees, frame.turned ? frame.angleDegrees : 0.0);
}

bool WriteHexes(const polycube::HexStageResult& stage, const polycube::HexStageOptions& options,
  vtkUnstructuredGrid* output, polycube::QualityVerdict& verdict)
{
  const polycube::HexMesh& hexes = stage.built.extraction.mesh;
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
    return false;
  }
  sj->SetName(names::ScaledJacobian);
  // Verdict's edge ratio (longest over shortest edge): what the scaled Jacobian, which
  // normalises every edge, does not see.
  vtkNew<vtkMeshQuality> edgeRatio;
  edgeRatio->SetInputData(output);
  edgeRatio->SetHexQualityMeasureToEdgeRatio();
  edgeRatio->SaveCellQualityOn();
  edgeRatio->Update();
  vtkDataArray* ratios = edgeRatio->GetOutput()->GetCellData()->GetArray("Quality");
  if (!ratios)
  {
    return false;
  }
  ratios->SetName(names::EdgeRatio);
  output->GetCellData()->AddArray(ratios);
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
  A::SetField(fields, names::NumberOfHexes, hexes.NumberOfHexes());
  A::SetField(fields, names::MinScaledJacobian, minimum);
  A::SetField(fields, names::MeanScaledJacobian, hexes.NumberOfHexes() ? sum / hexes.NumberOfHexes() : 0.0);
  A::SetField(fields, names::MaxScaledJacobian, maximum);
  A::SetField(fields, names::InvertedHexes, inverted);
  double maximumRatio = 0.0;
  int needles = 0;
  for (vtkIdType c = 0; c < ratios->GetNumberOfTuples(); ++c)
  {
    const double r = ratios->GetTuple1(c);
    const double value = std::isfinite(r) ? r : VTK_DOUBLE_MAX; // a collapsed edge
    maximumRatio = std::max(maximumRatio, value);
    needles += value > polycube::names::NeedleEdgeRatio;
  }
  A::SetField(fields, names::MaxEdgeRatio, maximumRatio);
  A::SetField(fields, names::NeedleHexes, needles);
  AddStageArrays(stage, output);
  // The verdict on the reported (Verdict) figures.
  verdict = polycube::EvaluateQualityGates(options, inverted, stage.hausdorffBound, stage.hausdorffBoundIsMeasured);
  A::SetField(fields, names::QualityGatesPassed, verdict.passed ? 1 : 0);
  vtkNew<vtkStringArray> failures;
  failures->SetName(names::QualityGateFailures);
  for (const std::string& failure : verdict.failures)
  {
    failures->InsertNextValue(failure);
  }
  fields->AddArray(failures);
  return true;
}

} // namespace polycube_vtk
