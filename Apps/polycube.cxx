// polycube: command-line front end of the Polycube filters.
//
//   polycube label INPUT -o OUTPUT.vtp [--method graphcut|closest] [--fidelity F] [--compactness C]
//   polycube optimize LABELED -o OUT.vtp [--seed N] [--generations T] [--mode enhanced|traditional]
//   polycube deform LABELED -o OUT.vtu [--edge-length-factor F] [--polycube SURFACE.vtp]
//   polycube extract TETS.vtu|TETS.vtk -o HEX.vtu [--hexes N] [--scale S] [--padding auto|on|off] [--no-smoothing]
//   polycube run INPUT -o OUTDIR [--remesh] [stage options]
//   polycube validate LABELED.vtp [--json] [--general-valence] [--labels NAME]
//   polycube remesh INPUT -o OUTPUT.vtp [--edge-length L] [--feature-angle DEG] [--iterations N]
//
// Errors are printed as "polycube: error: ..." and the tool exits with status 1 (2 for usage).
#include "PolycubeCommandLine.h"

#include "PolycubeArrayNames.h"

#include "vtkPolycubeCornerClassifier.h"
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
#include <vtkDelimitedTextWriter.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

using namespace polycube_cli;

namespace
{

// The usage text; every default in it is read from the core's options, where the defaults are
// written once (the filters and the plugin XML take theirs from the same structs).
std::string UsageText()
{
  const polycube::LabelingOptions labeling;
  const polycube::LabelOptimizer::Options optimizer;
  const polycube::DeformationOptions deformation;
  const polycube::HexStageOptions hexes;
  const polycube::RemeshOptions remesh;
  const char* padding[] = { "off", "on", "auto" };
  std::ostringstream u;
  u << "usage: polycube <command> [options]\n"
       "\n"
       "commands:\n"
       "  label INPUT -o OUTPUT.vtp   label every triangle with a polycube direction (PolycubeLabel)\n"
       "      --method graphcut|closest   graph cut (default) or closest-axis baseline\n"
       "      --fidelity F                data-term weight (default "
    << labeling.fidelity << ")\n"
       "      --compactness C             smoothness-term weight (default "
    << labeling.compactness << ")\n"
       "  optimize LABELED -o OUT.vtp   I-GA: make the labeling valid by the theorem (PolycubeLabel)\n"
       "      --seed N                    random seed (default "
    << optimizer.seed << ")\n"
       "      --generations T             generations at most (default "
    << optimizer.maximumGenerations << ")\n"
       "      --mode enhanced|traditional solvable space to search (default enhanced)\n"
       "      --threads K                 fitness threads (default: all cores; results do not depend on it)\n"
       "      --table RUN.csv             also write the run table (one row per generation)\n"
       "  deform LABELED -o OUT.vtu     tetrahedral polycube map (PolycubeCoordinates); valid labelings only\n"
       "      --edge-length-factor F      interior tet size / mean surface edge (default "
    << deformation.edgeLengthFactor << ")\n"
       "      --min-edge-fraction F       interior tet size at least F x bounding-box diagonal (default "
    << deformation.minimumEdgeFraction << ")\n"
       "      --polycube SURFACE.vtp      also write the polycube surface\n"
       "  extract TETS -o HEX.vtu       hexahedral mesh from a polycube map (ScaledJacobian); TETS: .vtu or .vtk\n"
       "      --hexes N                   approximate hex count (default "
    << hexes.targetHexCount << ")\n"
       "      --scale S                   hexes per model unit (overrides --hexes)\n"
       "      --padding auto|on|off       padding layer; auto keeps it when it is better (default "
    << padding[static_cast<int>(hexes.paddingMode)] << ")\n"
       "      --padding-thickness T       padding layer thickness in grid cells (default "
    << hexes.paddingThickness << ")\n"
       "      --no-smoothing              smoothing off\n"
       "      --smoothing-iterations K    smoothing sweeps (default "
    << hexes.smoothingIterations << ")\n"
       "      --optimization-iterations K worst-hex optimisation sweeps (default "
    << hexes.optimizationIterations << ")\n"
       "      --inversion-repair-iterations K\n"
       "                                  extra sweeps near hexes still inverted after them (default "
    << hexes.inversionRepairIterations << "; 0: off)\n"
       "      --optimization-threshold Q  optimise hexes whose scaled Jacobian is below Q (default "
    << hexes.optimizationThreshold << ")\n"
       "      --fitting-tolerance T       surface fidelity tolerance / diagonal (default "
    << hexes.fittingTolerance << "; 0: off)\n"
       "      --fitting-iterations K      surface fitting sweeps (default "
    << hexes.fittingIterations << ")\n"
       "      --no-final-fitting          no fitting pass after the worst-hex optimisation\n"
       "  run INPUT -o OUTDIR           the whole pipeline: label, optimise, classify, deform, extract;\n"
       "                                writes every stage's output and report.json\n"
       "      --remesh                    remesh the surface first (CAD exports with long thin triangles)\n"
       "      (and the options of the stages above)\n"
       "  validate LABELED.vtp         corners, loops and validity of a labeling (exit 0 valid, 3 invalid)\n"
       "      --json                      the report as JSON\n"
       "      --general-valence           V_k for k >= 7 and the general Gauss-Bonnet count\n"
       "      --labels NAME               label cell array (default PolycubeLabel)\n"
       "  remesh INPUT -o OUTPUT.vtp  feature-preserving isotropic remeshing (for CAD exports)\n"
       "      --edge-length L             target edge length (default: automatic)\n"
       "      --feature-angle DEG         sharp-feature threshold (default "
    << remesh.featureAngleDegrees << ")\n"
       "      --iterations N              remeshing rounds (default "
    << remesh.iterations << ")\n"
       "\n"
       "INPUT: .obj .stl .ply .vtp .vtk (a closed, manifold triangle surface)\n";
  return u.str();
}

int Fail(const std::string& message)
{
  std::cerr << "polycube: error: " << message << "\n";
  return 1;
}

double FieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
}

