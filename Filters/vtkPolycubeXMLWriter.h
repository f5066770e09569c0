/**
 * @class   vtkPolycubeXMLWriter
 * @brief   Writes any dataset as a VTK XML file (.vtp, .vtu, ...) that ParaView 5.11 reads on
 *          every Debian 12, zlib-compressed.
 *
 * The writer every part of the suite uses for VTK XML files. It is vtkXMLDataObjectWriter (the
 * file type follows the data: polygonal data gives .vtp content, an unstructured grid .vtu)
 * with the data written inline in binary (base64) form instead of VTK's default appended
 * block: Debian 12's current libexpat1 (2.5.0-1+deb12u5 and later) makes ParaView 5.11's stock
 * XML readers read appended files as empty, while inline binary data reads everywhere. Data
 * stays zlib-compressed (the default compressor).
 *
 * Defaults: DataMode Binary, compressor ZLib. Both remain settable.
 */
#ifndef vtkPolycubeXMLWriter_h
#define vtkPolycubeXMLWriter_h

#include "PolycubeFiltersModule.h" // for export macro

#include <vtkXMLDataObjectWriter.h>

class vtkDataObject;

class POLYCUBEFILTERS_EXPORT vtkPolycubeXMLWriter : public vtkXMLDataObjectWriter
{
public:
  static vtkPolycubeXMLWriter* New();
  vtkTypeMacro(vtkPolycubeXMLWriter, vtkXMLDataObjectWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Writes data to fileName with the defaults above; returns 1 on success, 0 on failure (with
  /// VTK's error message).
  static int WriteData(vtkDataObject* data, const char* fileName);

protected:
  vtkPolycubeXMLWriter();
  ~vtkPolycubeXMLWriter() override = default;

private:
  vtkPolycubeXMLWriter(const vtkPolycubeXMLWriter&) = delete;
  void operator=(const vtkPolycubeXMLWriter&) = delete;
};

#endif
