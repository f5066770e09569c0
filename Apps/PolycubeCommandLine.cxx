#include "PolycubeCommandLine.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDelimitedTextWriter.h>
#include <vtkFieldData.h>
#include <vtkTable.h>
#include <vtkDataSet.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkStaticCleanPolyData.h>
#include <vtkPointData.h>
#include <vtkDataSetWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkPolycubeXMLPolyDataReader.h>
#include <vtkPolycubeXMLUnstructuredGridReader.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkPolycubeXMLWriter.h>

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace polycube_cli
{
namespace
{

std::string Extension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Collects a filter's error and warning events so that the tool prints them once, in its own
// words, instead of VTK's multi-line default output.
struct MessageCollector
{
  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  static void Callback(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<MessageCollector*>(clientData);
    std::string text = callData ? static_cast<const char*>(callData) : "";
    // VTK prefixes "ERROR: In file, line N\nvtkClass (0x...): " - keep the message itself.
    const size_t colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    (event == vtkCommand::ErrorEvent ? self->errors : self->warnings).push_back(text);
  }
};

// Number of "v" records of an OBJ file.
vtkIdType CountOBJVertices(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  vtkIdType count = 0;
  while (std::getline(in, line))
  {
    count += line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t');
  }
  return count;
}

} // namespace

std::string Arguments::Get(const std::string& key, const std::string& fallback) const
{
  auto it = this->options.find(key);
  return it == this->options.end() ? fallback : it->second;
}

double Arguments::GetNumber(const std::string& key, double fallback, bool& ok) const
{
  auto it = this->options.find(key);
  if (it == this->options.end())
  {
    return fallback;
  }
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0')
  {
    std::cerr << "polycube: error: " << key << " expects a number, got '" << it->second << "'\n";
    ok = false;
    return fallback;
  }
  return value;
}

bool Parse(int argc, char** argv, int first, const std::vector<std::string>& valueOptions,
  const std::vector<std::string>& flags, Arguments& out)
{
  for (int i = first; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])))
    {
      std::string value;
      const size_t eq = arg.find('=');
      if (eq != std::string::npos)
      {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
      }
      if (std::find(flags.begin(), flags.end(), arg) != flags.end())
      {
        out.options[arg] = "1";
      }
      else if (std::find(valueOptions.begin(), valueOptions.end(), arg) != valueOptions.end())
      {
        if (eq == std::string::npos)
        {
          if (i + 1 >= argc)
          {
            std::cerr << "polycube: error: option " << arg << " needs a value\n";
            return false;
          }
          value = argv[++i];
        }
        out.options[arg] = value;
      }
      else
      {
        std::cerr << "polycube: error: unknown option " << arg << "\n";
        return false;
      }
    }
    else
    {
      out.positional.push_back(arg);
    }
  }
  return true;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    std::cerr << "polycube: error: cannot open '" << path << "'\n";
    return nullptr;
  }
  const std::string ext = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "vtp")
  {
    auto r = vtkSmartPointer<vtkPolycubeXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    std::cerr << "polycube: error: unknown surface format '." << ext << "' (use obj, stl, ply, vtp or vtk)\n";
    return nullptr;
  }
  if (!RunFilter(reader))
  {
    std::cerr << "polycube: error: could not read '" << path << "'\n";
    return nullptr;
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)));
  if (ext == "obj" && surface->GetNumberOfPoints() > CountOBJVertices(path))
  {
    // vtkOBJReader duplicates a vertex wherever its texture coordinates or normals differ
    // between faces; weld exactly coincident points back so that seams do not open the
    // surface. Only then: welding a file's own coincident vertices would hide its defects.
    // Attributes are dropped: the pipeline uses only the geometry.
    vtkNew<vtkStaticCleanPolyData> weld;
    weld->SetInputData(surface);
    weld->SetTolerance(0.0);
    weld->ConvertLinesToPointsOff();
    weld->ConvertPolysToLinesOff();
    weld->ConvertStripsToPolysOff();
    weld->RemoveUnusedPointsOff();
    weld->Update();
    surface->ShallowCopy(weld->GetOutput());
    surface->GetPointData()->Initialize();
  }
  return surface;
}

vtkSmartPointer<vtkUnstructuredGrid> ReadVolume(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    std::cerr << "polycube: error: cannot open '" << path << "'\n";
    return nullptr;
  }
  const std::string ext = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "vtu")
  {
    auto r = vtkSmartPointer<vtkPolycubeXMLUnstructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "vtk")
  {
    auto r = vtkSmartPointer<vtkUnstructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    std::cerr << "polycube: error: unknown volume format '." << ext << "' (use vtu or vtk, as written by 'polycube deform')\n";
    return nullptr;
  }
  if (!RunFilter(reader))
  {
    std::cerr << "polycube: error: could not read '" << path << "'\n";
    return nullptr;
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (auto* output = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0)))
  {
    grid->ShallowCopy(output);
  }
  return grid;
}

