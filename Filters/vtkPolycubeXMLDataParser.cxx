#include "vtkPolycubeXMLDataParser.h"

#include <vtkObjectFactory.h>

#include <dlfcn.h>

vtkStandardNewMacro(vtkPolycubeXMLDataParser);

namespace
{
// XML_Bool XML_SetReparseDeferralEnabled(XML_Parser, XML_Bool), from expat.h (2.6).
using SetReparseDeferralFunction = unsigned char (*)(void*, unsigned char);

SetReparseDeferralFunction FindSetReparseDeferral()
{
  // The expat that VTK's parser uses is already loaded; RTLD_NOLOAD finds it whichever scope
  // it was loaded into (pvpython loads modules with RTLD_LOCAL), without loading a second one.
  static const SetReparseDeferralFunction function = []() -> SetReparseDeferralFunction {
    void* library = dlopen("libexpat.so.1", RTLD_NOW | RTLD_NOLOAD);
    void* symbol = library ? dlsym(library, "XML_SetReparseDeferralEnabled") : nullptr;
    if (!symbol)
    {
      symbol = dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled");
    }
    return reinterpret_cast<SetReparseDeferralFunction>(symbol);
  }();
  return function;
}
} // namespace

bool vtkPolycubeXMLDataParser::CanDisableReparseDeferral()
{
  return FindSetReparseDeferral() != nullptr;
}

int vtkPolycubeXMLDataParser::CreateParser()
{
  if (!this->Superclass::CreateParser())
  {
    return 0;
  }
  if (SetReparseDeferralFunction setReparseDeferral = FindSetReparseDeferral())
  {
    setReparseDeferral(this->Parser, 0);
  }
  return 1;
}

void vtkPolycubeXMLDataParser::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CanDisableReparseDeferral: " << (CanDisableReparseDeferral() ? "yes" : "no") << "\n";
}
