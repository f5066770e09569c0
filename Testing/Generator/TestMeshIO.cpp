#include "TestMeshIO.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace polycube
{
namespace testing
{

bool ReadOBJ(const std::string& path, TriangleMesh& mesh)
{
  std::ifstream in(path);
  if (!in)
  {
    return false;
  }
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  std::string line;
  std::vector<int> face;
  while (std::getline(in, line))
  {
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v")
    {
      Vec3 p;
      ss >> p.x() >> p.y() >> p.z();
      points.push_back(p);
    }
    else if (tag == "f")
    {
      face.clear();
      std::string token;
      while (ss >> token)
      {
        int index = std::stoi(token.substr(0, token.find('/')));
        face.push_back(index > 0 ? index - 1 : static_cast<int>(points.size()) + index);
      }
      for (size_t k = 1; k + 1 < face.size(); ++k)
      {
        triangles.push_back({ face[0], face[k], face[k + 1] });
      }
    }
  }
  mesh.SetGeometry(std::move(points), std::move(triangles));
  mesh.BuildAdjacency();
  return true;
}

bool ReadSTL(const std::string& path, TriangleMesh& mesh)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Vec3> corners;
  bool binary = false;
  if (content.size() >= 84)
  {
    uint32_t count = 0;
    std::memcpy(&count, content.data() + 80, 4);
    binary = content.size() == 84 + 50 * static_cast<size_t>(count);
    if (binary)
    {
      for (uint32_t i = 0; i < count; ++i)
      {
        const char* record = content.data() + 84 + 50 * static_cast<size_t>(i) + 12;
        for (int c = 0; c < 3; ++c)
        {
          float xyz[3];
          std::memcpy(xyz, record + 12 * c, 12);
          corners.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
      }
    }
  }
  if (!binary)
  {
    std::istringstream ss(content);
    std::string word;
    while (ss >> word)
    {
      if (word == "vertex")
      {
        Vec3 p;
        ss >> p.x() >> p.y() >> p.z();
        corners.push_back(p);
      }
    }
  }
  std::map<std::array<double, 3>, int> index;
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  for (size_t i = 0; i + 2 < corners.size(); i += 3)
  {
    Triangle tri;
    for (int c = 0; c < 3; ++c)
    {
      const Vec3& p = corners[i + c];
      auto inserted = index.emplace(std::array<double, 3>{ p.x(), p.y(), p.z() }, static_cast<int>(points.size()));
      if (inserted.second)
      {
        points.push_back(p);
      }
      tri[c] = inserted.first->second;
    }
    triangles.push_back(tri);
  }
  mesh.SetGeometry(std::move(points), std::move(triangles));
  mesh.BuildAdjacency();
  return true;
}

bool ReadMesh(const std::string& path, TriangleMesh& mesh)
{
  const std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : std::string();
  if (ext == ".stl" || ext == ".STL")
  {
    return ReadSTL(path, mesh);
  }
  return ReadOBJ(path, mesh);
}

bool WriteOBJ(const std::string& path, const TriangleMesh& mesh)
{
  std::ofstream out(path);
  if (!out)
  {
    return false;
  }
  out.precision(17);
  for (const Vec3& p : mesh.Points())
  {
    out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for (const Triangle& t : mesh.Triangles())
  {
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  return static_cast<bool>(out);
}

} // namespace testing
} // namespace polycube
