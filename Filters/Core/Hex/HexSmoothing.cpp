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

} // namespace polycube
