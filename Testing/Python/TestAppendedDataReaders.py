"""The plugin's readers in pvpython: files in VTK's default appended XML mode (written here with
VTK's stock writers, as other tools write them) open with every cell and array once the plugin is
loaded, by OpenDataFile and by naming the reader; the array selection works as on ParaView's own
reader. On Debian 12 with its current libexpat1, ParaView's stock reader reads such files as
empty (that is checked too when this expat has reparse deferral)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from polycube_test_support import check, load_plugin, parse_arguments

args = parse_arguments()

from paraview import servermanager  # noqa: E402
from paraview.simple import Delete, OpenDataFile  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkAppendFilter  # noqa: E402
from vtkmodules.vtkIOGeometry import vtkOBJReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter  # noqa: E402

obj = vtkOBJReader()
obj.SetFileName(os.path.join(args.data, "fandisk.obj"))
obj.Update()
surface = obj.GetOutput()
from vtkmodules.vtkCommonCore import vtkDoubleArray  # noqa: E402
height = vtkDoubleArray()
height.SetName("Height")
for i in range(surface.GetNumberOfPoints()):
    height.InsertNextValue(surface.GetPoint(i)[2])
surface.GetPointData().AddArray(height)
to_grid = vtkAppendFilter()
to_grid.SetInputData(surface)
to_grid.Update()
grid = to_grid.GetOutput()

files = {}
for data, writer_class, ext in ((surface, vtkXMLPolyDataWriter, "vtp"), (grid, vtkXMLUnstructuredGridWriter, "vtu")):
    path = os.path.join(args.output, "appended_fandisk." + ext)
    writer = writer_class()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.SetDataModeToAppended()
    check(writer.Write() == 1 and os.path.getsize(path) > 4096, "wrote %s in appended mode" % os.path.basename(path))
    files[ext] = (path, data.GetNumberOfCells())

# ParaView's own reader, before the plugin is loaded: empty on an expat with reparse deferral.
stock = OpenDataFile(files["vtu"][0])
stock.UpdatePipeline()
stock_cells = servermanager.Fetch(stock).GetNumberOfCells()
print("ParaView's stock reader (%s) reads %d of %d cells" % (stock.GetXMLName(), stock_cells, files["vtu"][1]))
Delete(stock)

load_plugin(args.plugin, globals())
# The reader's PrintSelf says whether this process's expat has the deferral it switches off.
probe = PolycubeXMLPolyDataReader()  # noqa: F821 -- defined by LoadPlugin
description = str(probe.GetClientSideObject())
Delete(probe)
check("ReparseDeferralDisabled:" in description, "the plugin's reader reports the expat it found: %s"
      % [line.strip() for line in description.splitlines() if "Reparse" in line])
if "ReparseDeferralDisabled: yes" in description:
    check(stock_cells == 0, "this expat has reparse deferral and the stock reader reads the appended file as empty")

for ext, name in (("vtp", "PolycubeXMLPolyDataReader"), ("vtu", "PolycubeXMLUnstructuredGridReader")):
    path, cells = files[ext]
    opened = OpenDataFile(path)
    check(opened.GetXMLName() == name, "with the plugin, OpenDataFile picks %s for .%s (got %s)"
          % (name, ext, opened.GetXMLName()))
    opened.UpdatePipeline()
    got = servermanager.Fetch(opened).GetNumberOfCells()
    check(got == cells, "%s reads all %d cells of the appended .%s (got %d)" % (name, cells, ext, got))
    Delete(opened)

# Array selection, as on ParaView's reader.
reader = PolycubeXMLPolyDataReader(FileName=files["vtp"][0])  # noqa: F821 -- defined by LoadPlugin
reader.UpdatePipelineInformation()
arrays = list(reader.GetProperty("PointArrayInfo"))[0::2]
check("Height" in arrays, "the reader lists the point arrays: %s" % arrays)
reader.PointArrayStatus = []
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
check(data.GetPointData().GetNumberOfArrays() == 0 and data.GetNumberOfCells() == files["vtp"][1],
      "with no point array selected, none is read and every cell is")
print("all checks passed")
