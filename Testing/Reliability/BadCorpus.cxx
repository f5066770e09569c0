#include "BadCorpus.h"

#include "Labels.h"
#include "PolycubeGenerator.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <unordered_map>
#include <sstream>
#include <stdexcept>

namespace polycube_reliability
{
namespace
{

using Points = std::vector<std::array<double, 3>>;
using Cells = std::vector<std::vector<vtkIdType>>;

struct Shape
{
  Points points;
  Cells polys;
};

// The unit cube, 2 x 2 squares per face: 48 triangles, an exact polycube (8 V3 corners).
Shape Cube()
{
  polycube::testing::ExactPolycube cube;
  std::string reason;
  if (!polycube::testing::MakeVoxelPolycube(polycube::testing::shapes::Cube(1), 2, cube, &reason))
  {
    throw std::runtime_error("cube generation failed: " + reason);
  }
  Shape s;
  for (const polycube::Vec3& p : cube.mesh.Points())
  {
    s.points.push_back({ p.x(), p.y(), p.z() });
  }
  for (const polycube::Triangle& t : cube.mesh.Triangles())
  {
    s.polys.push_back({ t[0], t[1], t[2] });
  }
  return s;
}

// A tetrahedron with outward triangles, shifted by `offset` along x; its points are appended.
void AddTetrahedron(Shape& s, double offset)
{
  const vtkIdType b = static_cast<vtkIdType>(s.points.size());
  s.points.push_back({ offset, 0, 0 });
  s.points.push_back({ offset + 1, 0, 0 });
  s.points.push_back({ offset, 1, 0 });
  s.points.push_back({ offset, 0, 1 });
  s.polys.push_back({ b + 0, b + 2, b + 1 });
  s.polys.push_back({ b + 0, b + 1, b + 3 });
  s.polys.push_back({ b + 0, b + 3, b + 2 });
  s.polys.push_back({ b + 1, b + 2, b + 3 });
}

// Closest-axis label of a polygon's Newell normal (0 when the normal is zero or not finite).
int PolygonLabel(const Points& points, const std::vector<vtkIdType>& cell)
{
  polycube::Vec3 n(0, 0, 0);
  const vtkIdType np = static_cast<vtkIdType>(points.size());
  for (size_t i = 0; i < cell.size(); ++i)
  {
    const vtkIdType a = cell[i], b = cell[(i + 1) % cell.size()];
    if (a < 0 || b < 0 || a >= np || b >= np)
    {
      return 0;
    }
    const auto& p = points[a];
    const auto& q = points[b];
    n += polycube::Vec3((p[1] - q[1]) * (p[2] + q[2]), (p[2] - q[2]) * (p[0] + q[0]), (p[0] - q[0]) * (p[1] + q[1]));
  }
  return n.allFinite() && n.squaredNorm() > 0 ? polycube::ClosestLabel(n) : 0;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Shape& s, bool withLabels = true)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : s.points)
  {
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  data->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  for (const auto& cell : s.polys)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
  }
  data->SetPolys(polys);
  if (withLabels)
  {
    vtkNew<vtkIntArray> labels;
    labels->SetName("PolycubeLabel");
    for (const auto& cell : s.polys)
    {
      labels->InsertNextValue(PolygonLabel(s.points, cell));
    }
    data->GetCellData()->AddArray(labels);
  }
  return data;
}

Shape Scaled(Shape s, double scale, double offset)
{
  for (auto& p : s.points)
  {
    for (double& c : p)
    {
      c = c * scale + offset;
    }
  }
  return s;
}