// " (certified to within U% of the diagonal)" when the Hausdorff distance's certification ran
// out of budget (an exact flat mesh on large triangles), else nothing: it reached its tolerance.
std::string HausdorffUncertainty(vtkDataObject* hexes)
{
  if (FieldValue(hexes, polycube::names::HausdorffCertified) > 0)
  {
    return "";
  }
  std::ostringstream text;
  text << " (certified to within " << 100 * FieldValue(hexes, polycube::names::RelativeHausdorffUncertainty) << "%)";
  return text.str();
}

bool ConfigureLabeling(const Arguments& args, vtkPolycubeInitialLabeling* labeling)
{
  bool ok = true;
  const std::string method = args.Get("--method", "graphcut");
  if (method == "graphcut")
  {
    labeling->SetMethodToGraphCut();
  }
  else if (method == "closest")
  {
    labeling->SetMethodToClosestAxis();
  }
  else
  {
    std::cerr << "polycube: error: --method must be graphcut or closest, not '" << method << "'\n";
    ok = false;
  }
  if (args.Has("--fidelity"))
  {
    labeling->SetFidelity(args.GetNumber("--fidelity", 0.0, ok));
  }
  if (args.Has("--compactness"))
  {
    labeling->SetCompactness(args.GetNumber("--compactness", 0.0, ok));
  }
  return ok;
}

int Label(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, { "-o", "--output", "--method", "--fidelity", "--compactness" }, {}, args))
  {
    return 2;
  }
  if (args.positional.size() != 1)
  {
    std::cerr << "polycube: error: label needs exactly one INPUT\n" << UsageText();
    return 2;
  }
  const std::string output = args.Get("-o", args.Get("--output"));
  if (output.empty())
  {
    std::cerr << "polycube: error: label needs -o OUTPUT\n";
    return 2;
  }
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  if (!ConfigureLabeling(args, labeling))
  {
    return 2;
  }
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  labeling->SetInputData(surface);
  if (!RunFilter(labeling, 0, "label"))
  {
    return 1;
  }
  vtkPolyData* labeled = labeling->GetOutput();
  if (!WriteData(labeled, output))
  {
    return 1;
  }
  std::cout << "labeled " << labeled->GetNumberOfCells() << " triangles: " << FieldValue(labeled, polycube::names::NumberOfCharts)
            << " charts, genus " << FieldValue(labeled, polycube::names::Genus) << ", energy " << FieldValue(labeled, polycube::names::LabelingEnergy)
            << " -> " << output << "\n";
  return 0;
}

