// BoundaryLoop: one closed boundary loop of a chart, as the validity theorem sees it.
#pragma once

#include <array>
#include <vector>

namespace polycube
{

struct BoundaryLoop
{
  /// The chart whose boundary this is (the chart lies on the loop's left, seen from outside).
  int chart = -1;
  /// The chart's label (0..5), or -1 when the chart carries an out-of-range label.
  int label = -1;
  /// +1 for the chart's outer loop, -1 for an inner loop (a hole).
  int delta = 1;
  /// The loop's vertices in order (chart on the left); starts at a corner when it has one.
  /// A vertex appears once per passage: a chart touching a vertex in two sectors passes it twice.
  std::vector<int> vertices;
  /// T index (1..4) of each passage in `vertices` at a corner, 0 where the vertex is no corner.
  std::vector<int> cornerT;
  /// nT[i] = number of T_i passages, i = 1..4 (nT[0] is unused and stays 0).
  std::array<int, 5> nT{};
  /// n(T1) - n(T3) - 2 n(T4) - 4 delta: zero when the loop satisfies condition 3.
  int residual = 0;
  /// Signed area of the loop projected on the plane of the chart's label axis (used to pick the
  /// outer loop: the largest one is outer).
  double projectedArea = 0.0;
};

} // namespace polycube
