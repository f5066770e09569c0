// polycube-make-bad-corpus OUTDIR: writes every case of the bad-input corpus as OUTDIR/NAME.vtp
// (NAME.vtk for the few the XML reader cannot read back),
// the triangle-and-polygon cases also as OUTDIR/NAME.obj, and the raw unreadable files.
// Run by ctest (fixture "bad_corpus") and by scripts/make-bad-corpus.sh.
#include "BadCorpus.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>

namespace
{

// OBJ with full double precision ("v", "f", "l", "p" records, 1-based).
bool WriteOBJ(vtkPolyData* data, const std::string& path)
{
  std::ofstream out(path);
  out.precision(17);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  auto write = [&out](vtkCellArray* cells, const char* record) {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      out << record;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        out << ' ' << pts[k] + 1;
      }
      out << '\n';
    }
  };
  write(data->GetVerts(), "p");
  write(data->GetLines(), "l");
  write(data->GetPolys(), "f");
  return static_cast<bool>(out);
}

} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: polycube-make-bad-corpus OUTDIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  // Geometry cases that OBJ can express exactly (no arrays, ids within the file).
  const std::set<std::string> objCases = { "cube", "one_triangle", "open_surface", "nonmanifold_edge",
    "pinched_vertex", "two_components", "duplicate_triangle", "degenerate_zero_area", "degenerate_repeated_vertex",
    "coordinates_1e12", "coordinates_1e-12", "quads", "polygons", "lines_and_vertices", "inverted",
    "inconsistent_orientation", "zero_volume", "cube_with_misoriented_cavity" };
  // Cases VTK's XML reader cannot read back (an infinite coordinate breaks the range key the
  // writer stores): written as binary legacy .vtk instead.
  const std::set<std::string> legacyCases = { "inf_points" };
  int written = 0;
  for (const std::string& name : polycube_reliability::CorpusCaseNames())
  {
    vtkSmartPointer<vtkPolyData> data = polycube_reliability::MakeCorpusCase(name);
    if (legacyCases.count(name))
    {
      vtkNew<vtkPolyDataWriter> legacy;
      legacy->SetInputData(data);
      legacy->SetFileName((dir + "/" + name + ".vtk").c_str());
      legacy->SetFileTypeToBinary();
      if (!legacy->Write())
      {
        std::cerr << "cannot write " << dir << "/" << name << ".vtk\n";
        return 1;
      }
      ++written;
      continue;
    }
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName((dir + "/" + name + ".vtp").c_str());
    // Inline base64 keeps NaN and infinity bit-exact (ASCII XML would not read them back).
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToNone();
    if (!writer->Write())
    {
      std::cerr << "cannot write " << dir << "/" << name << ".vtp\n";
      return 1;
    }
    ++written;
    if (objCases.count(name) && !WriteOBJ(data, dir + "/" + name + ".obj"))
    {
      std::cerr << "cannot write " << dir << "/" << name << ".obj\n";
      return 1;
    }
    written += static_cast<int>(objCases.count(name));
  }
  for (const auto& file : polycube_reliability::CorpusRawFiles())
  {
    std::ofstream out(dir + "/" + file.first, std::ios::binary);
    out << file.second;
    if (!out)
    {
      std::cerr << "cannot write " << dir << "/" << file.first << "\n";
      return 1;
    }
    ++written;
  }
  std::cout << "wrote " << written << " corpus files to " << dir << "\n";
  return 0;
}