// The cube with a cavity: a cube of a third of its size at its centre, facing into the cavity
// when `intoCavity`, else outward like the outer shell (which the filters repair).
Shape CubeWithCavity(bool intoCavity)
{
  Shape s = Cube();
  double lo = s.points.front()[0];
  double hi = lo;
  for (const auto& p : s.points)
  {
    lo = std::min(lo, p[0]);
    hi = std::max(hi, p[0]);
  }
  const Shape inner = Scaled(Cube(), 1.0 / 3.0, lo + (hi - lo) / 3.0 - lo / 3.0);
  const vtkIdType base = static_cast<vtkIdType>(s.points.size());
  s.points.insert(s.points.end(), inner.points.begin(), inner.points.end());
  for (auto cell : inner.polys)
  {
    for (vtkIdType& id : cell)
    {
      id += base;
    }
    if (intoCavity)
    {
      std::swap(cell[1], cell[2]);
    }
    s.polys.push_back(cell);
  }
  return s;
}

// Replaces the label array of the cube by `array` (named PolycubeLabel).
vtkSmartPointer<vtkPolyData> CubeWithLabelArray(vtkAbstractArray* array)
{
  vtkSmartPointer<vtkPolyData> data = ToPolyData(Cube());
  data->GetCellData()->RemoveArray("PolycubeLabel");
  array->SetName("PolycubeLabel");
  data->GetCellData()->AddArray(array);
  return data;
}

// The cube's exact labels converted to a double array (then edited by the caller).
vtkSmartPointer<vtkDoubleArray> CubeLabelsAsDouble()
{
  vtkSmartPointer<vtkPolyData> cube = ToPolyData(Cube());
  vtkDataArray* labels = cube->GetCellData()->GetArray("PolycubeLabel");
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetNumberOfTuples(labels->GetNumberOfTuples());
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i, labels->GetTuple1(i));
  }
  return values;
}

using Builder = std::function<vtkSmartPointer<vtkPolyData>()>;

