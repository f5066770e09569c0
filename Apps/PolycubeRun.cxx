#include "PolycubeRun.h"

#include "PipelineSearch.h"
#include "PolycubeArrayNames.h"
#include "PolycubeCommandLine.h"
#include "PolycubeStageOptions.h"
#include "PolycubeStageOutputs.h"
#include "vtkPolycubeDeformation.h"
#include "vtkPolycubeHexExtraction.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeLabelOptimizer.h"
#include "vtkPolycubeSurfaceRemeshing.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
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

// One `polycube run`: the core's searching pipeline (PipelineSearch) on the input, every stage
// reported as it starts and ends, the best attempt's outputs written as the stage filters write
// them (PolycubeStageOutputs), and report.json holding what each stage produced, every attempt,
// or where and why the run stopped.
class RunCommand
{
public:
  RunCommand(const Arguments& args, const std::string& outdir)
    : args(args)
    , outdir(outdir)
    , name(std::filesystem::path(args.positional[0]).stem().string())
  {
  }

  /// The options from the arguments; false (after a message) on a bad value.
  bool Configure();
  /// 0 when the mesh passes the quality gates, 3 when it is written but fails one, 1 on errors.
  int Execute();

private:
  std::string Path(const std::string& file) const
  {
    return (std::filesystem::path(this->outdir) / (this->name + "_" + file)).string();
  }
  void WatchProgress(polycube::PipelineSearch& search);
  void WriteOutputs(vtkPolyData* input, const polycube::PipelineResult& run, const polycube::AxisFrameResult& frame);
  void WriteReport(const polycube::SearchResult& search) const;
  std::string StageSection(const polycube::PipelineResult& run) const;
  std::string AttemptSection(const polycube::SearchResult& search) const;

  const Arguments& args;
  const std::string outdir;
  const std::string name;
  polycube::PipelineOptions options;
  polycube::SearchOptions searchOptions;
  // The written outputs, for the report.
  vtkNew<vtkPolyData> labeled, optimized, classified, loops, corners, polycubeSurface;
  vtkNew<vtkTable> runTable;
  vtkNew<vtkUnstructuredGrid> tets, hexes;
  std::string sections;
  polycube::ValidationReport inputChecks;
};

bool RunCommand::Configure()
{
  // The stage filters hold the options the stage commands take; their core options are the run's.
  vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  vtkNew<vtkPolycubeLabelOptimizer> optimizer;
  vtkNew<vtkPolycubeDeformation> deformation;
  vtkNew<vtkPolycubeHexExtraction> extraction;
  bool ok = ConfigureLabeling(this->args, labeling) && ConfigureOptimizer(this->args, optimizer) &&
    ConfigureDeformation(this->args, deformation) && ConfigureExtraction(this->args, extraction);
  if (this->args.Has("--edge-length"))
  {
    remeshing->SetTargetEdgeLength(this->args.GetNumber("--edge-length", 0.0, ok));
  }
  this->options.remesh = this->args.Has("--remesh");
  this->options.remeshing = remeshing->GetCoreOptions();
  this->options.labeling = labeling->GetCoreOptions();
  this->options.optimization = optimizer->GetCoreOptions();
  this->options.deformation = deformation->GetCoreOptions();
  this->options.hex = extraction->GetCoreOptions();
  if (this->args.Has("--time-budget"))
  {
    this->searchOptions.timeBudgetSeconds = this->args.GetNumber("--time-budget", 0.0, ok);
  }
  if (this->args.Has("--attempts"))
  {
    this->searchOptions.maximumAttempts = static_cast<int>(this->args.GetNumber("--attempts", 1, ok));
  }
  if (this->args.Has("--no-retries"))
  {
    this->searchOptions.maximumAttempts = 1;
  }
  const std::string axes = this->args.Get("--axes", "auto");
  if (axes == "auto" || axes == "given")
  {
    this->searchOptions.axisFrame = axes == "auto";
  }
  else
  {
    std::cerr << "polycube: error: --axes must be auto or given, not '" << axes << "'\n";
    ok = false;
  }
  return ok;
}