// JSON has no NaN or infinity: write null for them.
std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string JsonString(const std::string& text)
{
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      out += ' ';
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

std::vector<std::string> Failures(vtkDataObject* data)
{
  std::vector<std::string> failures;
  if (auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(polycube::names::ValidityFailures)))
  {
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      failures.push_back(array->GetValue(i));
    }
  }
  return failures;
}

int Validate(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, { "--labels" }, { "--json", "--general-valence" }, args))
  {
    return 2;
  }
  if (args.positional.size() != 1)
  {
    std::cerr << "polycube: error: validate needs exactly one LABELED surface\n";
    return 2;
  }
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  vtkNew<vtkPolycubeCornerClassifier> classifier;
  classifier->SetInputData(surface);
  classifier->SetGeneralValence(args.Has("--general-valence"));
  classifier->SetLabelArrayName(args.Get("--labels", polycube::names::PolycubeLabel).c_str());
  if (!RunFilter(classifier))
  {
    return 1;
  }
  vtkPolyData* out = classifier->GetOutput();
  auto value = [out](const char* name) { return static_cast<long long>(FieldValue(out, name)); };
  const bool enhanced = value(polycube::names::EnhancedValid) != 0;
  const std::vector<std::string> failures = Failures(out);
  const char* numeric[] = { polycube::names::Genus, polycube::names::NumberOfCharts, polycube::names::NumberOfLoops, polycube::names::NumberOfCorners, polycube::names::nV3, polycube::names::nV5, polycube::names::nV6,
    polycube::names::nV6Connectivity3, polycube::names::nV6Connectivity4, polycube::names::nV6Connectivity6, polycube::names::nErrorVertices, polycube::names::nTurningPoints,
    polycube::names::ValidityEnergy, polycube::names::InvalidityScore };
  const char* flags[] = { polycube::names::Condition1, polycube::names::Condition2, polycube::names::Condition3, polycube::names::EnhancedValid, polycube::names::TraditionalValid };
  if (args.Has("--json"))
  {
    std::ostringstream json;
    json << "{\n  \"input\": " << JsonString(args.positional[0]) << ",\n  \"triangles\": " << out->GetNumberOfCells();
    for (const char* name : numeric)
    {
      json << ",\n  \"" << name << "\": " << value(name);
    }
    for (const char* name : flags)
    {
      json << ",\n  \"" << name << "\": " << (value(name) ? "true" : "false");
    }
    json << ",\n  \"ValidityFailures\": [";
    for (size_t i = 0; i < failures.size(); ++i)
    {
      json << (i ? ", " : "") << JsonString(failures[i]);
    }
    json << "]\n}\n";
    std::cout << json.str();
  }
  else
  {
    auto pass = [&](const char* name) { return value(name) ? "holds" : "FAILS"; };
    std::cout << args.positional[0] << ": " << out->GetNumberOfCells() << " triangles, genus " << value(polycube::names::Genus) << "\n"
              << "charts " << value(polycube::names::NumberOfCharts) << ", boundary loops " << value(polycube::names::NumberOfLoops) << ", corners "
              << value(polycube::names::NumberOfCorners) << ": V3 " << value(polycube::names::nV3) << ", V5 " << value(polycube::names::nV5) << ", V6 "
              << value(polycube::names::nV6) << " (3-connected " << value(polycube::names::nV6Connectivity3) << ", 4-connected "
              << value(polycube::names::nV6Connectivity4) << ", 6-connected " << value(polycube::names::nV6Connectivity6) << "), error vertices "
              << value(polycube::names::nErrorVertices) << ", turning points " << value(polycube::names::nTurningPoints) << "\n"
              << "validity theorem: " << (enhanced ? "VALID" : "INVALID") << " (condition 1 " << pass(polycube::names::Condition1)
              << ", condition 2 " << pass(polycube::names::Condition2) << ", condition 3 " << pass(polycube::names::Condition3)
              << "), validity energy " << value(polycube::names::ValidityEnergy) << "\n"
              << "traditional criterion: " << (value(polycube::names::TraditionalValid) ? "VALID" : "INVALID")
              << " (invalidity score " << value(polycube::names::InvalidityScore) << ")\n";
    for (const std::string& f : failures)
    {
      std::cout << "  - " << f << "\n";
    }
  }
  return enhanced ? 0 : 3;
}

