// LocalGraphCut on exact polycubes: a scrambled band is restored, energies never rise, forced and
// forbidden labels are obeyed, triangles outside the band are untouched; on the whole surface it
// evaluates the initial labeling's energy.
#include "InitialLabeling.h"
#include "Labels.h"
#include "LocalGraphCut.h"
#include "PolycubeGenerator.h"

#include <gtest/gtest.h>

#include <random>

using namespace polycube;

namespace
{
polycube::testing::ExactPolycube LShape()
{
  polycube::testing::ExactPolycube shape;
  EXPECT_TRUE(polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::LShape(), 3, shape));
  return shape;
}
} // namespace

TEST(LocalGraphCut, RestoresAScrambledBandOfAnExactPolycube)
{
  const polycube::testing::ExactPolycube shape = LShape();
  const LocalGraphCut cut(shape.mesh, LocalGraphCut::Options());
  LocalGraphCut::Scratch scratch;
  std::mt19937 rng(7);
  const int nt = shape.mesh.NumberOfTriangles();
  for (int trial = 0; trial < 10; ++trial)
  {
    // A window of a quarter of the triangles, labels scrambled.
    std::vector<int> band;
    const int begin = static_cast<int>(rng() % nt);
    for (int i = 0; i < nt / 4; ++i)
    {
      band.push_back((begin + i) % nt);
    }
    std::vector<int> labels = shape.labels;
    for (int t : band)
    {
      labels[t] = static_cast<int>(rng() % NumberOfLabels);
    }
    const double before = cut.BandEnergy(labels, band, {}, 1.0, scratch);
    cut.Solve(labels, band, 0x3Fu, {}, 1.0, scratch);
    const double after = cut.BandEnergy(labels, band, {}, 1.0, scratch);
    EXPECT_LE(after, before);
    EXPECT_EQ(labels, shape.labels) << "trial " << trial;
    EXPECT_NEAR(after, cut.BandEnergy(shape.labels, band, {}, 1.0, scratch), 1e-9);
  }
}

TEST(LocalGraphCut, ForcedAndForbiddenLabelsAreObeyed)
{
  const polycube::testing::ExactPolycube shape = LShape();
  LocalGraphCut::Options options;
  options.oppositePenalty = 4.0;
  const LocalGraphCut cut(shape.mesh, options);
  LocalGraphCut::Scratch scratch;
  const int nt = shape.mesh.NumberOfTriangles();
  std::vector<int> band(nt / 2);
  for (int i = 0; i < nt / 2; ++i)
  {
    band[i] = 2 * i;
  }
  // Forbid every triangle's own label on the band: each must move, and to a label other than
  // its own; triangles off the band keep theirs.
  std::vector<unsigned char> forbidden(band.size());
  for (size_t i = 0; i < band.size(); ++i)
  {
    forbidden[i] = static_cast<unsigned char>(1u << shape.labels[band[i]]);
  }
  std::vector<int> labels = shape.labels;
  const double before = cut.BandEnergy(labels, band, forbidden, 1.0, scratch);
  const int changed = cut.Solve(labels, band, 0x3Fu, forbidden, 1.0, scratch);
  EXPECT_EQ(changed, static_cast<int>(band.size()));
  EXPECT_LT(cut.BandEnergy(labels, band, forbidden, 1.0, scratch), before);
  for (size_t i = 0; i < band.size(); ++i)
  {
    EXPECT_NE(labels[band[i]], shape.labels[band[i]]);
  }
  for (int t = 1; t < nt; t += 2)
  {
    EXPECT_EQ(labels[t], shape.labels[t]);
  }
  // Force +Y on a band: all of it takes +Y even where the normal disagrees.
  std::vector<unsigned char> onlyPlusY(band.size(), static_cast<unsigned char>(0x3Fu & ~(1u << 2)));
  labels = shape.labels;
  cut.Solve(labels, band, 0x3Fu, onlyPlusY, 1.0, scratch);
  for (int t : band)
  {
    EXPECT_EQ(labels[t], 2);
  }
  // A label outside the mask is never introduced.
  labels = shape.labels;
  std::vector<int> all(nt);
  for (int t = 0; t < nt; ++t)
  {
    all[t] = t;
    labels[t] = (labels[t] == 4) ? 0 : labels[t]; // the +Z faces now +X
  }
  cut.Solve(labels, all, 0x3Fu & ~(1u << 4), {}, 1.0, scratch);
  for (int t = 0; t < nt; ++t)
  {
    EXPECT_NE(labels[t], 4);
  }
}

TEST(LocalGraphCut, WholeSurfaceBandEnergyIsTheInitialLabelingEnergy)
{
  const polycube::testing::ExactPolycube shape = LShape();
  const int nt = shape.mesh.NumberOfTriangles();
  std::vector<int> all(nt);
  for (int t = 0; t < nt; ++t)
  {
    all[t] = t;
  }
  std::mt19937 rng(3);
  for (const auto& weights : { std::make_pair(3.0, 1.0), std::make_pair(0.5, 2.5) })
  {
    LabelingOptions labelingOptions;
    labelingOptions.fidelity = weights.first;
    labelingOptions.compactness = weights.second;
    LocalGraphCut::Options cutOptions;
    cutOptions.fidelity = weights.first;
    cutOptions.compactness = weights.second;
    const LocalGraphCut cut(shape.mesh, cutOptions);
    LocalGraphCut::Scratch scratch;
    std::vector<int> labels = shape.labels;
    for (int t = 0; t < nt; t += 3)
    {
      labels[t] = static_cast<int>(rng() % NumberOfLabels);
    }
    // One label everywhere: data terms only.
    for (int l = 0; l < NumberOfLabels; ++l)
    {
      const std::vector<int> uniform(nt, l);
      double data = 0, smoothness = 0;
      InitialLabeling::EvaluateEnergy(shape.mesh, labelingOptions, uniform, data, smoothness);
      EXPECT_EQ(smoothness, 0.0);
      EXPECT_NEAR(data, cut.BandEnergy(uniform, all, {}, 1.0, scratch), 1e-12 * data);
    }
    double data = 0, smoothness = 0;
    InitialLabeling::EvaluateEnergy(shape.mesh, labelingOptions, labels, data, smoothness);
    EXPECT_GT(smoothness, 0.0);
    EXPECT_NEAR(data + smoothness, cut.BandEnergy(labels, all, {}, 1.0, scratch), 1e-12 * (data + smoothness));
  }
}
