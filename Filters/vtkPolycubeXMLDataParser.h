/**
 * @class   vtkPolycubeXMLDataParser
 * @brief   VTK's XML data parser with expat's reparse deferral switched off.
 *
 * expat 2.6 (and Debian 12's libexpat1 from 2.5.0-1+deb12u5 on, which backports it) defers the
 * parsing of an incomplete token until more input arrives. vtkXMLDataParser stops feeding the
 * file at `<AppendedData` and closes the document by hand; with deferral the AppendedData start
 * tag is not seen before the raw data that follows, so expat reports "junk after document
 * element" and the reader returns an empty dataset. Switching deferral off per parser restores
 * the behaviour VTK 9.2 was written for. The switch is looked up at run time, so that the class
 * also works (and does nothing) with an expat that has no deferral.
 *
 * Used by vtkPolycubeXMLPolyDataReader and vtkPolycubeXMLUnstructuredGridReader.
 */
#ifndef vtkPolycubeXMLDataParser_h
#define vtkPolycubeXMLDataParser_h

#include "PolycubeFiltersModule.h" // for export macro

#include <vtkXMLDataParser.h>

class POLYCUBEFILTERS_EXPORT vtkPolycubeXMLDataParser : public vtkXMLDataParser
{
public:
  static vtkPolycubeXMLDataParser* New();
  vtkTypeMacro(vtkPolycubeXMLDataParser, vtkXMLDataParser);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when the expat library in this process has reparse deferral and the parser can turn
  /// it off (expat >= 2.6, or a distribution's backport).
  static bool CanDisableReparseDeferral();

protected:
  vtkPolycubeXMLDataParser() = default;
  ~vtkPolycubeXMLDataParser() override = default;

  int CreateParser() override;

private:
  vtkPolycubeXMLDataParser(const vtkPolycubeXMLDataParser&) = delete;
  void operator=(const vtkPolycubeXMLDataParser&) = delete;
};

#endif