bool WriteData(vtkDataObject* data, const std::string& path)
{
  const std::string ext = Extension(path);
  int ok = 0;
  if ((ext == "vtp" && vtkPolyData::SafeDownCast(data)) || (ext == "vtu" && vtkUnstructuredGrid::SafeDownCast(data)))
  {
    ok = vtkPolycubeXMLWriter::WriteData(data, path.c_str());
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkDataSetWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    w->SetFileTypeToBinary();
    ok = w->Write();
  }
  else if (ext == "stl" && vtkPolyData::SafeDownCast(data))
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    w->SetFileTypeToBinary();
    ok = w->Write();
  }
  else if (ext == "obj" && vtkPolyData::SafeDownCast(data))
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    ok = w->Write();
  }
  else if (ext == "ply" && vtkPolyData::SafeDownCast(data))
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    ok = w->Write();
  }
  else
  {
    std::cerr << "polycube: error: cannot write '" << path << "': unsupported extension for this data\n";
    return false;
  }
  if (!ok)
  {
    std::cerr << "polycube: error: writing '" << path << "' failed\n";
  }
  return ok != 0;
}

namespace
{
// Prints "  <stage>: NN% (T s)" when the progress passes another tenth, at most every two
// seconds, so that long stages show they are working and short ones stay quiet.
struct ProgressPrinter
{
  std::string stage;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastPrint = start;
  int lastTenth = 0;

  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressPrinter*>(clientData);
    const double progress = callData ? *static_cast<double*>(callData) : 0.0;
    const int tenth = static_cast<int>(progress * 10.0 + 1e-9);
    const auto now = std::chrono::steady_clock::now();
    if (tenth <= self->lastTenth || tenth >= 10 || now - self->lastPrint < std::chrono::seconds(2))
    {
      return;
    }
    self->lastTenth = tenth;
    self->lastPrint = now;
    std::cout << "  " << self->stage << ": " << 10 * tenth << "% ("
              << std::chrono::duration<double>(now - self->start).count() << " s)" << std::endl;
  }
};
} // namespace

double FieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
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

std::vector<std::string> Concat(std::initializer_list<std::vector<std::string>> lists)
{
  std::vector<std::string> all;
  for (const auto& l : lists)
  {
    all.insert(all.end(), l.begin(), l.end());
  }
  return all;
}

bool RunFilter(vtkAlgorithm* algorithm, int port, const std::string& progressLabel)
{
  ProgressPrinter progress;
  progress.stage = progressLabel;
  vtkNew<vtkCallbackCommand> progressCallback;
  progressCallback->SetCallback(&ProgressPrinter::Callback);
  progressCallback->SetClientData(&progress);
  const unsigned long progressTag =
    progressLabel.empty() ? 0 : algorithm->AddObserver(vtkCommand::ProgressEvent, progressCallback);
  MessageCollector messages;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&MessageCollector::Callback);
  callback->SetClientData(&messages);
  // The executive reports "returned failure for request" after the filter's own message: that
  // one is counted as failure, not printed.
  MessageCollector executiveMessages;
  vtkNew<vtkCallbackCommand> executiveCallback;
  executiveCallback->SetCallback(&MessageCollector::Callback);
  executiveCallback->SetClientData(&executiveMessages);
  const unsigned long errorTag = algorithm->AddObserver(vtkCommand::ErrorEvent, callback);
  const unsigned long warningTag = algorithm->AddObserver(vtkCommand::WarningEvent, callback);
  const unsigned long executiveTag = algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveCallback);
  algorithm->Update(port);
  algorithm->RemoveObserver(errorTag);
  algorithm->RemoveObserver(warningTag);
  algorithm->GetExecutive()->RemoveObserver(executiveTag);
  if (progressTag)
  {
    algorithm->RemoveObserver(progressTag);
  }
  if (messages.errors.empty() && !executiveMessages.errors.empty())
  {
    messages.errors = executiveMessages.errors;
  }
  for (const std::string& w : messages.warnings)
  {
    std::cerr << "polycube: warning: " << w << "\n";
  }
  for (const std::string& e : messages.errors)
  {
    std::cerr << "polycube: error: " << e << "\n";
  }
  return messages.errors.empty() && executiveMessages.errors.empty();
}

} // namespace polycube_cli