const std::vector<std::pair<std::string, Builder>>& Builders()
{
  static const std::vector<std::pair<std::string, Builder>> builders = {
    { "cube", [] { return ToPolyData(Cube()); } },
    { "empty",
      [] {
        // Zero points and zero cells, but both present (VTK's XML reader refuses a file
        // without a Points element).
        Shape s;
        return ToPolyData(s);
      } },
    { "no_points",
      [] {
        Shape s;
        s.polys = { { 0, 1, 2 } };
        return ToPolyData(s);
      } },
    { "one_triangle",
      [] {
        Shape s;
        s.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
        s.polys = { { 0, 1, 2 } };
        return ToPolyData(s);
      } },
    { "open_surface",
      [] {
        Shape s = Cube();
        s.polys.pop_back();
        return ToPolyData(s);
      } },
    { "nonmanifold_edge",
      [] {
        // Two tetrahedra sharing edge 0-1: that edge has four triangles.
        Shape s;
        AddTetrahedron(s, 0);
        s.points.push_back({ 0, -1, 0 });
        s.points.push_back({ 0, 0, -1 });
        s.polys.push_back({ 0, 1, 4 });
        s.polys.push_back({ 0, 5, 1 });
        s.polys.push_back({ 0, 4, 5 });
        s.polys.push_back({ 1, 5, 4 });
        return ToPolyData(s);
      } },
    { "pinched_vertex",
      [] {
        // Two tetrahedra sharing only vertex 0.
        Shape s;
        AddTetrahedron(s, 0);
        s.points.push_back({ -1, 0, 0 });
        s.points.push_back({ 0, -1, 0 });
        s.points.push_back({ 0, 0, -1 });
        s.polys.push_back({ 0, 4, 5 });
        s.polys.push_back({ 0, 6, 4 });
        s.polys.push_back({ 0, 5, 6 });
        s.polys.push_back({ 4, 6, 5 });
        return ToPolyData(s);
      } },
    { "two_components",
      [] {
        Shape s;
        AddTetrahedron(s, 0);
        AddTetrahedron(s, 3);
        return ToPolyData(s);
      } },
    { "cube_with_cavity", [] { return ToPolyData(CubeWithCavity(true)); } },
    { "cube_with_misoriented_cavity",
      [] {
        // Labels of the repaired surface: the cavity's triangles face into the cavity.
        vtkSmartPointer<vtkPolyData> repaired = ToPolyData(CubeWithCavity(true));
        vtkSmartPointer<vtkPolyData> data = ToPolyData(CubeWithCavity(false), false);
        data->GetCellData()->AddArray(repaired->GetCellData()->GetArray("PolycubeLabel"));
        return data;
      } },
    { "duplicate_triangle",
      [] {
        Shape s = Cube();
        s.polys.push_back(s.polys.front());
        return ToPolyData(s);
      } },
    { "degenerate_zero_area",
      [] {
        // A tetrahedron whose edge 0-1 is split by point 4 on one side only; the zero-area
        // triangle (0, 4, 1) closes the gap, so the surface stays closed and manifold.
        Shape s;
        AddTetrahedron(s, 0);
        s.points.push_back({ 0.5, 0, 0 });
        s.polys[1] = { 0, 4, 3 };
        s.polys.push_back({ 4, 1, 3 });
        s.polys.push_back({ 0, 1, 4 });
        return ToPolyData(s);
      } },
    { "degenerate_repeated_vertex",
      [] {
        Shape s = Cube();
        const auto first = s.polys.front();
        s.polys.push_back({ first[0], first[0], first[1] });
        return ToPolyData(s);
      } },
    { "zero_volume",
      [] {
        // An octahedron whose two apexes coincide: closed and manifold, but its two halves
        // lie on top of each other (found by FuzzMeshValidation).
        Shape s;
        s.points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0.75, 1.25, 0 }, { 0, 0, 1 }, { 0, 0, -1 }, { 0, 0, -1 } };
        s.polys = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
          { 0, 3, 5 } };
        return ToPolyData(s);
      } },
    { "nan_point",
      [] {
        Shape s = Cube();
        s.points[0][0] = std::numeric_limits<double>::quiet_NaN();
        return ToPolyData(s);
      } },
    { "inf_points",
      [] {
        Shape s = Cube();
        s.points[0][1] = std::numeric_limits<double>::infinity();
        s.points[1][2] = -std::numeric_limits<double>::infinity();
        return ToPolyData(s);
      } },
    { "nan_points_open",
      [] {
        // NaN coordinates on an open surface: the coincident-point search sorts the points.
        Shape s = Cube();
        s.polys.pop_back();
        for (size_t i = 0; i < s.points.size(); i += 3)
        {
          s.points[i][i % 2] = std::numeric_limits<double>::quiet_NaN();
        }
        return ToPolyData(s);
      } },
    { "coordinates_1e12", [] { return ToPolyData(Scaled(Cube(), 1e12, 3e12)); } },
    { "coordinates_1e-12", [] { return ToPolyData(Scaled(Cube(), 1e-12, 5e-12)); } },
    { "quads",
      [] {
        Shape s;
        s.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 },
          { 0, 1, 1 } };
        s.polys = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };
        return ToPolyData(s);
      } },
    { "polygons",
      [] {
        // A hexagonal prism: two hexagons and six quads.
        Shape s;
        for (int z = 0; z < 2; ++z)
        {
          for (int i = 0; i < 6; ++i)
          {
            s.points.push_back({ std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), double(z) });
          }
        }
        s.polys.push_back({ 5, 4, 3, 2, 1, 0 });
        s.polys.push_back({ 6, 7, 8, 9, 10, 11 });
        for (int i = 0; i < 6; ++i)
        {
          const int j = (i + 1) % 6;
          s.polys.push_back({ i, j, j + 6, i + 6 });
        }
        return ToPolyData(s);
      } },
    { "lines_and_vertices",
      [] {
        vtkSmartPointer<vtkPolyData> data = ToPolyData(Cube());
        vtkNew<vtkCellArray> lines;
        const vtkIdType l0[2] = { 0, 1 }, l1[3] = { 1, 2, 3 };
        lines->InsertNextCell(2, l0);
        lines->InsertNextCell(3, l1);
        vtkNew<vtkCellArray> verts;
        for (vtkIdType v = 0; v < 3; ++v)
        {
          verts->InsertNextCell(1, &v);
        }
        data->SetLines(lines);
        data->SetVerts(verts);
        // One label per cell, in VTK's cell order (vertices, lines, then polygons).
        vtkDataArray* polyLabels = data->GetCellData()->GetArray("PolycubeLabel");
        vtkNew<vtkIntArray> labels;
        labels->SetName("PolycubeLabel");
        for (int i = 0; i < 5; ++i)
        {
          labels->InsertNextValue(0);
        }
        for (vtkIdType i = 0; i < polyLabels->GetNumberOfTuples(); ++i)
        {
          labels->InsertNextValue(static_cast<int>(polyLabels->GetTuple1(i)));
        }
        data->GetCellData()->AddArray(labels);
        return data;
      } },
    { "inverted",
      [] {
        Shape s = Cube();
        vtkSmartPointer<vtkPolyData> outward = ToPolyData(s);
        for (auto& cell : s.polys)
        {
          std::swap(cell[1], cell[2]);
        }
        // Keep the outward labels: the filters flip the surface back and the labels with it.
        vtkSmartPointer<vtkPolyData> data = ToPolyData(s, false);
        data->GetCellData()->AddArray(outward->GetCellData()->GetArray("PolycubeLabel"));
        return data;
      } },
    { "inconsistent_orientation",
      [] {
        Shape s = Cube();
        vtkSmartPointer<vtkPolyData> outward = ToPolyData(s);
        for (size_t t = 0; t < s.polys.size(); t += 7)
        {
          std::swap(s.polys[t][1], s.polys[t][2]);
        }
        vtkSmartPointer<vtkPolyData> data = ToPolyData(s, false);
        data->GetCellData()->AddArray(outward->GetCellData()->GetArray("PolycubeLabel"));
        return data;
      } },
    { "index_out_of_range",
      [] {
        Shape s = Cube();
        s.polys[3][1] = static_cast<vtkIdType>(s.points.size()) + 10;
        s.polys[5][2] = -1;
        return ToPolyData(s);
      } },
    { "index_wraps_32bit",
      [] {
        // 2^32 + 1 would become point 1 if truncated to int.
        Shape s = Cube();
        s.polys[3][1] = (vtkIdType(1) << 32) + 1;
        return ToPolyData(s);
      } },
    { "labels_missing", [] { return ToPolyData(Cube(), false); } },
    { "labels_float_fraction",
      [] {
        vtkSmartPointer<vtkDoubleArray> d = CubeLabelsAsDouble();
        vtkNew<vtkFloatArray> f;
        f->SetNumberOfTuples(d->GetNumberOfTuples());
        for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
        {
          f->SetValue(i, static_cast<float>(d->GetValue(i)) + (i < 3 ? 0.5f : 0.0f));
        }
        return CubeWithLabelArray(f);
      } },
    { "labels_two_components",
      [] {
        vtkNew<vtkIntArray> a;
        a->SetNumberOfComponents(2);
        a->SetNumberOfTuples(48);
        a->Fill(0);
        return CubeWithLabelArray(a);
      } },
    { "labels_string",
      [] {
        vtkNew<vtkStringArray> a;
        for (int i = 0; i < 48; ++i)
        {
          a->InsertNextValue("+X");
        }
        return CubeWithLabelArray(a);
      } },
    { "labels_out_of_range",
      [] {
        vtkSmartPointer<vtkDoubleArray> d = CubeLabelsAsDouble();
        d->SetValue(0, 6);
        d->SetValue(1, -1);
        return CubeWithLabelArray(d);
      } },
    { "labels_huge",
      [] {
        // Beyond int: must be reported as out of range, not converted.
        vtkSmartPointer<vtkDoubleArray> d = CubeLabelsAsDouble();
        d->SetValue(0, 1e20);
        d->SetValue(1, -1e20);
        d->SetValue(2, 4294967296.0 + 2);
        return CubeWithLabelArray(d);
      } },
    { "labels_nan",
      [] {
        vtkSmartPointer<vtkDoubleArray> d = CubeLabelsAsDouble();
        d->SetValue(0, std::numeric_limits<double>::quiet_NaN());
        return CubeWithLabelArray(d);
      } },
    { "labels_wrong_length",
      [] {
        vtkSmartPointer<vtkDoubleArray> d = CubeLabelsAsDouble();
        d->SetNumberOfTuples(47);
        return CubeWithLabelArray(d);
      } },
    { "labels_double_whole", [] { return CubeWithLabelArray(CubeLabelsAsDouble()); } },
    { "labels_invalid_polycube",
      [] {
        vtkNew<vtkIntArray> a;
        a->SetNumberOfTuples(48);
        a->Fill(0);
        return CubeWithLabelArray(a);
      } },
  };
  return builders;
}

