// Union-find (disjoint sets) over element indices: the mesh checks count connected components
// with it, the realisability checks group vertices into the planes of a polycube.
#pragma once

#include <vector>

namespace polycube
{

/// The representative of i's set, halving the path on the way (parent[r] == r for a root).
inline int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

} // namespace polycube
