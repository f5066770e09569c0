// polycube: command-line front end of the Polycube filters.
//
//   polycube label INPUT -o OUTPUT.vtp [--method graphcut|closest] [--fidelity F] [--compactness C]
//   polycube remesh INPUT -o OUTPUT.vtp [--edge-length L] [--feature-angle DEG] [--iterations N]
//
// Errors are printed as "polycube: error: ..." and the tool exits with status 1 (2 for usage).
#include "PolycubeCommandLine.h"

#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeSurfaceRemeshing.h"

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
