// The stage options of the `polycube` tool: which options each command takes, how they set the
// filters, and the usage text, whose defaults come from the core's Options structs (the one place
// the defaults are written).
#pragma once

#include "PolycubeCommandLine.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkPolycubeDeformation;
class vtkPolycubeHexExtraction;
class vtkPolycubeInitialLabeling;
class vtkPolycubeLabelOptimizer;

namespace polycube_cli
{

/// Value options of the stage commands (`run` takes all of them).
extern const std::vector<std::string> LabelOptions;
extern const std::vector<std::string> OptimizeOptions;
extern const std::vector<std::string> DeformOptions;
extern const std::vector<std::string> ExtractOptions;
extern const std::vector<std::string> ExtractFlags;

/// Each sets on its filter the options given in `args` (the others keep the filter's defaults);
/// false after printing why a value is unusable.
bool ConfigureLabeling(const Arguments& args, vtkPolycubeInitialLabeling* labeling);
bool ConfigureOptimizer(const Arguments& args, vtkPolycubeLabelOptimizer* optimizer);
bool ConfigureDeformation(const Arguments& args, vtkPolycubeDeformation* deformation);
bool ConfigureExtraction(const Arguments& args, vtkPolycubeHexExtraction* extraction);

/// The usage text of every command.
std::string UsageText();

/// " (certified to within U% of the diagonal)" when a hex mesh's Hausdorff certification ran out
/// of budget, else nothing.
std::string HausdorffUncertainty(vtkDataObject* hexes);

/// ", padded (0.3 hex edges thick)" or ", padded selectively (...)" when the hex mesh has a padding
/// layer, else nothing.
std::string PaddingText(vtkDataObject* hexes);

/// The hex mesh's quality-gate verdict as one line: "passes the quality gates" or "FAILS the
/// quality gates: ...".
std::string QualityVerdictText(vtkDataObject* hexes);

/// Whether the hex mesh meets its quality gates (field data QualityGatesPassed).
bool PassesQualityGates(vtkDataObject* hexes);

} // namespace polycube_cli
