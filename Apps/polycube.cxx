// polycube: command-line front end of the Polycube filters.
//
//   polycube label INPUT -o OUTPUT.vtp [--method graphcut|closest] [--fidelity F] [--compactness C]
//
// Errors are printed as "polycube: error: ..." and the tool exits with status 1 (2 for usage).
#include "PolycubeCommandLine.h"

#include "vtkPolycubeInitialLabeling.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <iostream>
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
  }
  catch (const std::exception& e)
  {
    return Fail(e.what());
  }
  std::cerr << "polycube: error: unknown command '" << command << "'\n" << Usage;
  return 2;
}