int Remesh(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, { "-o", "--output", "--edge-length", "--feature-angle", "--iterations" }, {}, args))
  {
    return 2;
  }
  const std::string output = args.Get("-o", args.Get("--output"));
  if (args.positional.size() != 1 || output.empty())
  {
    std::cerr << "polycube: error: remesh needs INPUT and -o OUTPUT\n";
    return 2;
  }
  bool ok = true;
  vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
  if (args.Has("--edge-length"))
  {
    remeshing->SetTargetEdgeLength(args.GetNumber("--edge-length", 0.0, ok));
  }
  if (args.Has("--feature-angle"))
  {
    remeshing->SetFeatureAngle(args.GetNumber("--feature-angle", 0.0, ok));
  }
  if (args.Has("--iterations"))
  {
    remeshing->SetNumberOfIterations(static_cast<int>(args.GetNumber("--iterations", 0, ok)));
  }
  if (!ok)
  {
    return 2;
  }
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  remeshing->SetInputData(surface);
  if (!RunFilter(remeshing, 0, "remesh"))
  {
    return 1;
  }
  vtkPolyData* remeshed = remeshing->GetOutput();
  if (!WriteData(remeshed, output))
  {
    return 1;
  }
  std::cout << "remeshed " << surface->GetNumberOfCells() << " -> " << remeshed->GetNumberOfCells()
            << " triangles at edge length " << FieldValue(remeshed, polycube::names::RemeshTargetEdgeLength) << ", minimum angle "
            << FieldValue(remeshed, polycube::names::RemeshMinimumAngle) << " deg, " << FieldValue(remeshed, polycube::names::RemeshCornerVertices)
            << " corners -> " << output << "\n";
  return 0;
}


// Options shared by the stage commands and `run`.
const std::vector<std::string> OptimizeOptions = { "--seed", "--generations", "--mode", "--threads", "--table" };
const std::vector<std::string> DeformOptions = { "--edge-length-factor", "--min-edge-fraction", "--polycube" };
const std::vector<std::string> ExtractOptions = { "--hexes", "--scale", "--smoothing-iterations", "--optimization-iterations",
  "--padding", "--padding-thickness", "--fitting-tolerance", "--fitting-iterations",
  "--optimization-threshold", "--inversion-repair-iterations" };
const std::vector<std::string> ExtractFlags = { "--no-smoothing", "--no-final-fitting" };

std::vector<std::string> Concat(std::initializer_list<std::vector<std::string>> lists)
{
  std::vector<std::string> all;
  for (const auto& l : lists)
  {
    all.insert(all.end(), l.begin(), l.end());
  }
  return all;
}

bool ConfigureOptimizer(const Arguments& args, vtkPolycubeLabelOptimizer* optimizer)
{
  bool ok = true;
  if (args.Has("--seed"))
  {
    optimizer->SetSeed(static_cast<int>(args.GetNumber("--seed", 0, ok)));
  }
  if (args.Has("--generations"))
  {
    optimizer->SetMaximumGenerations(static_cast<int>(args.GetNumber("--generations", 0, ok)));
  }
  if (args.Has("--threads"))
  {
    optimizer->SetNumberOfThreads(static_cast<int>(args.GetNumber("--threads", 0, ok)));
  }
  const std::string mode = args.Get("--mode", "enhanced");
  if (mode == "enhanced")
  {
    optimizer->SetValidityMode(vtkPolycubeLabelOptimizer::ENHANCED);
  }
  else if (mode == "traditional")
  {
    optimizer->SetValidityMode(vtkPolycubeLabelOptimizer::TRADITIONAL);
  }
  else
  {
    std::cerr << "polycube: error: --mode must be enhanced or traditional, not '" << mode << "'\n";
    ok = false;
  }
  return ok;
}

bool ConfigureDeformation(const Arguments& args, vtkPolycubeDeformation* deformation)
{
  bool ok = true;
  if (args.Has("--edge-length-factor"))
  {
    deformation->SetEdgeLengthFactor(args.GetNumber("--edge-length-factor", 0.0, ok));
  }
  if (args.Has("--min-edge-fraction"))
  {
    deformation->SetMinimumEdgeFraction(args.GetNumber("--min-edge-fraction", 0.0, ok));
  }
  return ok;
}