// Prints each attempt, each stage as it starts and ends, and the progress of long stages
// (a tenth at a time, at most every two seconds), flushed.
void RunCommand::WatchProgress(polycube::PipelineSearch& search)
{
  auto stageStart = std::make_shared<std::chrono::steady_clock::time_point>();
  auto lastPrint = std::make_shared<std::chrono::steady_clock::time_point>();
  auto lastTenth = std::make_shared<int>(0);
  search.SetAttemptCallback([](const polycube::SearchAttempt& attempt, bool finished) {
    if (!finished)
    {
      std::cout << "attempt " << attempt.index << " (" << attempt.change << ")" << std::endl;
    }
    else
    {
      std::cout << "attempt " << attempt.index << ": "
                << (attempt.passed ? "passes the quality gates"
                                   : (attempt.meshed ? "mesh misses a quality gate: " : "failed in " +
                                         attempt.failedStage + ": ") + attempt.message)
                << " (" << attempt.seconds << " s)" << std::endl;
    }
  });
  search.SetStageCallback([=](const polycube::PipelineStageRecord& stage, bool finished) {
    if (!finished)
    {
      *stageStart = *lastPrint = std::chrono::steady_clock::now();
      *lastTenth = 0;
      std::cout << "  " << stage.name << ": started" << std::endl;
      return;
    }
    std::cout << "  " << stage.name << ": " << (stage.ok ? "ok" : "FAILED") << " (" << stage.seconds << " s)"
              << std::endl;
  });
  search.SetProgressCallback([=](int, const std::string& stage, double progress) {
    const int tenth = static_cast<int>(progress * 10.0 + 1e-9);
    const auto now = std::chrono::steady_clock::now();
    if (tenth > *lastTenth && tenth < 10 && now - *lastPrint >= std::chrono::seconds(2))
    {
      *lastTenth = tenth;
      *lastPrint = now;
      std::cout << "  " << stage << ": " << 10 * tenth << "% ("
                << std::chrono::duration<double>(now - *stageStart).count() << " s)" << std::endl;
    }
    return true;
  });
}

void RunCommand::WriteOutputs(
  vtkPolyData* input, const polycube::PipelineResult& run, const polycube::AxisFrameResult& frame)
{
  using polycube::PipelineStageRecord;
  auto reached = [&](const char* stage) {
    for (const PipelineStageRecord& record : run.stages)
    {
      if (record.name == stage)
      {
        return record.ok;
      }
    }
    return false;
  };
  // The labeled surface takes input's cells, turned around where the input's checks turned them.
  const polycube::ValidationReport& checks = reached("remesh") ? run.surfaceValidation : this->inputChecks;
  const bool reoriented = checks.flippedInward || checks.reorientedConsistently;
  vtkSmartPointer<vtkPolyData> labelingInput = input;
  if (reached("remesh"))
  {
    labelingInput = vtkSmartPointer<vtkPolyData>::New();
    polycube_vtk::WriteRemeshing(run.surface, run.remeshing, labelingInput);
    WriteData(labelingInput, this->Path("remeshed.vtp"));
  }
  if (!reached("label"))
  {
    return;
  }
  polycube_vtk::WriteLabeling(labelingInput, run.surface, reoriented, checks.genus, run.options.labeling, run.labeling, this->labeled);
  WriteData(this->labeled, this->Path("labeled.vtp"));
  if (!reached("optimize"))
  {
    return;
  }
  // Each stage's surface is the one before it, already oriented (so not reoriented again).
  polycube_vtk::WriteOptimization(this->labeled, names::PolycubeLabel, run.surface, false, run.optimization,
    run.validity, this->optimized, this->runTable);
  polycube_vtk::WriteAxisFrame(frame, this->optimized->GetFieldData());
  WriteData(this->optimized, this->Path("optimized.vtp"));
  WriteTable(this->runTable, this->Path("optimizer_run.csv"));
  polycube_vtk::WriteClassification(
    this->optimized, run.surface, false, run.validity, this->classified, this->loops, this->corners);
  WriteData(this->loops, this->Path("loops.vtp"));
  WriteData(this->corners, this->Path("corners.vtp"));
  if (!reached("deform"))
  {
    return;
  }
  polycube_vtk::WriteDeformation(run.deformation, this->tets, this->polycubeSurface);
  WriteData(this->tets, this->Path("tets.vtu"));
  WriteData(this->polycubeSurface, this->Path("polycube.vtp"));
  if (!reached("extract"))
  {
    return;
  }
  polycube::QualityVerdict verdict;
  polycube_vtk::WriteHexes(run.hexes, this->options.hex, this->hexes, verdict);
  polycube_vtk::WriteAxisFrame(frame, this->hexes->GetFieldData());
  WriteData(this->hexes, this->Path("hexes.vtu"));
}

