#include "PolycubeRun.h"

#include "PolycubeArrayNames.h"
#include "PolycubeCommandLine.h"
#include "PolycubeStageOptions.h"
#include "vtkPolycubeCornerClassifier.h"
#include "vtkPolycubeDeformation.h"
#include "vtkPolycubeHexExtraction.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeLabelOptimizer.h"
#include "vtkPolycubeSurfaceRemeshing.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace polycube_cli
{
namespace
{
namespace names = polycube::names;

// One `polycube run`: the stage filters chained, each stage timed and reported as it starts and
// ends, every output written, and report.json holding what each stage produced or where and
// why the run stopped.
class RunCommand
{
public:
  RunCommand(const Arguments& args, const std::string& outdir)
    : args(args)
    , outdir(outdir)
    , name(std::filesystem::path(args.positional[0]).stem().string())
  {
  }

  /// The filters set from the arguments; false (after a message) on a bad value.
  bool Configure();
  /// Runs the pipeline: 0 when the mesh passes the quality gates, 3 when it is written but
  /// fails one, 1 on errors.
  int Execute();

private:
  std::string Path(const std::string& file) const
  {
    return (std::filesystem::path(this->outdir) / (this->name + "_" + file)).string();
  }
  bool Stage(const char* stageName, vtkAlgorithm* algorithm);
  int Stop();
  void WriteReport() const;
  void AddLabelingSection();
  void AddMapSection();
  void AddHexSection();

  const Arguments& args;
  const std::string outdir;
  const std::string name;
  vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  vtkNew<vtkPolycubeLabelOptimizer> optimizer;
  vtkNew<vtkPolycubeCornerClassifier> classifier;
  vtkNew<vtkPolycubeDeformation> deformation;
  vtkNew<vtkPolycubeHexExtraction> extraction;

  std::ostringstream stages; // the report's stage records
  std::string sections;      // the report's sections after the stages
  double totalSeconds = 0;
  std::string failedStage;
  bool gatesPassed = false;
};

bool RunCommand::Configure()
{
  bool ok = ConfigureLabeling(this->args, this->labeling) && ConfigureOptimizer(this->args, this->optimizer) &&
    ConfigureDeformation(this->args, this->deformation) && ConfigureExtraction(this->args, this->extraction);
  if (this->args.Has("--edge-length"))
  {
    this->remeshing->SetTargetEdgeLength(this->args.GetNumber("--edge-length", 0.0, ok));
  }
  return ok;
}

bool RunCommand::Stage(const char* stageName, vtkAlgorithm* algorithm)
{
  std::cout << "  " << stageName << ": started" << std::endl;
  const auto start = std::chrono::steady_clock::now();
  const bool success = RunFilter(algorithm, 0, stageName);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->totalSeconds += seconds;
  this->stages << (this->stages.tellp() > 0 ? ",\n" : "") << "    {\"stage\": " << JsonString(stageName)
               << ", \"seconds\": " << seconds << ", \"ok\": " << (success ? "true" : "false") << "}";
  std::cout << "  " << stageName << ": " << (success ? "ok" : "FAILED") << " (" << seconds << " s)" << std::endl;
  if (!success)
  {
    this->failedStage = stageName;
  }
  return success;
}

int RunCommand::Stop()
{
  this->WriteReport();
  return 1;
}

void RunCommand::WriteReport() const
{
  std::ofstream report(this->Path("report.json"));
  report << "{\n  \"input\": " << JsonString(this->args.positional[0])
         << ",\n  \"ok\": " << (this->failedStage.empty() ? "true" : "false");
  if (!this->failedStage.empty())
  {
    report << ",\n  \"failed_stage\": " << JsonString(this->failedStage);
  }
  report << ",\n  \"total_seconds\": " << this->totalSeconds << ",\n  \"stages\": [\n"
         << this->stages.str() << "\n  ]" << this->sections << "\n}\n";
}

void RunCommand::AddLabelingSection()
{
  vtkPolyData* classified = this->classifier->GetOutput();
  vtkPolyData* optimized = this->optimizer->GetOutput();
  auto value = [&](const char* field) { return JsonNumber(FieldValue(classified, field)); };
  auto flag = [&](const char* field) { return FieldValue(classified, field) ? "true" : "false"; };
  std::ostringstream section;
  section << ",\n  \"labeling\": {\"charts\": " << value(names::NumberOfCharts)
          << ", \"corners\": " << value(names::NumberOfCorners) << ", \"nV3\": " << value(names::nV3)
          << ", \"nV5\": " << value(names::nV5) << ", \"nV6\": " << value(names::nV6)
          << ", \"validity_energy\": " << value(names::ValidityEnergy)
          << ", \"enhanced_valid\": " << flag(names::EnhancedValid)
          << ", \"traditional_valid\": " << flag(names::TraditionalValid)
          << ", \"optimizer_generations\": " << JsonNumber(FieldValue(optimized, names::OptimizerGenerations))
          << ", \"changed_triangles\": " << JsonNumber(FieldValue(optimized, names::OptimizerChangedTriangles))
          << ", \"fidelity\": " << JsonNumber(FieldValue(optimized, names::OptimizerFidelity)) << "}";
  this->sections += section.str();
}

void RunCommand::AddMapSection()
{
  vtkUnstructuredGrid* tets = this->deformation->GetOutput();
  std::ostringstream section;
  section << ",\n  \"map\": {\"tets\": " << tets->GetNumberOfCells()
          << ", \"valid\": " << (FieldValue(tets, names::MapValid) ? "true" : "false")
          << ", \"inverted_tets\": " << JsonNumber(FieldValue(tets, names::InvertedTets))
          << ", \"planarity_error\": " << JsonNumber(FieldValue(tets, names::PlanarityError))
          << ", \"mean_stretch\": " << JsonNumber(FieldValue(tets, names::MeanStretch))
          << ", \"max_stretch\": " << JsonNumber(FieldValue(tets, names::MaxStretch)) << "}";
  this->sections += section.str();
}

void RunCommand::AddHexSection()
{
  vtkUnstructuredGrid* hexes = this->extraction->GetOutput();
  auto value = [&](const char* field) { return JsonNumber(FieldValue(hexes, field)); };
  auto flag = [&](const char* field) { return FieldValue(hexes, field) > 0 ? "true" : "false"; };
  std::ostringstream section;
  section << ",\n  \"hexes\": {\"count\": " << value(names::NumberOfHexes)
          << ", \"min_scaled_jacobian\": " << value(names::MinScaledJacobian)
          << ", \"mean_scaled_jacobian\": " << value(names::MeanScaledJacobian)
          << ", \"inverted\": " << value(names::InvertedHexes)
          << ", \"relative_hausdorff\": " << value(names::RelativeHausdorffDistance)
          << ", \"relative_hausdorff_uncertainty\": " << value(names::RelativeHausdorffUncertainty)
          << ", \"hausdorff_certified\": " << flag(names::HausdorffCertified)
          << ", \"scale\": " << value(names::HexScale) << ", \"padded\": " << flag(names::Padded)
          << ", \"padding_hexes\": " << value(names::PaddingHexes) << "}";
  section << ",\n  \"quality_gates\": {\"passed\": " << flag(names::QualityGatesPassed)
          << ", \"max_inverted_hexes\": " << this->extraction->GetMaximumInvertedHexes()
          << ", \"max_relative_hausdorff\": " << JsonNumber(this->extraction->GetMaximumRelativeHausdorff())
          << ", \"failures\": [";
  if (auto* failures =
        vtkStringArray::SafeDownCast(hexes->GetFieldData()->GetAbstractArray(names::QualityGateFailures)))
  {
    for (vtkIdType i = 0; i < failures->GetNumberOfValues(); ++i)
    {
      section << (i ? ", " : "") << JsonString(failures->GetValue(i));
    }
  }
  section << "]}";
  this->sections += section.str();
}

int RunCommand::Execute()
{
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(this->args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  std::cout << "polycube run " << this->args.positional[0] << " (" << surface->GetNumberOfCells() << " cells) -> "
            << this->outdir << std::endl;
  if (this->args.Has("--remesh"))
  {
    this->remeshing->SetInputData(surface);
    if (!this->Stage("remesh", this->remeshing))
    {
      return this->Stop();
    }
    this->labeling->SetInputConnection(this->remeshing->GetOutputPort());
    WriteData(this->remeshing->GetOutput(), this->Path("remeshed.vtp"));
  }
  else
  {
    this->labeling->SetInputData(surface);
  }
  if (!this->Stage("label", this->labeling))
  {
    return this->Stop();
  }
  WriteData(this->labeling->GetOutput(), this->Path("labeled.vtp"));

  this->optimizer->SetInputConnection(this->labeling->GetOutputPort());
  if (!this->Stage("optimize", this->optimizer))
  {
    return this->Stop();
  }
  WriteData(this->optimizer->GetOutput(), this->Path("optimized.vtp"));
  WriteTable(this->optimizer->GetRunTableOutput(), this->Path("optimizer_run.csv"));

  this->classifier->SetInputConnection(this->optimizer->GetOutputPort());
  this->Stage("classify", this->classifier);
  WriteData(this->classifier->GetLoopsOutput(), this->Path("loops.vtp"));
  WriteData(this->classifier->GetCornersOutput(), this->Path("corners.vtp"));
  this->AddLabelingSection();

  this->deformation->SetInputConnection(this->optimizer->GetOutputPort());
  if (!this->Stage("deform", this->deformation))
  {
    return this->Stop();
  }
  WriteData(this->deformation->GetOutput(), this->Path("tets.vtu"));
  WriteData(this->deformation->GetPolycubeSurfaceOutput(), this->Path("polycube.vtp"));
  this->AddMapSection();

  this->extraction->SetInputConnection(this->deformation->GetOutputPort(0));
  if (!this->Stage("extract", this->extraction))
  {
    return this->Stop();
  }
  vtkUnstructuredGrid* hexes = this->extraction->GetOutput();
  WriteData(hexes, this->Path("hexes.vtu"));
  this->AddHexSection();
  this->WriteReport();
  auto value = [&](const char* field) { return FieldValue(hexes, field); };
  std::cout << "hexes " << value(names::NumberOfHexes) << ", scaled Jacobian min " << value(names::MinScaledJacobian)
            << " mean " << value(names::MeanScaledJacobian) << ", inverted " << value(names::InvertedHexes)
            << ", Hausdorff " << 100 * value(names::RelativeHausdorffDistance) << "% of the diagonal"
            << HausdorffUncertainty(hexes) << (value(names::Padded) > 0 ? ", padded" : "") << "; total "
            << this->totalSeconds << " s; report " << this->Path("report.json") << "\n"
            << "the hex mesh " << QualityVerdictText(hexes) << std::endl;
  return PassesQualityGates(hexes) ? 0 : 3;
}

} // namespace

int RunPipelineCommand(int argc, char** argv)
{
  Arguments args;
  const std::vector<std::string> valueOptions = Concat(
    { { "-o", "--output", "--edge-length" }, LabelOptions, OptimizeOptions, DeformOptions, ExtractOptions });
  if (!Parse(argc, argv, 2, valueOptions, Concat({ { "--remesh" }, ExtractFlags }), args))
  {
    return 2;
  }
  const std::string outdir = OutputPath(args);
  if (args.positional.size() != 1 || outdir.empty())
  {
    std::cerr << "polycube: error: run needs INPUT and -o OUTDIR\n";
    return 2;
  }
  RunCommand run(args, outdir);
  if (!run.Configure())
  {
    return 2;
  }
  std::error_code fsError;
  std::filesystem::create_directories(outdir, fsError);
  if (fsError)
  {
    std::cerr << "polycube: error: cannot create '" << outdir << "': " << fsError.message() << "\n";
    return 1;
  }
  return run.Execute();
}

} // namespace polycube_cli
