// BadCorpus: the bad-input corpus of the reliability tests, built in memory (the filter tests)
// or written to files (the command-line tests, scripts/make-bad-corpus.sh), and the table that
// says what each filter must do with each input.
#pragma once

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

namespace polycube_reliability
{

/// One row of CorpusTable.txt: `filter` (label, remesh or validate, the CLI's command names)
/// run on corpus case `input` must end with CLI exit status `status` (0 success, 1 rejected
/// input, 3 valid run on an invalid polycube) and print `expect` (an error for status 1, a
/// warning for status 0). `scope` is "both", "filter" (VTK filter only) or "cli".
struct CorpusRow
{
  std::string input;
  std::string filter;
  std::string scope;
  int status = 0;
  std::string expect;
};

/// Parses the table (columns separated by '|', '#' starts a comment line). Throws
/// std::runtime_error on a malformed line.
std::vector<CorpusRow> ReadCorpusTable(const std::string& path);

/// Names of every surface case MakeCorpusCase() knows.
std::vector<std::string> CorpusCaseNames();

/// Builds surface case `name` (see CorpusTable.txt for what each one is); null when unknown.
/// Every case carries a "PolycubeLabel" cell array (closest axis of each triangle's normal)
/// unless the case is about that array.
vtkSmartPointer<vtkPolyData> MakeCorpusCase(const std::string& name);

/// Raw files that no surface reader should accept (random bytes, truncated binary STL, empty
/// file): name with extension -> content.
std::vector<std::pair<std::string, std::string>> CorpusRawFiles();

/// A unit sphere: a cube with `subdivisions` x `subdivisions` squares per face (two triangles
/// each, 12 s^2 triangles), every point projected onto the sphere. s = 408 gives 1,997,568.
vtkSmartPointer<vtkPolyData> MakeSubdividedSphere(int subdivisions);

/// A checksum of everything a filter could change in its input: points, every cell array,
/// every point, cell and field array (names, types, values) and the MTime.
struct InputFingerprint
{
  std::uint64_t contentHash = 0;
  int numberOfArrays = 0;
  vtkIdType numberOfCells = 0;
  unsigned long mtime = 0;
  bool operator==(const InputFingerprint& other) const
  {
    return this->contentHash == other.contentHash && this->numberOfArrays == other.numberOfArrays &&
      this->numberOfCells == other.numberOfCells && this->mtime == other.mtime;
  }
};
InputFingerprint Fingerprint(vtkPolyData* data);

} // namespace polycube_reliability
