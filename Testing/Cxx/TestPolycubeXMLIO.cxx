// The suite's VTK XML files: vtkPolycubeXMLWriter writes inline binary, zlib-compressed data
// that VTK's stock readers read back exactly, and the Polycube readers read files in VTK's
// default appended mode, which the stock readers of ParaView 5.11 read as empty on an expat with
// reparse deferral (Debian 12's libexpat1 from 2.5.0-1+deb12u5 on).
#include "FilterTestUtilities.h"

#include "vtkPolycubeInitialLabeling.h"
#include "vtkPolycubeXMLPolyDataReader.h"
#include "vtkPolycubeXMLUnstructuredGridReader.h"
#include "vtkPolycubeXMLWriter.h"

#include <vtkAppendFilter.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{

std::string OutputPath(const std::string& name)
{
  return std::string(POLYCUBE_TEST_OUTPUT_DIR) + "/" + name;
}

std::string FileText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// fandisk labeled: 12,946 triangles with cell arrays and field data, about 200 KB on disk.
vtkSmartPointer<vtkPolyData> LabeledFandisk()
{
  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputData(polycube_test::ReadOBJ("fandisk.obj"));
  labeling->Update();
  auto labeled = vtkSmartPointer<vtkPolyData>::New();
  labeled->ShallowCopy(labeling->GetOutput());
  return labeled;
}

// A 20^3 grid of voxels as an unstructured grid with a point array and field data.
vtkSmartPointer<vtkUnstructuredGrid> VoxelGrid()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(21, 21, 21);
  image->SetSpacing(0.5, 0.25, 1.0);
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    height->InsertNextValue(image->GetPoint(i)[2]);
  }
  image->GetPointData()->AddArray(height);
  vtkNew<vtkAppendFilter> toGrid;
  toGrid->SetInputData(image);
  toGrid->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(toGrid->GetOutput());
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfVoxels");
  count->InsertNextValue(static_cast<int>(grid->GetNumberOfCells()));
  grid->GetFieldData()->AddArray(count);
  return grid;
}

// Same points, cells and arrays (names, sizes and every value).
void ExpectSameData(vtkDataSet* expected, vtkDataSet* got)
{
  ASSERT_NE(got, nullptr);
  ASSERT_EQ(got->GetNumberOfPoints(), expected->GetNumberOfPoints());
  ASSERT_EQ(got->GetNumberOfCells(), expected->GetNumberOfCells());
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); i += 97)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(got->GetPoint(i)[k], expected->GetPoint(i)[k]);
    }
  }
  vtkFieldData* expectedFields[] = { expected->GetCellData(), expected->GetPointData(), expected->GetFieldData() };
  vtkFieldData* gotFields[] = { got->GetCellData(), got->GetPointData(), got->GetFieldData() };
  for (int f = 0; f < 3; ++f)
  {
    ASSERT_EQ(gotFields[f]->GetNumberOfArrays(), expectedFields[f]->GetNumberOfArrays());
    for (int a = 0; a < expectedFields[f]->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* want = expectedFields[f]->GetArray(a);
      if (!want)
      {
        continue; // string arrays: present by count
      }
      vtkDataArray* have = gotFields[f]->GetArray(want->GetName());
      ASSERT_NE(have, nullptr) << want->GetName();
      ASSERT_EQ(have->GetNumberOfValues(), want->GetNumberOfValues()) << want->GetName();
      for (vtkIdType v = 0; v < want->GetNumberOfValues(); ++v)
      {
        ASSERT_EQ(have->GetVariantValue(v), want->GetVariantValue(v)) << want->GetName() << " value " << v;
      }
    }
  }
}

template <typename Reader>
vtkSmartPointer<vtkDataSet> Read(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkDataSet> data = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  return data;
}

} // namespace