// The I-GA's operator records as a JSON list (empty when the optimiser did not run).
std::string OperatorsJson(vtkDataObject* optimized)
{
  vtkFieldData* fields = optimized->GetFieldData();
  vtkDataArray* records = fields->GetArray(names::OptimizerOperators);
  vtkStringArray* operatorNames = vtkStringArray::SafeDownCast(fields->GetAbstractArray(names::OptimizerOperatorNames));
  std::ostringstream out;
  out << "[";
  if (records && operatorNames && records->GetNumberOfComponents() == 4)
  {
    for (vtkIdType i = 0; i < records->GetNumberOfTuples() && i < operatorNames->GetNumberOfValues(); ++i)
    {
      out << (i ? ", " : "") << "{\"operator\": \"" << operatorNames->GetValue(i) << "\""
          << ", \"children\": " << records->GetComponent(i, 0) << ", \"kept\": " << records->GetComponent(i, 1)
          << ", \"validity_drops\": " << records->GetComponent(i, 2)
          << ", \"best_validity_drops\": " << records->GetComponent(i, 3) << "}";
    }
  }
  out << "]";
  return out.str();
}

std::string RunCommand::StageSection(const polycube::PipelineResult& run) const
{
  std::ostringstream out;
  auto field = [](vtkDataObject* data, const char* name) { return JsonNumber(FieldValue(data, name)); };
  auto flag = [](vtkDataObject* data, const char* name) { return FieldValue(data, name) > 0 ? "true" : "false"; };
  if (this->classified->GetNumberOfCells() > 0)
  {
    vtkPolyData* c = this->classified;
    vtkPolyData* o = this->optimized;
    out << ",\n  \"labeling\": {\"charts\": " << field(c, names::NumberOfCharts)
        << ", \"corners\": " << field(c, names::NumberOfCorners) << ", \"nV3\": " << field(c, names::nV3)
        << ", \"nV5\": " << field(c, names::nV5) << ", \"nV6\": " << field(c, names::nV6)
        << ", \"nV6_3_connected\": " << field(c, names::nV6Connectivity3)
        << ", \"nV6_4_connected\": " << field(c, names::nV6Connectivity4)
        << ", \"nV6_6_connected\": " << field(c, names::nV6Connectivity6)
        << ", \"validity_energy\": " << field(c, names::ValidityEnergy)
        << ", \"enhanced_valid\": " << flag(c, names::EnhancedValid)
        << ", \"traditional_valid\": " << flag(c, names::TraditionalValid)
        << ", \"optimizer_generations\": " << field(o, names::OptimizerGenerations)
        << ", \"optimizer_restarts\": " << field(o, names::OptimizerRestarts)
        << ", \"changed_triangles\": " << field(o, names::OptimizerChangedTriangles)
        << ", \"proxy_triangles\": " << field(o, names::OptimizerProxyTriangles)
        << ", \"proxy_generations\": " << field(o, names::OptimizerProxyGenerations)
        << ", \"proxy_valid\": "
        << (run.optimization.proxyTriangles > 0 ? (run.optimization.proxyValid ? "true" : "false") : "null")
        << ", \"fidelity\": " << field(o, names::OptimizerFidelity)
        << ", \"start_distortion\": " << field(o, names::OptimizerStartDistortion)
        << ", \"distortion\": " << field(o, names::OptimizerDistortion)
        << ", \"optimizer_seconds\": " << field(o, names::OptimizerSeconds)
        << ", \"overlap_steps\": " << field(o, names::OptimizerOverlapSteps)
        << ", \"overlapping_charts\": " << field(o, names::OptimizerOverlappingCharts)
        << ", \"operators\": " << OperatorsJson(o) << "}";
  }
  if (this->tets->GetNumberOfCells() > 0)
  {
    vtkUnstructuredGrid* t = this->tets;
    out << ",\n  \"map\": {\"tets\": " << t->GetNumberOfCells() << ", \"valid\": " << flag(t, names::MapValid)
        << ", \"on_proxy\": " << (run.mapOnProxy ? "true" : "false")
        << ", \"inverted_tets\": " << field(t, names::InvertedTets)
        << ", \"planarity_error\": " << field(t, names::PlanarityError)
        << ", \"mean_stretch\": " << field(t, names::MeanStretch)
        << ", \"max_stretch\": " << field(t, names::MaxStretch) << "}";
  }
  if (this->hexes->GetNumberOfCells() > 0)
  {
    vtkUnstructuredGrid* h = this->hexes;
    out << ",\n  \"hexes\": {\"count\": " << field(h, names::NumberOfHexes)
        << ", \"min_scaled_jacobian\": " << field(h, names::MinScaledJacobian)
        << ", \"mean_scaled_jacobian\": " << field(h, names::MeanScaledJacobian)
        << ", \"inverted\": " << field(h, names::InvertedHexes)
        << ", \"degenerate\": " << run.quality.degenerate
        << ", \"max_edge_ratio\": " << field(h, names::MaxEdgeRatio)
        << ", \"needle_hexes\": " << field(h, names::NeedleHexes)
        << ", \"relative_hausdorff\": " << field(h, names::RelativeHausdorffDistance)
        << ", \"relative_hausdorff_uncertainty\": " << field(h, names::RelativeHausdorffUncertainty)
        << ", \"hausdorff_certified\": " << flag(h, names::HausdorffCertified)
        << ", \"scale\": " << field(h, names::HexScale) << ", \"padded\": " << flag(h, names::Padded)
        << ", \"padded_selectively\": " << flag(h, names::PaddedSelectively)
        << ", \"padding_hexes\": " << field(h, names::PaddingHexes)
        << ", \"padding_thickness\": " << field(h, names::PaddingThickness)
        << ", \"collapsed_layers\": " << field(h, names::CollapsedLayers) << "}";
    out << ",\n  \"quality_gates\": {\"passed\": " << flag(h, names::QualityGatesPassed)
        << ", \"max_inverted_hexes\": " << this->options.hex.maximumInvertedHexes
        << ", \"max_relative_hausdorff\": " << JsonNumber(this->options.hex.maximumRelativeHausdorff)
        << ", \"failures\": [";
    for (size_t i = 0; i < run.verdict.failures.size(); ++i)
    {
      out << (i ? ", " : "") << JsonString(run.verdict.failures[i]);
    }
    out << "]}";
  }
  return out.str();
}

