// Helpers of the `polycube` tool: argument parsing and surface/volume file input and output
// with VTK's readers and writers.
#pragma once

#include <vtkSmartPointer.h>

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkPolyData;
class vtkTable;
class vtkUnstructuredGrid;

namespace polycube_cli
{

/// Positional arguments and --key value / --flag options of one subcommand.
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options; // "--seed" -> "3"; flags map to "1"

  bool Has(const std::string& key) const { return this->options.count(key) > 0; }
  std::string Get(const std::string& key, const std::string& fallback = "") const;
  /// Parses a number; on a malformed value prints an error and sets `ok` to false.
  double GetNumber(const std::string& key, double fallback, bool& ok) const;
};

/// Splits argv[first..] into positional arguments and options. `flags` lists the options that
/// take no value. Returns false (after printing why) on an unknown option or a missing value.
bool Parse(int argc, char** argv, int first, const std::vector<std::string>& valueOptions,
  const std::vector<std::string>& flags, Arguments& out);

/// Reads OBJ, STL, PLY, VTP or legacy VTK by extension. Returns null after printing an error.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

/// Reads a tetrahedral mesh from VTU or legacy VTK (both as written by `polycube deform`).
/// Returns null after printing an error.
vtkSmartPointer<vtkUnstructuredGrid> ReadVolume(const std::string& path);

/// Writes .vtp, .vtu (vtkPolycubeXMLWriter: inline binary, zlib), .vtk (legacy), .stl, .obj or
/// .ply by extension. Returns false after printing an error.
bool WriteData(vtkDataObject* data, const std::string& path);

/// The first value of a one-value field array (0 when it is missing).
double FieldValue(vtkDataObject* data, const char* name);

/// A number as JSON (null for NaN and infinities, which JSON has not).
std::string JsonNumber(double value);
/// A string as a JSON string literal.
std::string JsonString(const std::string& text);

/// Writes a table as CSV. Returns false after printing an error.
bool WriteTable(vtkTable* table, const std::string& path);

/// The -o / --output value (empty when neither is given).
std::string OutputPath(const Arguments& args);

/// The lists one after another.
std::vector<std::string> Concat(std::initializer_list<std::vector<std::string>> lists);

/// Runs `algorithm`, capturing its VTK error and warning messages; errors are printed to stderr
/// prefixed by "polycube: error: ". With a progress label, progress is printed to stdout (and
/// flushed) as the algorithm reports it. Returns false when the algorithm failed.
bool RunFilter(vtkAlgorithm* algorithm, int port = 0, const std::string& progressLabel = "");

} // namespace polycube_cli