bool ConfigureExtraction(const Arguments& args, vtkPolycubeHexExtraction* extraction)
{
  bool ok = true;
  auto number = [&](const char* option, auto set) {
    if (args.Has(option))
    {
      set(args.GetNumber(option, 0.0, ok));
    }
  };
  number("--hexes", [&](double v) { extraction->SetTargetHexCount(static_cast<int>(v)); });
  number("--scale", [&](double v) { extraction->SetScale(v); });
  number("--padding-thickness", [&](double v) { extraction->SetPaddingThickness(v); });
  number("--smoothing-iterations", [&](double v) { extraction->SetSmoothingIterations(static_cast<int>(v)); });
  number("--optimization-iterations", [&](double v) { extraction->SetOptimizationIterations(static_cast<int>(v)); });
  number(
    "--inversion-repair-iterations", [&](double v) { extraction->SetInversionRepairIterations(static_cast<int>(v)); });
  number("--optimization-threshold", [&](double v) { extraction->SetOptimizationThreshold(v); });
  number("--fitting-tolerance", [&](double v) { extraction->SetFittingTolerance(v); });
  number("--fitting-iterations", [&](double v) { extraction->SetFittingIterations(static_cast<int>(v)); });
  if (args.Has("--padding"))
  {
    const std::string padding = args.Get("--padding");
    if (padding == "auto" || padding == "on" || padding == "off")
    {
      extraction->SetPaddingMode(padding == "off" ? 0 : (padding == "on" ? 1 : 2));
    }
    else
    {
      std::cerr << "polycube: error: --padding must be auto, on or off, not '" << padding << "'\n";
      ok = false;
    }
  }
  if (args.Has("--no-smoothing"))
  {
    extraction->SetSmoothing(false);
  }
  if (args.Has("--no-final-fitting"))
  {
    extraction->SetFinalFitting(false);
  }
  return ok;
}

bool WriteTable(vtkTable* table, const std::string& path)
{
  vtkNew<vtkDelimitedTextWriter> writer;
  writer->SetInputData(table);
  writer->SetFileName(path.c_str());
  writer->SetFieldDelimiter(",");
  writer->SetUseStringDelimiter(false);
  if (!writer->Write())
  {
    std::cerr << "polycube: error: writing '" << path << "' failed\n";
    return false;
  }
  return true;
}

std::string OutputPath(const Arguments& args)
{
  return args.Get("-o", args.Get("--output"));
}

int Optimize(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, Concat({ { "-o", "--output" }, OptimizeOptions }), {}, args))
  {
    return 2;
  }
  const std::string output = OutputPath(args);
  if (args.positional.size() != 1 || output.empty())
  {
    std::cerr << "polycube: error: optimize needs LABELED and -o OUTPUT\n";
    return 2;
  }
  vtkNew<vtkPolycubeLabelOptimizer> optimizer;
  if (!ConfigureOptimizer(args, optimizer))
  {
    return 2;
  }
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  optimizer->SetInputData(surface);
  if (!RunFilter(optimizer, 0, "optimize"))
  {
    return 1;
  }
  vtkPolyData* result = optimizer->GetOutput();
  if (!WriteData(result, output) || (args.Has("--table") && !WriteTable(optimizer->GetRunTableOutput(), args.Get("--table"))))
  {
    return 1;
  }
  const bool valid = FieldValue(result, polycube::names::OptimizerValid) != 0;
  std::cout << "optimised in " << FieldValue(result, polycube::names::OptimizerGenerations) << " generations ("
            << FieldValue(result, polycube::names::OptimizerSeconds) << " s): " << (valid ? "valid" : "NOT valid") << ", validity energy "
            << FieldValue(result, polycube::names::ValidityEnergy) << ", " << FieldValue(result, polycube::names::NumberOfCharts) << " charts, "
            << FieldValue(result, polycube::names::OptimizerChangedTriangles) << " triangles changed -> " << output << "\n";
  return valid ? 0 : 3;
}

