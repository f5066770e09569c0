#include "HexMesh.h"

#include <algorithm>

namespace polycube
{

constexpr int HexMesh::FaceCorners[6][4];
constexpr int HexMesh::EdgeCorners[12][2];

std::vector<Quad> HexMesh::BoundaryQuads(std::vector<int>* boundaryHex, int* interior, int* overused) const
{
  struct Face
  {
    Quad key; // sorted vertex ids
    int hex;
    int face;
  };
  std::vector<Face> faces;
  faces.reserve(6 * this->hexes.size());
  for (int h = 0; h < this->NumberOfHexes(); ++h)
  {
    for (int f = 0; f < 6; ++f)
    {
      Face face;
      for (int k = 0; k < 4; ++k)
      {
        face.key[k] = this->hexes[h][FaceCorners[f][k]];
      }
      std::sort(face.key.begin(), face.key.end());
      face.hex = h;
      face.face = f;
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key; });
  std::vector<Quad> out;
  if (boundaryHex)
  {
    boundaryHex->clear();
  }
  int twice = 0, more = 0;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key)
    {
      ++j;
    }
    if (j - i == 1)
    {
      Quad q;
      for (int k = 0; k < 4; ++k)
      {
        q[k] = this->hexes[faces[i].hex][FaceCorners[faces[i].face][k]];
      }
      out.push_back(q);
      if (boundaryHex)
      {
        boundaryHex->push_back(faces[i].hex);
      }
    }
    else if (j - i == 2)
    {
      ++twice;
    }
    else
    {
      ++more;
    }
    i = j;
  }
  if (interior)
  {
    *interior = twice;
  }
  if (overused)
  {
    *overused = more;
  }
  return out;
}

} // namespace polycube