std::uint64_t Mix(std::uint64_t hash, const void* bytes, size_t size)
{
  const auto* p = static_cast<const unsigned char*>(bytes);
  for (size_t i = 0; i < size; ++i)
  {
    hash = (hash ^ p[i]) * 1099511628211ull; // FNV-1a
  }
  return hash;
}

std::uint64_t MixCells(std::uint64_t hash, vtkCellArray* cells)
{
  if (!cells)
  {
    return Mix(hash, "none", 4);
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
  {
    hash = Mix(hash, &npts, sizeof(npts));
    hash = Mix(hash, pts, sizeof(vtkIdType) * static_cast<size_t>(npts));
  }
  return hash;
}

std::uint64_t MixArrays(std::uint64_t hash, vtkFieldData* fields, int& count)
{
  count += fields->GetNumberOfArrays();
  for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(a);
    const std::string name = array->GetName() ? array->GetName() : "";
    hash = Mix(hash, name.data(), name.size());
    const int type = array->GetDataType();
    const int components = array->GetNumberOfComponents();
    const vtkIdType values = array->GetNumberOfValues();
    hash = Mix(hash, &type, sizeof(type));
    hash = Mix(hash, &components, sizeof(components));
    hash = Mix(hash, &values, sizeof(values));
    if (auto* strings = vtkStringArray::SafeDownCast(array))
    {
      for (vtkIdType i = 0; i < values; ++i)
      {
        const std::string& s = strings->GetValue(i);
        hash = Mix(hash, s.data(), s.size() + 1);
      }
    }
    else if (auto* numbers = vtkDataArray::SafeDownCast(array))
    {
      hash = Mix(hash, numbers->GetVoidPointer(0), static_cast<size_t>(values) * numbers->GetDataTypeSize());
    }
  }
  return hash;
}

} // namespace

