// AxisFrame: the frame in which a polycube fits a surface best. On an exact polycube turned by a
// known rotation the frame found turns it back onto its axes (up to a rotation of the cube);
// an aligned or nearly aligned surface keeps its frame.
#include "AxisFrame.h"
#include "PolycubeGenerator.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace polycube
{
namespace
{

TriangleMesh LShape()
{
  testing::ExactPolycube polycube;
  std::string why;
  EXPECT_TRUE(testing::MakeVoxelPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, 2, polycube, &why))
    << why;
  return polycube.mesh;
}

TriangleMesh Turned(TriangleMesh mesh, const Eigen::Matrix3d& rotation)
{
  TurnPoints(rotation, mesh.MutablePoints());
  return mesh;
}

Eigen::Matrix3d Rotation(double degrees, const Eigen::Vector3d& axis)
{
  return Eigen::AngleAxisd(degrees * 3.14159265358979323846 / 180.0, axis.normalized()).toRotationMatrix();
}

// How far a matrix is from a signed permutation (a rotation of the cube): 0 when it is one.
double DistanceToCubeRotation(const Eigen::Matrix3d& m)
{
  double distance = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) distance = std::max(distance, std::min(std::abs(m(i, j)), std::abs(1.0 - std::abs(m(i, j)))));
  return distance;
}

} // namespace

TEST(AxisFrame, AnAlignedPolycubeKeepsItsFrame)
{
  const AxisFrameResult frame = AxisFrame().Find(LShape());
  EXPECT_FALSE(frame.turned);
  EXPECT_TRUE(frame.rotation.isIdentity());
  EXPECT_NEAR(frame.givenEnergy, 1.0, 1e-12);
  EXPECT_NEAR(frame.bestEnergy, 1.0, 1e-12);
}

// Turned by 37 degrees about a skew axis, the polycube is turned back onto its axes, with the
// rotation closest to the identity among those that do it: the inverse of the turn itself.
TEST(AxisFrame, ATurnedPolycubeIsTurnedBackOntoItsAxes)
{
  const Eigen::Matrix3d turn = Rotation(37.0, Eigen::Vector3d(1.0, 2.0, 3.0));
  const TriangleMesh turned = Turned(LShape(), turn);
  const AxisFrameResult frame = AxisFrame().Find(turned);
  ASSERT_TRUE(frame.turned);
  EXPECT_GT(frame.givenEnergy, 1.2);
  EXPECT_NEAR(frame.bestEnergy, 1.0, 1e-6);
  EXPECT_NEAR(AxisFrame::Energy(turned, frame.rotation), frame.bestEnergy, 1e-12);
  EXPECT_LT(DistanceToCubeRotation(frame.rotation * turn), 1e-5);
  EXPECT_LT((frame.rotation * turn - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_NEAR(frame.angleDegrees, 37.0, 1e-3);
  EXPECT_NEAR((frame.rotation.transpose() * frame.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(frame.rotation.determinant(), 1.0, 1e-12);
}

// Beyond 45 degrees about an axis the closest rotation to the identity is the remainder: 60
// degrees about z is turned back by -30 (a quarter turn of the cube relabels the axes).
TEST(AxisFrame, TheTurnBackIsTheShortestOne)
{
  const TriangleMesh turned = Turned(LShape(), Rotation(60.0, Eigen::Vector3d::UnitZ()));
  const AxisFrameResult frame = AxisFrame().Find(turned);
  ASSERT_TRUE(frame.turned);
  EXPECT_NEAR(frame.angleDegrees, 30.0, 1e-3);
  EXPECT_NEAR(frame.bestEnergy, 1.0, 1e-6);
}

// A turn within the tolerance keeps the given frame: half a degree costs far less than 2 %.
TEST(AxisFrame, ASlightTurnKeepsTheGivenFrame)
{
  const TriangleMesh turned = Turned(LShape(), Rotation(0.5, Eigen::Vector3d(1.0, 1.0, 0.0)));
  const AxisFrameResult frame = AxisFrame().Find(turned);
  EXPECT_FALSE(frame.turned);
  EXPECT_TRUE(frame.rotation.isIdentity());
  EXPECT_LT(frame.bestEnergy, frame.givenEnergy);
  EXPECT_NEAR(frame.angleDegrees, 0.5, 1e-3);
  AxisFrame::Options strict;
  strict.keepTolerance = 0.0;
  EXPECT_TRUE(AxisFrame(strict).Find(turned).turned);
}

TEST(AxisFrame, IsDeterministicAndSafeOnEmptyInput)
{
  const TriangleMesh turned = Turned(LShape(), Rotation(20.0, Eigen::Vector3d(3.0, -1.0, 2.0)));
  const AxisFrameResult a = AxisFrame().Find(turned), b = AxisFrame().Find(turned);
  EXPECT_EQ(a.rotation, b.rotation);
  const AxisFrameResult empty = AxisFrame().Find(TriangleMesh());
  EXPECT_FALSE(empty.turned);
  EXPECT_EQ(empty.givenEnergy, 0.0);
}

} // namespace polycube
