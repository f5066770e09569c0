#include "PolycubeStageOptions.h"

#include "vtkPolycubeDeformation.h"
#include "vtkPolycubeHexExtraction.h"
#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeLabelOptimizer.h"
#include "vtkPolycubeSurfaceRemeshing.h"
#include "PipelineSearch.h"
#include "PolycubeArrayNames.h"

#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <functional>
#include <iostream>
#include <sstream>

namespace polycube_cli
{

const std::vector<std::string> LabelOptions = { "--method", "--fidelity", "--compactness" };
const std::vector<std::string> OptimizeOptions = { "--seed", "--generations", "--mode", "--threads", "--table",
  "--proxy-triangles", "--fidelity-weight", "--compactness-weight", "--distortion-weight", "--search-distortion", "--require-realisable", "--corner-merge",
  "--step-overlaps" };
const std::vector<std::string> DeformOptions = { "--edge-length-factor", "--min-edge-fraction", "--polycube" };
const std::vector<std::string> ExtractOptions = { "--hexes", "--scale", "--smoothing-iterations", "--optimization-iterations",
  "--padding", "--padding-thickness", "--second-padding-thickness", "--smooth-edge-angle", "--fitting-tolerance", "--fitting-iterations",
  "--optimization-threshold", "--inversion-repair-iterations", "--max-inverted", "--max-hausdorff",
  "--collapse-thin-layers", "--corner-optimization" };
const std::vector<std::string> ExtractFlags = { "--no-smoothing", "--no-final-fitting" };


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

namespace
{
// A switch given as "--name on|off": calls `set` when given; a value other than on or off is an
// error (ok becomes false).
void ParseOnOff(const Arguments& args, const char* name, const std::function<void(bool)>& set, bool& ok)
{
  if (!args.Has(name))
  {
    return;
  }
  const std::string value = args.Get(name);
  if (value == "on" || value == "off")
  {
    set(value == "on");
    return;
  }
  std::cerr << "polycube: error: " << name << " must be on or off, not '" << value << "'\n";
  ok = false;
}
} // namespace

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
  if (args.Has("--proxy-triangles"))
  {
    optimizer->SetProxyTriangles(static_cast<int>(args.GetNumber("--proxy-triangles", 0, ok)));
  }
  if (args.Has("--fidelity-weight"))
  {
    optimizer->SetFidelityWeight(args.GetNumber("--fidelity-weight", 0.0, ok));
  }
  if (args.Has("--compactness-weight"))
  {
    optimizer->SetCompactnessWeight(args.GetNumber("--compactness-weight", 0.0, ok));
  }
  if (args.Has("--distortion-weight"))
  {
    optimizer->SetDistortionWeight(args.GetNumber("--distortion-weight", 0.0, ok));
  }
  if (args.Has("--corner-merge"))
  {
    optimizer->SetCornerMergeProbability(args.GetNumber("--corner-merge", 0.0, ok));
  }
  auto onOff = [&](const char* name, const std::function<void(bool)>& set) { ParseOnOff(args, name, set, ok); };
  onOff("--search-distortion", [&](bool on) { optimizer->SetDistortionInSearch(on); });
  onOff("--require-realisable", [&](bool on) { optimizer->SetRequireRealisable(on); });
  onOff("--step-overlaps", [&](bool on) { optimizer->SetRepairChartOverlaps(on); });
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
  number("--second-padding-thickness", [&](double v) { extraction->SetSecondPaddingThickness(v); });
  number("--smooth-edge-angle", [&](double v) { extraction->SetSmoothEdgeAngle(v); });
  number("--smoothing-iterations", [&](double v) { extraction->SetSmoothingIterations(static_cast<int>(v)); });
  number("--optimization-iterations", [&](double v) { extraction->SetOptimizationIterations(static_cast<int>(v)); });
  number(
    "--inversion-repair-iterations", [&](double v) { extraction->SetInversionRepairIterations(static_cast<int>(v)); });
  number("--optimization-threshold", [&](double v) { extraction->SetOptimizationThreshold(v); });
  number("--fitting-tolerance", [&](double v) { extraction->SetFittingTolerance(v); });
  number("--fitting-iterations", [&](double v) { extraction->SetFittingIterations(static_cast<int>(v)); });
  number("--max-inverted", [&](double v) { extraction->SetMaximumInvertedHexes(static_cast<int>(v)); });
  number("--max-hausdorff", [&](double v) { extraction->SetMaximumRelativeHausdorff(v); });
  if (args.Has("--padding"))
  {
    const std::string padding = args.Get("--padding");
    if (padding == "auto" || padding == "on" || padding == "off" || padding == "selective")
    {
      extraction->SetPaddingMode(padding == "off" ? 0 : (padding == "on" ? 1 : (padding == "auto" ? 2 : 3)));
    }
    else
    {
      std::cerr << "polycube: error: --padding must be auto, on, off or selective, not '" << padding << "'\n";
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
  ParseOnOff(args, "--collapse-thin-layers", [&](bool on) { extraction->SetCollapseThinLayers(on); }, ok);
  ParseOnOff(args, "--corner-optimization", [&](bool on) { extraction->SetCornerOptimization(on); }, ok);
  return ok;
}

// The usage text; every default in it is read from the core's options, where the defaults are
// written once (the filters and the plugin XML take theirs from the same structs).
std::string UsageText()
{
  const polycube::LabelingOptions labeling;
  const polycube::LabelOptimizer::Options optimizer;
  const polycube::DeformationOptions deformation;
  const polycube::HexStageOptions hexes;
  const polycube::RemeshOptions remesh;
  const char* padding[] = { "off", "on", "auto", "selective" };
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
       "      --proxy-triangles P         search a surface of more than 1.5 P triangles on a remeshed proxy of\n"
       "                                  about P triangles, then check the result on the surface; 0: never\n"
       "                                  (default "
    << optimizer.proxyTriangles << ")\n"
       "      --fidelity-weight W         w3, weight of the normal fidelity Ef (default "
    << optimizer.fidelityWeight << ")\n"
       "      --compactness-weight W      w4, weight of the chart boundary length Ec (default "
    << optimizer.compactnessWeight << ")\n"
       "      --distortion-weight W       w2, weight of the surface polycube distortion Ew (default "
    << optimizer.distortionWeight << ")\n"
       "      --search-distortion on|off  Ew in the fitness while the population evolves; off: only to choose\n"
       "                                  among the archived valid labelings at the end (default "
    << (optimizer.distortionInSearch ? "on" : "off") << ")\n"
       "      --corner-merge P            probability that a mutation merges the two V5 corners of a short\n"
       "                                  polycube edge into one 4-connected V6 (default "
    << optimizer.cornerMergeProbability << ")\n"
       "      --require-realisable on|off also require what the volumetric map needs beyond the theorem (no\n"
       "                                  opposite labels side by side, ...; default "
    << (optimizer.requireRealisable ? "on" : "off") << ")\n"
       "      --step-overlaps on|off      cut steps into the charts that overlap themselves along their axis\n"
       "                                  (a helical ramp's top), keeping the labeling valid (default "
    << (optimizer.repairChartOverlaps ? "on" : "off") << "; run's\n"
       "                                  retries turn it on where a labeling with such charts failed)\n"
       "      --table RUN.csv             also write the run table (one row per generation)\n"
       "  deform LABELED -o OUT.vtu     tetrahedral polycube map (PolycubeCoordinates); valid labelings only\n"
       "      --edge-length-factor F      interior tet size / mean surface edge (default "
    << deformation.edgeLengthFactor << ")\n"
       "      --min-edge-fraction F       interior tet size at least F x bounding-box diagonal (default "
    << deformation.minimumEdgeFraction << ")\n"
       "      --polycube SURFACE.vtp      also write the polycube surface\n"
       "  extract TETS -o HEX.vtu       hexahedral mesh from a polycube map (ScaledJacobian); TETS: .vtu or .vtk;\n"
       "                                exit 3 when the mesh fails a quality gate\n"
       "      --hexes N                   approximate hex count (default "
    << hexes.targetHexCount << ")\n"
       "      --scale S                   hexes per model unit (overrides --hexes)\n"
       "      --collapse-thin-layers on|off\n"
       "                                  remove the sheets of hexes between chart planes closer than half a\n"
       "                                  cell, and grow the scale to keep the hex count (default "
    << (hexes.collapseThinLayers ? "on" : "off") << ")\n"
       "      --padding auto|on|off|selective\n"
       "                                  padding layer: on pads every chart, selective the charts with a\n"
       "                                  polycube edge on a smooth part of the surface, auto builds all three\n"
       "                                  (both layers at both thicknesses) and keeps the best (default "
    << padding[static_cast<int>(hexes.paddingMode)] << ")\n"
       "      --padding-thickness T       padding layer thickness in hex edge lengths (default "
    << hexes.paddingThickness << ")\n"
       "      --second-padding-thickness T\n"
       "                                  auto padding also builds both layers at T (default "
    << hexes.secondPaddingThickness << "; 0: not)\n"
       "      --smooth-edge-angle A       selective padding pads the charts with a polycube edge whose two\n"
       "                                  boundary quads are less than A degrees apart (default "
    << hexes.smoothEdgeAngle << ")\n"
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
       "      --corner-optimization on|off\n"
       "                                  last, the hexes below 0.3 at polycube corners optimised once more\n"
       "                                  with the corner free to slide on the surface (default "
    << (hexes.cornerOptimization ? "on" : "off") << ")\n"
       "      --max-inverted N            quality gate: inverted hexes allowed (default "
    << hexes.maximumInvertedHexes << ")\n"
       "      --max-hausdorff F           quality gate: largest Hausdorff distance / diagonal (default "
    << hexes.maximumRelativeHausdorff << ")\n"
       "  run INPUT -o OUTDIR           the whole pipeline: label, optimise, classify, deform, extract;\n"
       "                                writes every stage's output and report.json; exit 0 when the\n"
       "                                mesh passes the quality gates, 3 when it is written but fails\n"
       "                                one, 1 on errors\n"
       "      --remesh                    remesh the surface first (CAD exports with long thin triangles)\n"
       "      --time-budget S             seconds for the run and its retries (default: 120 per 20,000\n"
       "                                  triangles, at least 120); a stage still running then stops\n"
       "      --attempts N                attempts at most: when the mesh misses a gate or a stage fails,\n"
       "                                  retry remeshed (CAD exports), with other seeds, with twice the\n"
       "                                  hexes; keep the best (default "
    << polycube::SearchOptions().maximumAttempts << ")\n"
       "      --no-retries                the given options only (--attempts 1)\n"
       "      --axes auto|given           auto: a model lying at an angle to its axes is turned into the\n"
       "                                  frame a polycube fits best (kept when within 2 % of it), the\n"
       "                                  outputs turned back; the labels name that frame's axes\n"
       "                                  (field data PolycubeAxes); given: the input's axes (default auto)\n"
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

std::string PaddingText(vtkDataObject* hexes)
{
  if (!(FieldValue(hexes, polycube::names::Padded) > 0))
  {
    return "";
  }
  std::ostringstream text;
  text << (FieldValue(hexes, polycube::names::PaddedSelectively) > 0 ? ", padded selectively (" : ", padded (")
       << FieldValue(hexes, polycube::names::PaddingThickness) << " hex edges thick)";
  return text.str();
}

bool PassesQualityGates(vtkDataObject* hexes)
{
  return FieldValue(hexes, polycube::names::QualityGatesPassed) > 0;
}

std::string QualityVerdictText(vtkDataObject* hexes)
{
  if (PassesQualityGates(hexes))
  {
    return "passes the quality gates";
  }
  std::string text = "FAILS the quality gates:";
  if (auto* failures =
        vtkStringArray::SafeDownCast(hexes->GetFieldData()->GetAbstractArray(polycube::names::QualityGateFailures)))
  {
    for (vtkIdType i = 0; i < failures->GetNumberOfValues(); ++i)
    {
      text += (i ? "; " : " ") + failures->GetValue(i);
    }
  }
  return text;
}

} // namespace polycube_cli
