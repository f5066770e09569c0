// Helpers of the reliability tests of the VTK filters: run a filter by its CLI name and collect
// what it said.
#pragma once

#include "BadCorpus.h"

#include <vtkAlgorithm.h>
#include <vtkDataSet.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace polycube_reliability
{

/// What one run of a filter produced.
struct FilterRun
{
  bool failed = false;      // an error was reported
  std::string errors;       // every error message, concatenated
  std::string warnings;     // every warning message, concatenated
  vtkSmartPointer<vtkDataSet> output; // output port 0 (a copy: vtkPolyData, or the tets of deform)
  double seconds = 0;
};

/// Makes the filter behind a CLI command name ("label", "remesh", "validate", "optimize",
/// "deform"); null when unknown.
vtkSmartPointer<vtkAlgorithm> MakeFilter(const std::string& command);

/// Runs `filter` on `input` and captures its messages.
FilterRun RunFilter(vtkAlgorithm* filter, vtkPolyData* input);

/// A one-value numeric field of `data` (NaN when missing).
double Field(vtkDataObject* data, const char* name);

} // namespace polycube_reliability