// The frame the search meshed in (AxisFrame): whether it turned the model, and the axes.
std::string AxesSection(const polycube::AxisFrameResult& frame)
{
  std::ostringstream out;
  out << ",\n  \"axes\": {\"turned\": " << (frame.turned ? "true" : "false")
      << ", \"angle_degrees\": " << JsonNumber(frame.angleDegrees)
      << ", \"given_l1_normals\": " << JsonNumber(frame.givenEnergy)
      << ", \"best_l1_normals\": " << JsonNumber(frame.bestEnergy) << ", \"polycube_axes\": [";
  for (int i = 0; i < 3; ++i)
  {
    out << (i ? ", " : "") << "[" << JsonNumber(frame.rotation(i, 0)) << ", " << JsonNumber(frame.rotation(i, 1))
        << ", " << JsonNumber(frame.rotation(i, 2)) << "]";
  }
  out << "]}";
  return out.str();
}

std::string RunCommand::AttemptSection(const polycube::SearchResult& search) const
{
  std::ostringstream out;
  out << ",\n  \"search\": {\"best_attempt\": " << search.bestAttempt
      << ", \"budget_seconds\": " << JsonNumber(search.budgetSeconds) << ", \"seconds\": " << JsonNumber(search.seconds)
      << ", \"stop_reason\": " << JsonString(search.stopReason) << ", \"attempts\": [";
  for (size_t i = 0; i < search.attempts.size(); ++i)
  {
    const polycube::SearchAttempt& a = search.attempts[i];
    out << (i ? ",\n" : "\n") << "    {\"attempt\": " << a.index << ", \"change\": " << JsonString(a.change)
        << ", \"meshed\": " << (a.meshed ? "true" : "false") << ", \"passed\": " << (a.passed ? "true" : "false")
        << ", \"seconds\": " << JsonNumber(a.seconds);
    if (a.meshed)
    {
      out << ", \"hexes\": " << a.hexes << ", \"inverted\": " << a.invertedHexes
          << ", \"min_scaled_jacobian\": " << JsonNumber(a.minimumScaledJacobian)
          << ", \"relative_hausdorff\": " << JsonNumber(a.relativeHausdorff);
    }
    else
    {
      out << ", \"failed_stage\": " << JsonString(a.failedStage);
    }
    out << ", \"message\": " << JsonString(a.message) << "}";
  }
  out << "\n  ]}";
  return out.str();
}

