// SimplexKeys: 64-bit keys of unordered vertex pairs and triples, for the hash maps that match
// tet edges and faces to surface edges and triangles.
#pragma once

#include <cstdint>
#include <utility>

namespace polycube
{

/// Key of the unordered vertex pair {a, b} (32 bits per index).
inline uint64_t EdgeKey(int a, int b)
{
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | static_cast<uint64_t>(b);
}

/// Key of the unordered vertex triple {a, b, c}; 21 bits per index, so every index must be
/// below 2^21 (the callers check the number of surface points).
inline uint64_t FaceKey(int a, int b, int c)
{
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 42) | (static_cast<uint64_t>(b) << 21) | static_cast<uint64_t>(c);
}

} // namespace polycube
