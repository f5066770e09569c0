#include "vtkPolycubeXMLUnstructuredGridReader.h"

#include "vtkPolycubeXMLDataParser.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPolycubeXMLUnstructuredGridReader);

void vtkPolycubeXMLUnstructuredGridReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkPolycubeXMLDataParser::New();
}

void vtkPolycubeXMLUnstructuredGridReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReparseDeferralDisabled: "
     << (vtkPolycubeXMLDataParser::CanDisableReparseDeferral() ? "yes" : "no (this expat has none)") << "\n";
}
