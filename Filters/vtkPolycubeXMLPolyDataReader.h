/**
 * @class   vtkPolycubeXMLPolyDataReader
 * @brief   vtkXMLPolyDataReader that also reads appended-data files on an expat with reparse
 *          deferral.
 *
 * Reads VTK XML polygonal data (.vtp) in every data mode, like vtkXMLPolyDataReader. The difference:
 * its parser (vtkPolycubeXMLDataParser) turns off expat's reparse deferral, without which
 * ParaView 5.11 / VTK 9.2 read files in the default *appended* mode as empty on Debian 12 with
 * its current libexpat1 (2.5.0-1+deb12u5 and later). The plugin offers it as a reader of .vtp
 * files, and the `polycube` command reads .vtp files with it.
 */
#ifndef vtkPolycubeXMLPolyDataReader_h
#define vtkPolycubeXMLPolyDataReader_h

#include "PolycubeFiltersModule.h" // for export macro

#include <vtkXMLPolyDataReader.h>

class POLYCUBEFILTERS_EXPORT vtkPolycubeXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkPolycubeXMLPolyDataReader* New();
  vtkTypeMacro(vtkPolycubeXMLPolyDataReader, vtkXMLPolyDataReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkPolycubeXMLPolyDataReader() = default;
  ~vtkPolycubeXMLPolyDataReader() override = default;

  void CreateXMLParser() override;

private:
  vtkPolycubeXMLPolyDataReader(const vtkPolycubeXMLPolyDataReader&) = delete;
  void operator=(const vtkPolycubeXMLPolyDataReader&) = delete;
};

#endif