int Deform(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, Concat({ { "-o", "--output" }, DeformOptions }), {}, args))
  {
    return 2;
  }
  const std::string output = OutputPath(args);
  if (args.positional.size() != 1 || output.empty())
  {
    std::cerr << "polycube: error: deform needs LABELED and -o OUTPUT.vtu\n";
    return 2;
  }
  vtkNew<vtkPolycubeDeformation> deformation;
  if (!ConfigureDeformation(args, deformation))
  {
    return 2;
  }
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  deformation->SetInputData(surface);
  if (!RunFilter(deformation, 0, "deform"))
  {
    return 1;
  }
  vtkUnstructuredGrid* tets = deformation->GetOutput();
  if (!WriteData(tets, output) ||
    (args.Has("--polycube") && !WriteData(deformation->GetPolycubeSurfaceOutput(), args.Get("--polycube"))))
  {
    return 1;
  }
  std::cout << "mapped " << tets->GetNumberOfCells() << " tets: " << FieldValue(tets, polycube::names::InvertedTets)
            << " inverted, planarity error " << FieldValue(tets, polycube::names::PlanarityError) << ", mean stretch "
            << FieldValue(tets, polycube::names::MeanStretch) << " (" << FieldValue(tets, polycube::names::DeformationSeconds) << " s) -> " << output
            << "\n";
  return 0;
}

int Extract(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, Concat({ { "-o", "--output" }, ExtractOptions }), ExtractFlags, args))
  {
    return 2;
  }
  const std::string output = OutputPath(args);
  if (args.positional.size() != 1 || output.empty())
  {
    std::cerr << "polycube: error: extract needs TETS (.vtu or .vtk) and -o OUTPUT.vtu\n";
    return 2;
  }
  vtkNew<vtkPolycubeHexExtraction> extraction;
  if (!ConfigureExtraction(args, extraction))
  {
    return 2;
  }
  vtkSmartPointer<vtkUnstructuredGrid> tets = ReadVolume(args.positional[0]);
  if (!tets)
  {
    return 1;
  }
  extraction->SetInputData(tets);
  if (!RunFilter(extraction, 0, "extract"))
  {
    return 1;
  }
  vtkUnstructuredGrid* hexes = extraction->GetOutput();
  if (!WriteData(hexes, output))
  {
    return 1;
  }
  std::cout << "extracted " << FieldValue(hexes, polycube::names::NumberOfHexes) << " hexes: scaled Jacobian min "
            << FieldValue(hexes, polycube::names::MinScaledJacobian) << " mean " << FieldValue(hexes, polycube::names::MeanScaledJacobian) << ", "
            << FieldValue(hexes, polycube::names::InvertedHexes) << " inverted, Hausdorff "
            << 100 * FieldValue(hexes, polycube::names::RelativeHausdorffDistance) << "% of the diagonal" << HausdorffUncertainty(hexes)
            << (FieldValue(hexes, polycube::names::Padded) > 0 ? ", padded" : "") << " -> " << output << "\n";
  return 0;
}

