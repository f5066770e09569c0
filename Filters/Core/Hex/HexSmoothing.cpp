#include "HexSmoothing.h"

#include "HexSmoother.h"

namespace polycube
{

void HexSmoothing::Smooth(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
  HexSmoothingResult* result) const
{
  HexSmoother smoother(*this, this->progress, inversionRepairRings, mesh, surface, labels);
  const HexSmoothingResult info = smoother.Run();
  if (result) *result = info;
}

void HexSmoothing::SmoothCorners(HexMesh& mesh, const TriangleMesh& surface, const std::vector<int>& labels,
  HexSmoothingResult* result) const
{
  HexSmoother smoother(*this, this->progress, inversionRepairRings, mesh, surface, labels);
  const HexSmoothingResult info = smoother.RunCornerPass();
  if (!result) return;
  // Only the corner pass's figures: the rest of `result` stays that of the smoothing before.
  result->cornerPassSweeps = info.cornerPassSweeps;
  result->cornerPassMoves = info.cornerPassMoves;
  result->movedCorners = info.movedCorners;
  result->minimumAfter = info.minimumAfter;
  result->meanAfter = info.meanAfter;
}

} // namespace polycube