TEST(XMLIO, WriterWritesInlineBinaryCompressedDataTheStockReaderReads)
{
  vtkSmartPointer<vtkPolyData> surface = LabeledFandisk();
  const std::string vtp = OutputPath("xmlio_fandisk.vtp");
  ASSERT_EQ(vtkPolycubeXMLWriter::WriteData(surface, vtp.c_str()), 1);
  const std::string text = FileText(vtp);
  EXPECT_NE(text.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
  EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
  EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
  ExpectSameData(surface, Read<vtkXMLPolyDataReader>(vtp));

  vtkSmartPointer<vtkUnstructuredGrid> grid = VoxelGrid();
  const std::string vtu = OutputPath("xmlio_voxels.vtu");
  ASSERT_EQ(vtkPolycubeXMLWriter::WriteData(grid, vtu.c_str()), 1);
  const std::string gridText = FileText(vtu);
  EXPECT_NE(gridText.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_EQ(gridText.find("<AppendedData"), std::string::npos);
  ExpectSameData(grid, Read<vtkXMLUnstructuredGridReader>(vtu));
}

TEST(XMLIO, PolycubeReadersReadAppendedFiles)
{
  // Appended data in its three encodings: base64 zlib, raw zlib, raw uncompressed. Each file is
  // far above the ~4 KB under which even the stock reader copes.
  vtkSmartPointer<vtkPolyData> surface = LabeledFandisk();
  vtkSmartPointer<vtkUnstructuredGrid> grid = VoxelGrid();
  struct Mode
  {
    const char* name;
    bool encode;
    bool compress;
  };
  for (const Mode mode : { Mode{ "base64_zlib", true, true }, Mode{ "raw_zlib", false, true }, Mode{ "raw", false, false } })
  {
    SCOPED_TRACE(mode.name);
    const std::string vtp = OutputPath(std::string("xmlio_appended_") + mode.name + ".vtp");
    vtkNew<vtkXMLPolyDataWriter> polyWriter;
    polyWriter->SetInputData(surface);
    polyWriter->SetFileName(vtp.c_str());
    polyWriter->SetDataModeToAppended();
    polyWriter->SetEncodeAppendedData(mode.encode);
    if (!mode.compress)
    {
      polyWriter->SetCompressorTypeToNone();
    }
    ASSERT_EQ(polyWriter->Write(), 1);
    ASSERT_NE(FileText(vtp).find("<AppendedData"), std::string::npos);
    ASSERT_GT(FileText(vtp).size(), 20000u);
    ExpectSameData(surface, Read<vtkPolycubeXMLPolyDataReader>(vtp));

    const std::string vtu = OutputPath(std::string("xmlio_appended_") + mode.name + ".vtu");
    vtkNew<vtkXMLUnstructuredGridWriter> gridWriter;
    gridWriter->SetInputData(grid);
    gridWriter->SetFileName(vtu.c_str());
    gridWriter->SetDataModeToAppended();
    gridWriter->SetEncodeAppendedData(mode.encode);
    if (!mode.compress)
    {
      gridWriter->SetCompressorTypeToNone();
    }
    ASSERT_EQ(gridWriter->Write(), 1);
    ExpectSameData(grid, Read<vtkPolycubeXMLUnstructuredGridReader>(vtu));
  }
}

TEST(XMLIO, PolycubeReadersReportBrokenFiles)
{
  // A truncated appended file: an error, not a silent empty dataset reported as success.
  vtkSmartPointer<vtkPolyData> surface = LabeledFandisk();
  const std::string vtp = OutputPath("xmlio_truncated.vtp");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(surface);
  writer->SetFileName(vtp.c_str());
  writer->SetDataModeToAppended();
  ASSERT_EQ(writer->Write(), 1);
  const std::string text = FileText(vtp);
  std::ofstream(vtp, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  vtkNew<vtkPolycubeXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  polycube_test::MessageCapture capture(reader);
  reader->Update();
  EXPECT_FALSE(capture.errors.empty());
}