void RunCommand::WriteReport(const polycube::SearchResult& search) const
{
  const polycube::PipelineResult& run = search.best;
  std::ofstream report(this->Path("report.json"));
  report << "{\n  \"input\": " << JsonString(this->args.positional[0]) << ",\n  \"ok\": " << (run.ok ? "true" : "false");
  if (!run.ok)
  {
    report << ",\n  \"failed_stage\": " << JsonString(run.failedStage) << ",\n  \"message\": " << JsonString(run.message);
  }
  // The whole run, every attempt; "stages" are the kept attempt's.
  report << ",\n  \"total_seconds\": " << search.seconds << ",\n  \"stages\": [\n";
  for (size_t i = 0; i < run.stages.size(); ++i)
  {
    const polycube::PipelineStageRecord& stage = run.stages[i];
    if (stage.name == "input")
    {
      continue; // the input checks are part of the labeling stage as the filters run them
    }
    report << (i > 1 ? ",\n" : "") << "    {\"stage\": " << JsonString(stage.name) << ", \"seconds\": " << stage.seconds
           << ", \"ok\": " << (stage.ok ? "true" : "false") << "}";
  }
  report << "\n  ]" << AxesSection(search.frame) << this->StageSection(run) << this->AttemptSection(search) << "\n}\n";
}

int RunCommand::Execute()
{
  vtkSmartPointer<vtkPolyData> input = ReadSurface(this->args.positional[0]);
  if (!input)
  {
    return 1;
  }
  std::cout << "polycube run " << this->args.positional[0] << " (" << input->GetNumberOfCells() << " cells) -> "
            << this->outdir << std::endl;
  // Checked as the filters check it (the pipeline checks it again, finding it oriented).
  polycube::TriangleMesh mesh;
  std::string error;
  if (!polycube_vtk::ReadSurfaceMesh(input, mesh, this->inputChecks, error))
  {
    std::cerr << "polycube: error: " << error << "\n";
    std::ofstream(this->Path("report.json")) << "{\n  \"input\": " << JsonString(this->args.positional[0])
                                             << ",\n  \"ok\": false,\n  \"failed_stage\": \"input\",\n  \"message\": "
                                             << JsonString(error) << "\n}\n";
    return 1;
  }
  for (const std::string& warning : this->inputChecks.warnings)
  {
    std::cerr << "polycube: warning: " << warning << "\n";
  }
  polycube::PipelineSearch search(this->options, this->searchOptions);
  this->WatchProgress(search);
  const polycube::SearchResult result = search.Run(mesh);
  const polycube::PipelineResult& run = result.best;
  for (const std::string& warning : run.warnings)
  {
    std::cerr << "polycube: warning: " << warning << "\n";
  }
  if (result.frame.turned)
  {
    std::cout << "axes: the model lies " << result.frame.angleDegrees
              << " degrees from the frame a polycube fits best (mean L1 norm of the normals "
              << result.frame.givenEnergy << " against " << result.frame.bestEnergy
              << "): meshed in that frame, outputs in the input's; the labels name its axes (PolycubeAxes)"
              << std::endl;
  }
  this->WriteOutputs(input, run, result.frame);
  this->WriteReport(result);
  if (!run.ok)
  {
    std::cerr << "polycube: error: " << run.message << "\n";
    if (result.attempts.size() > 1)
    {
      std::cerr << "polycube: error: " << result.attempts.size() << " attempts, none made a mesh (report "
                << this->Path("report.json") << ")\n";
    }
    return 1;
  }
  auto value = [&](const char* field) { return FieldValue(this->hexes, field); };
  std::cout << "hexes " << value(names::NumberOfHexes) << ", scaled Jacobian min " << value(names::MinScaledJacobian)
            << " mean " << value(names::MeanScaledJacobian) << ", inverted " << value(names::InvertedHexes)
            << ", Hausdorff " << 100 * value(names::RelativeHausdorffDistance) << "% of the diagonal"
            << HausdorffUncertainty(this->hexes) << PaddingText(this->hexes) << "; attempt "
            << result.bestAttempt << " of " << result.attempts.size() << " (" << result.attempts[result.bestAttempt - 1].change
            << "); total " << result.seconds << " s; report " << this->Path("report.json") << "\n"
            << "the hex mesh " << QualityVerdictText(this->hexes) << std::endl;
  return PassesQualityGates(this->hexes) ? 0 : 3;
}

} // namespace

int RunPipelineCommand(int argc, char** argv)
{
  Arguments args;
  const std::vector<std::string> valueOptions = Concat({ { "-o", "--output", "--edge-length", "--time-budget",
    "--attempts", "--axes" }, LabelOptions, OptimizeOptions, DeformOptions, ExtractOptions });
  if (!Parse(argc, argv, 2, valueOptions, Concat({ { "--remesh", "--no-retries" }, ExtractFlags }), args))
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
