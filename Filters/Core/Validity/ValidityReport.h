// ValidityReport: everything the validity checker finds about one labeling (plain data).
//
// Filled by ValidityChecker::Evaluate(); read by the VTK filter, the I-GA and the tests.
#pragma once

#include "BoundaryLoop.h"
#include "Charts.h"

#include <array>
#include <string>
#include <vector>

namespace polycube
{

struct ValidityReport
{
  // ---- Charts -------------------------------------------------------------------------------
  /// Charts of the labeling (triangle -> chart, chart labels, sizes). Triangles with an
  /// out-of-range label are grouped into charts of label -1.
  ChartSet charts;
  /// Neighbouring charts of every chart (sorted, unique).
  std::vector<std::vector<int>> chartNeighbors;
  /// Number of boundary loops of every chart.
  std::vector<int> chartLoopCount;
  /// Genus of every chart as an open surface (number of handles); a polycube face has 0.
  std::vector<int> chartGenus;

  // ---- Per vertex ---------------------------------------------------------------------------
  /// 0 no corner, 3/5/6 for V3/V5/V6, k >= 7 (or 5/6 with 5 sectors) only with the
  /// general-valence option, -1 for an error vertex.
  std::vector<int> cornerType;
  /// Number of polycube edges (chart sectors) meeting at a corner or error vertex, 0 elsewhere.
  std::vector<int> cornerConnectivity;
  /// 1 at a non-corner vertex inside a polycube edge where the edge stops being monotone along
  /// its axis a x b, 0 elsewhere.
  std::vector<int> turningPoint;

  // ---- Per mesh edge ------------------------------------------------------------------------
  /// Polycube edge id of every mesh edge on a chart boundary, -1 for edges inside a chart.
  std::vector<int> edgePolycubeEdge;

  // ---- Loops --------------------------------------------------------------------------------
  /// Every boundary loop of every chart.
  std::vector<BoundaryLoop> loops;

  // ---- Counts -------------------------------------------------------------------------------
  int nV3 = 0;
  int nV5 = 0;
  int nV6 = 0;
  /// V6 corners by connectivity: index 3, 4, 6 (5 only with the general-valence option).
  std::array<int, 7> nV6ByConnectivity{};
  /// Corners by valence k (index k; size at least 7). Includes k >= 7 of the general option.
  std::vector<int> nVByValence;
  /// Vertices where three or more sectors meet but no rule applies.
  int nErrorVertices = 0;
  /// Singularities off every boundary loop. Our classification puts every corner on a loop, so
  /// this counts the charts without any boundary (the whole surface is one chart).
  int nIsolatedSingularities = 0;
  int nTurningPoints = 0;
  /// Triangles whose label is outside 0..5 (or missing from a too-short label vector).
  int nInvalidLabels = 0;
  /// Sum of chartGenus over the charts.
  int nChartHandles = 0;
  /// Genus of the mesh: the sum over its shells of their genus, from their Euler characteristic.
  int genus = 0;
  /// Closed shells: 1, or more for a solid with cavities (condition 1 holds on each).
  int numberOfShells = 0;
  int numberOfCharts = 0;
  /// Corners: vertices with three or more sectors (error vertices included).
  int numberOfCorners = 0;
  /// Maximal chains of boundary edges between two charts, split at corners (a closed chain
  /// without corner counts once).
  int numberOfPolycubeEdges = 0;

  // ---- The validity theorem -----------------------------------------------------------------
  /// sum_k (4 - k) n(V_k) - (8 - 8g); with the paper's valences n(V3) - n(V5) - 2 n(V6) - 8 + 8g.
  /// With several shells, the sum of the magnitudes of each shell's residual.
  int globalResidual = 0;
  /// Condition 1: globalResidual == 0, n(V3) >= 8 and n(V3) != 9.
  bool condition1 = false;
  /// Condition 2: no error vertex and no isolated singularity.
  bool condition2 = false;
  /// Condition 3: every loop has residual 0 and every chart is planar (genus 0).
  bool condition3 = false;
  /// Every label is in 0..5 and the label vector has one entry per triangle.
  bool labelsValid = false;
  /// labelsValid and conditions 1, 2 and 3.
  bool enhancedValid = false;

  // ---- Traditional criterion (PolyCut / Evocube) --------------------------------------------
  /// Corners (error vertices included) where more than three polycube edges meet.
  int nCornersNot3Connected = 0;
  /// Polycube edges between charts of opposite labels.
  int nOppositeLabelBoundaries = 0;
  /// Sum over charts of max(0, 4 - number of neighbouring charts).
  int chartNeighborDeficit = 0;
  /// Evocube's invalidity score: the sum of the three numbers above.
  int invalidityScore = 0;
  /// labelsValid and invalidityScore == 0 (then every corner is a 3-connected V3 or V5).
  bool traditionalValid = false;

  // ---- Energy and messages ------------------------------------------------------------------
  /// Paper eq. 4.11 plus one per error vertex, isolated singularity, chart handle and invalid
  /// label; 0 exactly when enhancedValid.
  int validityEnergy = 0;
  /// Short messages naming each failing condition and where it fails (capped per kind).
  std::vector<std::string> failures;
};

} // namespace polycube
