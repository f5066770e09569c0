// LabelSurface: labels a closed triangle surface with the installed Polycube filters and checks
// the labeling with the corner classifier.
//
//   LabelSurface INPUT.obj|stl|vtp OUTPUT.vtp
//
// Prints the number of labeled triangles, charts, corners and whether the labeling is valid;
// exits 1 when the input cannot be read or the filters reject it.
#include <vtkPolycubeCornerClassifier.h>
#include <vtkPolycubeInitialLabeling.h>
#include <vtkPolycubeXMLPolyDataReader.h>
#include <vtkPolycubeXMLWriter.h>

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <string>

namespace
{

// A reader chosen by the file's extension (nullptr when it is not one of OBJ, STL, VTP).
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  const std::string extension = path.substr(path.find_last_of('.') + 1);
  if (extension == "obj")
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == "stl")
  {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == "vtp")
  {
    vtkNew<vtkPolycubeXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    return reader;
  }
  return nullptr;
}

double FieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : -1.0;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: LabelSurface INPUT.obj|stl|vtp OUTPUT.vtp\n";
    return 2;
  }
  vtkSmartPointer<vtkAlgorithm> reader = MakeReader(argv[1]);
  if (!reader)
  {
    std::cerr << "LabelSurface: unsupported input " << argv[1] << "\n";
    return 1;
  }

  vtkNew<vtkPolycubeInitialLabeling> labeling;
  labeling->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolycubeCornerClassifier> classifier;
  classifier->SetInputConnection(labeling->GetOutputPort());
  classifier->Update();

  vtkPolyData* surface = classifier->GetOutput();
  vtkDataArray* labels = surface->GetCellData()->GetArray("PolycubeLabel");
  if (!labels || surface->GetNumberOfCells() == 0)
  {
    std::cerr << "LabelSurface: the filters rejected " << argv[1] << "\n";
    return 1;
  }
  std::cout << "triangles " << labels->GetNumberOfTuples() << "\n"
            << "charts " << FieldValue(surface, "NumberOfCharts") << "\n"
            << "corners " << classifier->GetCornersOutput()->GetNumberOfPoints() << "\n"
            << "loops " << classifier->GetLoopsOutput()->GetNumberOfCells() << "\n"
            << "valid " << FieldValue(surface, "EnhancedValid") << "\n";

  // Inline binary data, readable by ParaView 5.11 on every Debian 12 (see vtkPolycubeXMLWriter).
  return vtkPolycubeXMLWriter::WriteData(surface, argv[2]) == 1 ? 0 : 1;
}