// The whole pipeline with timings per stage; report.json records what each stage produced, or
// where and why the run stopped.
int Run(int argc, char** argv)
{
  Arguments args;
  const std::vector<std::string> valueOptions = Concat({ { "-o", "--output", "--method", "--fidelity",
    "--compactness", "--edge-length" }, OptimizeOptions, DeformOptions, ExtractOptions });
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
  vtkNew<vtkPolycubeSurfaceRemeshing> remeshing;
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  vtkNew<vtkPolycubeLabelOptimizer> optimizer;
  vtkNew<vtkPolycubeCornerClassifier> classifier;
  vtkNew<vtkPolycubeDeformation> deformation;
  vtkNew<vtkPolycubeHexExtraction> extraction;
  bool ok = ConfigureLabeling(args, labeling) && ConfigureOptimizer(args, optimizer) &&
    ConfigureDeformation(args, deformation) && ConfigureExtraction(args, extraction);
  if (args.Has("--edge-length"))
  {
    remeshing->SetTargetEdgeLength(args.GetNumber("--edge-length", 0.0, ok));
  }
  if (!ok)
  {
    return 2;
  }
  std::error_code fsError;
  std::filesystem::create_directories(outdir, fsError);
  if (fsError)
  {
    return Fail("cannot create '" + outdir + "': " + fsError.message());
  }
  const std::string name = std::filesystem::path(args.positional[0]).stem().string();
  auto path = [&](const std::string& file) { return (std::filesystem::path(outdir) / (name + "_" + file)).string(); };

  std::ostringstream stages;
  double totalSeconds = 0;
  std::string failedStage, failure;
  auto stage = [&](const char* stageName, vtkAlgorithm* algorithm, const std::string& summary) {
    std::cout << "  " << stageName << ": started" << std::endl;
    const auto start = std::chrono::steady_clock::now();
    const bool success = RunFilter(algorithm, 0, stageName);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    totalSeconds += seconds;
    stages << (stages.tellp() > 0 ? ",\n" : "") << "    {\"stage\": " << JsonString(stageName) << ", \"seconds\": " << seconds
           << ", \"ok\": " << (success ? "true" : "false") << summary << "}";
    std::cout << "  " << stageName << ": " << (success ? "ok" : "FAILED") << " (" << seconds << " s)" << std::endl;
    if (!success)
    {
      failedStage = stageName;
    }
    return success;
  };
  auto writeReport = [&](const std::string& extra) {
    std::ofstream report(path("report.json"));
    report << "{\n  \"input\": " << JsonString(args.positional[0]) << ",\n  \"ok\": " << (failedStage.empty() ? "true" : "false");
    if (!failedStage.empty())
    {
      report << ",\n  \"failed_stage\": " << JsonString(failedStage);
    }
    report << ",\n  \"total_seconds\": " << totalSeconds << ",\n  \"stages\": [\n" << stages.str() << "\n  ]" << extra << "\n}\n";
  };

  vtkSmartPointer<vtkPolyData> surface = ReadSurface(args.positional[0]);
  if (!surface)
  {
    return 1;
  }
  std::cout << "polycube run " << args.positional[0] << " (" << surface->GetNumberOfCells() << " cells) -> " << outdir << std::endl;
  vtkAlgorithm* last = nullptr;
  if (args.Has("--remesh"))
  {
    remeshing->SetInputData(surface);
    if (!stage("remesh", remeshing, ""))
    {
      writeReport("");
      return 1;
    }
    labeling->SetInputConnection(remeshing->GetOutputPort());
    WriteData(remeshing->GetOutput(), path("remeshed.vtp"));
  }
  else
  {
    labeling->SetInputData(surface);
  }
  if (!stage("label", labeling, ""))
  {
    writeReport("");
    return 1;
  }
  WriteData(labeling->GetOutput(), path("labeled.vtp"));
  last = labeling;

  optimizer->SetInputConnection(labeling->GetOutputPort());
  if (!stage("optimize", optimizer, ""))
  {
    writeReport("");
    return 1;
  }
  vtkPolyData* optimized = optimizer->GetOutput();
  WriteData(optimized, path("optimized.vtp"));
  WriteTable(optimizer->GetRunTableOutput(), path("optimizer_run.csv"));
  last = optimizer;

  classifier->SetInputConnection(optimizer->GetOutputPort());
  stage("classify", classifier, "");
  WriteData(classifier->GetLoopsOutput(), path("loops.vtp"));
  WriteData(classifier->GetCornersOutput(), path("corners.vtp"));
  vtkPolyData* classified = classifier->GetOutput();
  std::ostringstream labelingReport;
  labelingReport << ",\n  \"labeling\": {\"charts\": " << JsonNumber(FieldValue(classified, polycube::names::NumberOfCharts))
                 << ", \"corners\": " << JsonNumber(FieldValue(classified, polycube::names::NumberOfCorners)) << ", \"nV3\": " << JsonNumber(FieldValue(classified, polycube::names::nV3))
                 << ", \"nV5\": " << JsonNumber(FieldValue(classified, polycube::names::nV5)) << ", \"nV6\": " << JsonNumber(FieldValue(classified, polycube::names::nV6))
                 << ", \"validity_energy\": " << JsonNumber(FieldValue(classified, polycube::names::ValidityEnergy))
                 << ", \"enhanced_valid\": " << (FieldValue(classified, polycube::names::EnhancedValid) ? "true" : "false")
                 << ", \"traditional_valid\": " << (FieldValue(classified, polycube::names::TraditionalValid) ? "true" : "false")
                 << ", \"optimizer_generations\": " << JsonNumber(FieldValue(optimized, polycube::names::OptimizerGenerations))
                 << ", \"changed_triangles\": " << JsonNumber(FieldValue(optimized, polycube::names::OptimizerChangedTriangles))
                 << ", \"fidelity\": " << JsonNumber(FieldValue(optimized, polycube::names::OptimizerFidelity)) << "}";

  deformation->SetInputConnection(last->GetOutputPort());
  if (!stage("deform", deformation, ""))
  {
    writeReport(labelingReport.str());
    return 1;
  }
  vtkUnstructuredGrid* tets = deformation->GetOutput();
  WriteData(tets, path("tets.vtu"));
  WriteData(deformation->GetPolycubeSurfaceOutput(), path("polycube.vtp"));
  std::ostringstream mapReport;
  mapReport << ",\n  \"map\": {\"tets\": " << tets->GetNumberOfCells() << ", \"valid\": " << (FieldValue(tets, polycube::names::MapValid) ? "true" : "false") << ", \"inverted_tets\": "
            << JsonNumber(FieldValue(tets, polycube::names::InvertedTets)) << ", \"planarity_error\": " << JsonNumber(FieldValue(tets, polycube::names::PlanarityError))
            << ", \"mean_stretch\": " << JsonNumber(FieldValue(tets, polycube::names::MeanStretch)) << ", \"max_stretch\": " << JsonNumber(FieldValue(tets, polycube::names::MaxStretch)) << "}";

  extraction->SetInputConnection(deformation->GetOutputPort(0));
  if (!stage("extract", extraction, ""))
  {
    writeReport(labelingReport.str() + mapReport.str());
    return 1;
  }
  vtkUnstructuredGrid* hexes = extraction->GetOutput();
  WriteData(hexes, path("hexes.vtu"));
  std::ostringstream hexReport;
  hexReport << ",\n  \"hexes\": {\"count\": " << JsonNumber(FieldValue(hexes, polycube::names::NumberOfHexes)) << ", \"min_scaled_jacobian\": "
            << JsonNumber(FieldValue(hexes, polycube::names::MinScaledJacobian)) << ", \"mean_scaled_jacobian\": " << JsonNumber(FieldValue(hexes, polycube::names::MeanScaledJacobian))
            << ", \"inverted\": " << JsonNumber(FieldValue(hexes, polycube::names::InvertedHexes)) << ", \"relative_hausdorff\": "
            << JsonNumber(FieldValue(hexes, polycube::names::RelativeHausdorffDistance)) << ", \"relative_hausdorff_uncertainty\": "
            << JsonNumber(FieldValue(hexes, polycube::names::RelativeHausdorffUncertainty)) << ", \"hausdorff_certified\": "
            << (FieldValue(hexes, polycube::names::HausdorffCertified) > 0 ? "true" : "false") << ", \"scale\": " << JsonNumber(FieldValue(hexes, polycube::names::HexScale))
            << ", \"padded\": " << (FieldValue(hexes, polycube::names::Padded) > 0 ? "true" : "false") << ", \"padding_hexes\": "
            << JsonNumber(FieldValue(hexes, polycube::names::PaddingHexes)) << "}";
  writeReport(labelingReport.str() + mapReport.str() + hexReport.str());
  std::cout << "hexes " << FieldValue(hexes, polycube::names::NumberOfHexes) << ", scaled Jacobian min " << FieldValue(hexes, polycube::names::MinScaledJacobian)
            << " mean " << FieldValue(hexes, polycube::names::MeanScaledJacobian) << ", inverted " << FieldValue(hexes, polycube::names::InvertedHexes)
            << ", Hausdorff " << 100 * FieldValue(hexes, polycube::names::RelativeHausdorffDistance) << "% of the diagonal"
            << HausdorffUncertainty(hexes) << (FieldValue(hexes, polycube::names::Padded) > 0 ? ", padded" : "") << "; total "
            << totalSeconds << " s; report " << path("report.json") << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")
  {
    std::cout << UsageText();
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try
  {
    if (command == "label")
    {
      return Label(argc, argv);
    }
    if (command == "optimize")
    {
      return Optimize(argc, argv);
    }
    if (command == "deform")
    {
      return Deform(argc, argv);
    }
    if (command == "extract")
    {
      return Extract(argc, argv);
    }
    if (command == "run")
    {
      return Run(argc, argv);
    }
    if (command == "validate")
    {
      return Validate(argc, argv);
    }
    if (command == "remesh")
    {
      return Remesh(argc, argv);
    }
  }
  catch (const std::exception& e)
  {
    return Fail(e.what());
  }
  std::cerr << "polycube: error: unknown command '" << command << "'\n" << UsageText();
  return 2;
}