std::vector<CorpusRow> ReadCorpusTable(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  auto trim = [](std::string s) {
    const size_t b = s.find_first_not_of(" \t");
    const size_t e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  std::vector<CorpusRow> rows;
  std::string line;
  while (std::getline(in, line))
  {
    if (trim(line).empty() || trim(line)[0] == '#')
    {
      continue;
    }
    std::vector<std::string> columns;
    std::stringstream stream(line);
    std::string column;
    while (std::getline(stream, column, '|'))
    {
      columns.push_back(trim(column));
    }
    if (columns.size() == 4)
    {
      columns.emplace_back();
    }
    if (columns.size() != 5 || columns[3].empty() ||
      (columns[2] != "both" && columns[2] != "filter" && columns[2] != "cli"))
    {
      throw std::runtime_error("malformed table line: " + line);
    }
    rows.push_back({ columns[0], columns[1], columns[2], std::stoi(columns[3]), columns[4] });
  }
  return rows;
}

std::vector<std::string> CorpusCaseNames()
{
  std::vector<std::string> names;
  for (const auto& b : Builders())
  {
    names.push_back(b.first);
  }
  return names;
}

vtkSmartPointer<vtkPolyData> MakeCorpusCase(const std::string& name)
{
  for (const auto& b : Builders())
  {
    if (b.first == name)
    {
      return b.second();
    }
  }
  return nullptr;
}

std::vector<std::pair<std::string, std::string>> CorpusRawFiles()
{
  std::string noise;
  std::uint32_t state = 12345;
  for (int i = 0; i < 4096; ++i)
  {
    state = state * 1664525u + 1013904223u;
    noise += static_cast<char>(state >> 24);
  }
  // Binary STL: 80-byte header, a triangle count claiming far more than the file holds, and
  // one 50-byte record.
  std::string stl(80, ' ');
  const std::uint32_t claimed = 100000000u;
  stl.append(reinterpret_cast<const char*>(&claimed), 4);
  stl.append(50, '\0');
  return {
    { "garbage.obj", noise },
    { "garbage.vtp", noise },
    { "truncated.stl", stl },
    { "empty_file.obj", "" },
    { "empty_file.vtp", "" },
    { "obj_bad_indices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\nf -7 1 2\nf 1 2 3\n" },
  };
}

vtkSmartPointer<vtkPolyData> MakeSubdividedSphere(int subdivisions)
{
  const int s = subdivisions;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  // Lattice point -> id, so that the faces share their edge points.
  std::unordered_map<long long, vtkIdType> ids;
  ids.reserve(static_cast<size_t>(6 * (s + 1) * (s + 1)));
  auto id = [&](int i, int j, int k) {
    const long long key = (static_cast<long long>(i) * (s + 1) + j) * (s + 1) + k;
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    polycube::Vec3 p(2.0 * i / s - 1, 2.0 * j / s - 1, 2.0 * k / s - 1);
    p.normalize();
    const vtkIdType n = points->InsertNextPoint(p.x(), p.y(), p.z());
    ids.emplace(key, n);
    return n;
  };
  // Each face: axis a fixed at 0 or s; (u, v) spans the other two axes, ordered so that the
  // squares are counter-clockwise seen from outside.
  for (int a = 0; a < 3; ++a)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      for (int i = 0; i < s; ++i)
      {
        for (int j = 0; j < s; ++j)
        {
          vtkIdType q[4];
          const int corners[4][2] = { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> l{};
            l[a] = side * s;
            l[u] = corners[c][0];
            l[v] = corners[c][1];
            q[c] = id(l[0], l[1], l[2]);
          }
          if (side == 0)
          {
            std::swap(q[1], q[3]);
          }
          const vtkIdType t0[3] = { q[0], q[1], q[2] }, t1[3] = { q[0], q[2], q[3] };
          polys->InsertNextCell(3, t0);
          polys->InsertNextCell(3, t1);
        }
      }
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

InputFingerprint Fingerprint(vtkPolyData* data)
{
  InputFingerprint f;
  std::uint64_t hash = 1469598103934665603ull;
  const vtkIdType np = data->GetNumberOfPoints();
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    hash = Mix(hash, p, sizeof(p));
  }
  hash = MixCells(hash, data->GetVerts());
  hash = MixCells(hash, data->GetLines());
  hash = MixCells(hash, data->GetPolys());
  hash = MixCells(hash, data->GetStrips());
  hash = MixArrays(hash, data->GetPointData(), f.numberOfArrays);
  hash = MixArrays(hash, data->GetCellData(), f.numberOfArrays);
  hash = MixArrays(hash, data->GetFieldData(), f.numberOfArrays);
  f.contentHash = hash;
  f.numberOfCells = data->GetNumberOfCells();
  f.mtime = data->GetMTime();
  return f;
}

} // namespace polycube_reliability
