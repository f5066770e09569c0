// vtkPolycubeSurfaceAdapter: conversions between vtkPolyData and the VTK-free core, shared by
// every Polycube filter so that all of them check their input and name its defects alike.
// Private to the module (not installed).
#ifndef vtkPolycubeSurfaceAdapter_h
#define vtkPolycubeSurfaceAdapter_h

#include "AxisFrame.h"
#include "MeshValidator.h"
#include "TriangleMesh.h"
#include "ValidityReport.h"

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkIntArray;
class vtkObject;
class vtkPolyData;

class vtkPolycubeSurfaceAdapter
{
public:
  /// Copies the triangles of `input` into `mesh`. Vertices, lines, strips and polygons that are
  /// not triangles are counted in `nonTriangleCells`; polygons are fan-split into the mesh so
  /// that the rest of the surface can still be checked.
  static void Convert(vtkPolyData* input, polycube::TriangleMesh& mesh, int& nonTriangleCells);

  /// Converts and validates `input` as a closed, connected, manifold, finite triangle surface,
  /// and orients it consistently outward (reported as warnings in `report`). Returns false with
  /// a message naming every defect and its count.
  static bool PrepareSurface(vtkPolyData* input, polycube::TriangleMesh& mesh,
    polycube::ValidationReport& report, std::string& error);

  /// Reads one integer label per triangle from cell array `arrayName` and checks that it exists,
  /// has one component, holds whole numbers, and that every value is a label 0..5.
  static bool ReadLabels(vtkPolyData* input, const char* arrayName, std::vector<int>& labels,
    std::string& error);

  /// Emits the report's warnings (repaired orientation, unused points) as VTK warnings of
  /// `filter`, as every filter does after accepting its input.
  static void EmitWarnings(vtkObject* filter, const polycube::ValidationReport& report);

  /// PrepareSurface followed by ReadLabels: the input of every stage after the labeling. When
  /// the input carries field data PolycubeAxes (a labeling the whole pipeline made in a turned
  /// frame, whose labels name that frame's axes), `mesh` is turned into that frame and `axes`
  /// receives the rotation (else the identity): the filter turns what it writes from `mesh`'s
  /// positions back by its transpose. A PolycubeAxes that is not a rotation is an error.
  static bool PrepareLabeledSurface(vtkPolyData* input, const char* arrayName, polycube::TriangleMesh& mesh,
    polycube::ValidationReport& report, std::vector<int>& labels, std::string& error,
    Eigen::Matrix3d* axes = nullptr);

  /// Makes `output` a copy of `input` sharing its arrays; when the core reoriented triangles, the
  /// polygons are replaced by the mesh's (same cell order, so cell data stays aligned).
  static void CopySurface(vtkPolyData* input, const polycube::TriangleMesh& mesh, bool reoriented,
    vtkPolyData* output);

  /// Replaces `output` by the mesh's points and triangles (no arrays).
  static void MeshToPolyData(const polycube::TriangleMesh& mesh, vtkPolyData* output);

  /// Adds the classifier's arrays to a surface: cell `ChartId`, point `CornerType`,
  /// `CornerConnectivity`, `TurningPoint`, and the validity field data (see
  /// vtkPolycubeCornerClassifier), so that every stage reporting validity writes the same names.
  static void AddValidityArrays(const polycube::ValidityReport& report, vtkPolyData* surface);

  /// A named int array with one value per element.
  static vtkSmartPointer<vtkIntArray> MakeIntArray(const char* name, const std::vector<int>& values);

  /// A filter setter's body: writes `value` into the core option `field` and marks the filter
  /// modified when it changes (what vtkSetMacro does for a member).
  template <typename T>
  static void SetOption(vtkObject* filter, T& field, T value)
  {
    if (!(field == value))
    {
      field = value;
      filter->Modified();
    }
  }

  /// vtkSetClampMacro's clamp (a NaN passes, as there; the stages reject non-finite options).
  template <typename T>
  static T Clamp(T value, T low, T high)
  {
    return value < low ? low : (value > high ? high : value);
  }

  /// Adds (or replaces) a one-value field array.
  static void SetField(vtkFieldData* fields, const char* name, double value);
  static void SetField(vtkFieldData* fields, const char* name, int value);
  static void SetField(vtkFieldData* fields, const char* name, const std::string& value);
};

#endif
