// AxisFrame: the orientation of a surface in which a polycube fits it best.
//
// A polycube's faces are perpendicular to the coordinate axes, so the labeling, the map and the
// hexes depend on how the model lies in its coordinates: a part exported at 45 degrees to its
// axes gets a staircase polycube. The frame sought minimises the area-weighted mean L1 norm of
// the triangle normals (Huang et al., "l1-Based Construction of Polycube Maps from Complex
// Shapes", ACM TOG 2014; Fu et al. 2016 likewise orient first): 1 when every face is
// perpendicular to an axis, sqrt(3) at most. The given frame is kept when it is within
// `keepTolerance` of the best one found, so a model already aligned keeps its axes.
#pragma once

#include "TriangleMesh.h"

#include <Eigen/Core>

namespace polycube
{

struct AxisFrameResult
{
  /// Turns the input into the frame: p_frame = rotation * p_input (a proper rotation; the
  /// identity when the given frame is kept). Of the 24 rotations that differ by a symmetry of
  /// the cube, the one closest to the identity, so an axis keeps its name where it can.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// The area-weighted mean L1 norm of the normals in the given frame and in the best frame
  /// found (1: all faces axis-aligned).
  double givenEnergy = 0.0;
  double bestEnergy = 0.0;
  /// The angle between the given frame and the best one (degrees).
  double angleDegrees = 0.0;
  /// True when the surface is turned (rotation is not the identity).
  bool turned = false;
};

class AxisFrame
{
public:
  struct Options
  {
    /// The given frame is kept when its energy is at most (1 + keepTolerance) times the best
    /// frame's. The bundled models lie within 1.4 % of their best frames (rocker-arm 1.33 %,
    /// fandisk 0.30 %, spot 0.21 %, mambo_B0 0); rocker-arm turned 10 degrees about one axis
    /// is 5 % above.
    double keepTolerance = 0.02;
    /// Rotations sampled uniformly before the local search (super-Fibonacci spirals).
    int samples = 4096;
  };

  AxisFrame() = default;
  explicit AxisFrame(const Options& options) : options(options) {}

  /// The frame for `surface` (any triangle surface; degenerate triangles weigh nothing).
  AxisFrameResult Find(const TriangleMesh& surface) const;

  /// The area-weighted mean L1 norm of the normals of `surface` turned by `rotation`.
  static double Energy(const TriangleMesh& surface, const Eigen::Matrix3d& rotation);

private:
  Options options;
};

/// Replaces every point p by rotation * p.
void TurnPoints(const Eigen::Matrix3d& rotation, std::vector<Vec3>& points);

} // namespace polycube
