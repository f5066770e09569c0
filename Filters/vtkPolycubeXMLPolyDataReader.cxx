#include "vtkPolycubeXMLPolyDataReader.h"

#include "vtkPolycubeXMLDataParser.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPolycubeXMLPolyDataReader);

void vtkPolycubeXMLPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkPolycubeXMLDataParser::New();
}

void vtkPolycubeXMLPolyDataReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ReparseDeferralDisabled: "
     << (vtkPolycubeXMLDataParser::CanDisableReparseDeferral() ? "yes" : "no (this expat has none)") << "\n";
}
