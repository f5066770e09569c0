#include "FacingAwayRepair.h"

#include "Labels.h"
#include "RealisabilityChecker.h"
#include "ValidityChecker.h"

#include <algorithm>
#include <array>

namespace polycube
{

int FacingAwayRepair::Repair(const TriangleMesh& mesh, std::vector<int>& labels, FacingAwayRepairResult* result) const
{
  FacingAwayRepairResult info;
  const int nt = mesh.NumberOfTriangles();
  auto facesAway = [&](int t, const std::vector<int>& l) { return mesh.TriangleNormal(t).dot(LabelDirection(l[t])) < 0.0; };
  std::vector<int> cluster(nt, -1);
  std::vector<std::vector<int>> clusters;
  for (int s = 0; s < nt; ++s)
  {
    info.facingAwayBefore += facesAway(s, labels);
    if (cluster[s] >= 0 || !facesAway(s, labels))
    {
      continue;
    }
    std::vector<int> members = { s };
    cluster[s] = static_cast<int>(clusters.size());
    for (size_t i = 0; i < members.size(); ++i)
    {
      for (int n : mesh.TriangleNeighbors(members[i]))
      {
        if (n >= 0 && cluster[n] < 0 && facesAway(n, labels))
        {
          cluster[n] = cluster[s];
          members.push_back(n);
        }
      }
    }
    clusters.push_back(std::move(members));
  }
  ValidityChecker validity;
  RealisabilityChecker realisability;
  realisability.SetReportTurningBoundaries(true);
  int turning = realisability.Evaluate(mesh, labels).turningBoundaries;
  const std::vector<int> original = labels;
  for (const std::vector<int>& members : clusters)
  {
    if (static_cast<int>(members.size()) < this->minimumClusterSize)
    {
      continue;
    }
    ++info.clusters;
    std::array<int, 6> votes{};
    for (int t : members)
    {
      ++votes[ClosestLabel(mesh.TriangleNormal(t))];
    }
    const int label = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    std::vector<char> inRegion(nt, 0);
    std::vector<int> region = members, front = members;
    for (int t : members)
    {
      inRegion[t] = 1;
    }
    for (int rings = 0; rings <= this->maximumRings; ++rings)
    {
      if (rings > 0)
      {
        std::vector<int> next;
        for (int t : front)
        {
          for (int n : mesh.TriangleNeighbors(t))
          {
            if (n >= 0 && !inRegion[n] && labels[n] == labels[t])
            {
              inRegion[n] = 1;
              next.push_back(n);
            }
          }
        }
        if (next.empty())
        {
          break;
        }
        region.insert(region.end(), next.begin(), next.end());
        front = std::move(next);
      }
      std::vector<int> trial = labels;
      for (int t : region)
      {
        trial[t] = label;
      }
      const ValidityReport& v = validity.Evaluate(mesh, trial);
      if (!(this->enhancedValidity ? v.enhancedValid : v.traditionalValid))
      {
        continue;
      }
      const RealisabilityReport& r = realisability.Evaluate(mesh, trial);
      if (!r.IsRealisable() || r.turningBoundaries > turning)
      {
        continue;
      }
      turning = r.turningBoundaries;
      labels = std::move(trial);
      ++info.repaired;
      break;
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    info.changedTriangles += labels[t] != original[t];
    info.facingAwayAfter += facesAway(t, labels);
  }
  if (result)
  {
    *result = info;
  }
  return info.repaired;
}

} // namespace polycube
