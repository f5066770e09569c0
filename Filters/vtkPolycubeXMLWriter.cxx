#include "vtkPolycubeXMLWriter.h"

#include <vtkDataObject.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPolycubeXMLWriter);

vtkPolycubeXMLWriter::vtkPolycubeXMLWriter()
{
  this->SetDataModeToBinary();
  this->SetCompressorTypeToZLib();
}

int vtkPolycubeXMLWriter::WriteData(vtkDataObject* data, const char* fileName)
{
  vtkNew<vtkPolycubeXMLWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(fileName);
  return writer->Write();
}

void vtkPolycubeXMLWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
