// The six polycube labels and their axes: 0:+X 1:-X 2:+Y 3:-Y 4:+Z 5:-Z.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace polycube
{

constexpr int NumberOfLabels = 6;

/// Axis 0, 1 or 2 of a label.
constexpr int LabelAxis(int label) { return label / 2; }
/// +1 for 0, 2, 4 and -1 for 1, 3, 5.
constexpr int LabelSign(int label) { return (label & 1) ? -1 : 1; }
/// The label on the other side of the same axis.
constexpr int OppositeLabel(int label) { return label ^ 1; }
constexpr int MakeLabel(int axis, int sign) { return 2 * axis + (sign < 0 ? 1 : 0); }
constexpr bool IsValidLabel(int label) { return label >= 0 && label < NumberOfLabels; }

/// Unit direction of a label.
inline Eigen::Vector3d LabelDirection(int label)
{
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d[LabelAxis(label)] = LabelSign(label);
  return d;
}

/// n . d of a unit normal and a label's direction (-1 for an invalid label): 1 when the label
/// faces the normal, below 0 when it faces away.
inline double LabelAlignment(const Eigen::Vector3d& n, int label)
{
  return IsValidLabel(label) ? LabelSign(label) * n[LabelAxis(label)] : -1.0;
}

/// "+X", "-X", ... for messages.
inline const char* LabelName(int label)
{
  static const char* names[] = { "+X", "-X", "+Y", "-Y", "+Z", "-Z" };
  return IsValidLabel(label) ? names[label] : "?";
}

/// The label whose direction is closest to the given (non-zero) vector.
inline int ClosestLabel(const Eigen::Vector3d& n)
{
  int axis = 0;
  for (int d = 1; d < 3; ++d)
  {
    if (std::abs(n[d]) > std::abs(n[axis]))
    {
      axis = d;
    }
  }
  return MakeLabel(axis, n[axis] >= 0 ? 1 : -1);
}

} // namespace polycube
