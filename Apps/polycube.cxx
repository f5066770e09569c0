// polycube: command-line front end of the Polycube filters.
//
//   polycube label INPUT -o OUTPUT.vtp [--method graphcut|closest] [--fidelity F] [--compactness C]
//   polycube optimize LABELED -o OUT.vtp [--seed N] [--generations T] [--mode enhanced|traditional]
//   polycube deform LABELED -o OUT.vtu [--edge-length-factor F] [--polycube SURFACE.vtp]
//   polycube extract TETS.vtu|TETS.vtk -o HEX.vtu [--hexes N] [--scale S] [--padding auto|on|off|selective] [--no-smoothing]
//   polycube run INPUT -o OUTDIR [--remesh] [stage options]   (exit 3: mesh fails a quality gate)
//   polycube validate LABELED.vtp [--json] [--general-valence] [--labels NAME]
//   polycube remesh INPUT -o OUTPUT.vtp [--edge-length L] [--feature-angle DEG] [--iterations N]
//
// Errors are printed as "polycube: error: ..." and the tool exits with status 1 (2 for usage).
#include "PolycubeCommandLine.h"
#include "PolycubeRun.h"
#include "PolycubeStageOptions.h"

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

int Fail(const std::string& message)
{
  std::cerr << "polycube: error: " << message << "\n";
  return 1;
}

int Label(int argc, char** argv)
{
  Arguments args;
  if (!Parse(argc, argv, 2, Concat({ { "-o", "--output" }, LabelOptions }), {}, args))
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
            << FieldValue(result, polycube::names::OptimizerChangedTriangles) << " triangles changed";
  if (FieldValue(result, polycube::names::OptimizerProxyTriangles) > 0)
  {
    std::cout << " (searched on a proxy of " << FieldValue(result, polycube::names::OptimizerProxyTriangles)
              << " triangles, checked on the surface)";
  }
  std::cout << " -> " << output << "\n";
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
            << PaddingText(hexes);
  if (const double collapsed = FieldValue(hexes, polycube::names::CollapsedLayers); collapsed > 0)
  {
    std::cout << ", " << collapsed << (collapsed == 1 ? " thin layer" : " thin layers") << " collapsed";
  }
  std::cout << " -> " << output << "\n"
            << "the hex mesh " << QualityVerdictText(hexes) << "\n";
  return PassesQualityGates(hexes) ? 0 : 3;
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
      return RunPipelineCommand(argc, argv);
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
