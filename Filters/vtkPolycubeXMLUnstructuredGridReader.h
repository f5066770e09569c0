/**
 * @class   vtkPolycubeXMLUnstructuredGridReader
 * @brief   vtkXMLUnstructuredGridReader that also reads appended-data files on an expat with reparse
 *          deferral.
 *
 * Reads VTK XML unstructured grids (.vtu) in every data mode, like vtkXMLUnstructuredGridReader. The difference:
 * its parser (vtkPolycubeXMLDataParser) turns off expat's reparse deferral, without which
 * ParaView 5.11 / VTK 9.2 read files in the default *appended* mode as empty on Debian 12 with
 * its current libexpat1 (2.5.0-1+deb12u5 and later). The plugin offers it as a reader of .vtu
 * files, and the `polycube` command reads .vtu files with it.
 */
#ifndef vtkPolycubeXMLUnstructuredGridReader_h
#define vtkPolycubeXMLUnstructuredGridReader_h

#include "PolycubeFiltersModule.h" // for export macro

#include <vtkXMLUnstructuredGridReader.h>

class POLYCUBEFILTERS_EXPORT vtkPolycubeXMLUnstructuredGridReader : public vtkXMLUnstructuredGridReader
{
public:
  static vtkPolycubeXMLUnstructuredGridReader* New();
  vtkTypeMacro(vtkPolycubeXMLUnstructuredGridReader, vtkXMLUnstructuredGridReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkPolycubeXMLUnstructuredGridReader() = default;
  ~vtkPolycubeXMLUnstructuredGridReader() override = default;

  void CreateXMLParser() override;

private:
  vtkPolycubeXMLUnstructuredGridReader(const vtkPolycubeXMLUnstructuredGridReader&) = delete;
  void operator=(const vtkPolycubeXMLUnstructuredGridReader&) = delete;
};

#endif
