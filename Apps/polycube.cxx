// polycube: command-line front end of the Polycube filters.
//
//   polycube label INPUT -o OUTPUT.vtp [--method graphcut|closest] [--fidelity F] [--compactness C]
//   polycube validate LABELED.vtp [--json] [--general-valence] [--labels NAME]
//   polycube remesh INPUT -o OUTPUT.vtp [--edge-length L] [--feature-angle DEG] [--iterations N]
//
// Errors are printed as "polycube: error: ..." and the tool exits with status 1 (2 for usage).
#include "PolycubeCommandLine.h"

#include "vtkPolycubeCornerClassifier.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeSurfaceRemeshing.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <iostream>
#include <sstream>
#include <string>

using namespace polycube_cli;

namespace
{

const char* Usage =
  "usage: polycube <command> [options]\n"
  "\n"
  "commands:\n"
  "  label INPUT -o OUTPUT.vtp   label every triangle with a polycube direction (PolycubeLabel)\n"
  "      --method graphcut|closest   graph cut (default) or closest-axis baseline\n"
  "      --fidelity F                data-term weight (default 3)\n"
  "      --compactness C             smoothness-term weight (default 1)\n"
  "  validate LABELED.vtp         corners, loops and validity of a labeling (exit 0 valid, 3 invalid)\n"
  "      --json                      the report as JSON\n"
  "      --general-valence           V_k for k >= 7 and the general Gauss-Bonnet count\n"
  "      --labels NAME               label cell array (default PolycubeLabel)\n"
  "  remesh INPUT -o OUTPUT.vtp  feature-preserving isotropic remeshing (for CAD exports)\n"
  "      --edge-length L             target edge length (default: automatic)\n"
  "      --feature-angle DEG         sharp-feature threshold (default 40)\n"
  "      --iterations N              remeshing rounds (default 5)\n"
  "\n"
  "INPUT: .obj .stl .ply .vtp .vtk (a closed, manifold triangle surface)\n";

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
  labeling->SetFidelity(args.GetNumber("--fidelity", 3.0, ok));
  labeling->SetCompactness(args.GetNumber("--compactness", 1.0, ok));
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
    std::cerr << "polycube: error: label needs exactly one INPUT\n" << Usage;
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
  if (!RunFilter(labeling))
  {
    return 1;
  }
  vtkPolyData* labeled = labeling->GetOutput();
  if (!WriteData(labeled, output))
  {
    return 1;
  }
  std::cout << "labeled " << labeled->GetNumberOfCells() << " triangles: " << FieldValue(labeled, "NumberOfCharts")
            << " charts, genus " << FieldValue(labeled, "Genus") << ", energy " << FieldValue(labeled, "LabelingEnergy")
            << " -> " << output << "\n";
  return 0;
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
  if (auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("ValidityFailures")))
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
  classifier->SetLabelArrayName(args.Get("--labels", "PolycubeLabel").c_str());
  if (!RunFilter(classifier))
  {
    return 1;
  }
  vtkPolyData* out = classifier->GetOutput();
  auto value = [out](const char* name) { return static_cast<long long>(FieldValue(out, name)); };
  const bool enhanced = value("EnhancedValid") != 0;
  const std::vector<std::string> failures = Failures(out);
  const char* numeric[] = { "Genus", "NumberOfCharts", "NumberOfLoops", "NumberOfCorners", "nV3", "nV5", "nV6",
    "nV6Connectivity3", "nV6Connectivity4", "nV6Connectivity6", "nErrorVertices", "nTurningPoints",
    "ValidityEnergy", "InvalidityScore" };
  const char* flags[] = { "Condition1", "Condition2", "Condition3", "EnhancedValid", "TraditionalValid" };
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
    std::cout << args.positional[0] << ": " << out->GetNumberOfCells() << " triangles, genus " << value("Genus") << "\n"
              << "charts " << value("NumberOfCharts") << ", boundary loops " << value("NumberOfLoops") << ", corners "
              << value("NumberOfCorners") << ": V3 " << value("nV3") << ", V5 " << value("nV5") << ", V6 "
              << value("nV6") << " (3-connected " << value("nV6Connectivity3") << ", 4-connected "
              << value("nV6Connectivity4") << ", 6-connected " << value("nV6Connectivity6") << "), error vertices "
              << value("nErrorVertices") << ", turning points " << value("nTurningPoints") << "\n"
              << "validity theorem: " << (enhanced ? "VALID" : "INVALID") << " (condition 1 " << pass("Condition1")
              << ", condition 2 " << pass("Condition2") << ", condition 3 " << pass("Condition3")
              << "), validity energy " << value("ValidityEnergy") << "\n"
              << "traditional criterion: " << (value("TraditionalValid") ? "VALID" : "INVALID")
              << " (invalidity score " << value("InvalidityScore") << ")\n";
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
  remeshing->SetTargetEdgeLength(args.GetNumber("--edge-length", 0.0, ok));
  remeshing->SetFeatureAngle(args.GetNumber("--feature-angle", 40.0, ok));
  remeshing->SetNumberOfIterations(static_cast<int>(args.GetNumber("--iterations", 5, ok)));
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
  if (!RunFilter(remeshing))
  {
    return 1;
  }
  vtkPolyData* remeshed = remeshing->GetOutput();
  if (!WriteData(remeshed, output))
  {
    return 1;
  }
  std::cout << "remeshed " << surface->GetNumberOfCells() << " -> " << remeshed->GetNumberOfCells()
            << " triangles at edge length " << FieldValue(remeshed, "RemeshTargetEdgeLength") << ", minimum angle "
            << FieldValue(remeshed, "RemeshMinimumAngle") << " deg, " << FieldValue(remeshed, "RemeshCornerVertices")
            << " corners -> " << output << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2 || std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")
  {
    std::cout << Usage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try
  {
    if (command == "label")
    {
      return Label(argc, argv);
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
  std::cerr << "polycube: error: unknown command '" << command << "'\n" << Usage;
  return 2;
}
