"""Writes a model turned by a rotation, as OBJ with full precision (run with pvpython).

    pvpython scripts/rotation-study-turn.py INPUT OUTPUT.obj DEGREES AX AY AZ

Reads INPUT with ParaView's readers, merges coincident points (STL), and turns it by DEGREES
about the axis (AX, AY, AZ) through the origin.
"""
import math
import sys

from paraview import servermanager
from paraview.simple import Clean, OpenDataFile, Triangulate
from vtkmodules.numpy_interface import dataset_adapter as dsa
import numpy as np

source, target = sys.argv[1], sys.argv[2]
degrees = float(sys.argv[3])
axis = np.array([float(x) for x in sys.argv[4:7]])
axis /= np.linalg.norm(axis)
surface = dsa.WrapDataObject(servermanager.Fetch(Triangulate(Input=Clean(Input=OpenDataFile(source)))))
points = np.array(surface.Points)
cells = np.array(surface.Polygons).reshape(-1, 4)[:, 1:]
a = math.radians(degrees)
k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
rotation = np.eye(3) + math.sin(a) * k + (1 - math.cos(a)) * k @ k  # Rodrigues
with open(target, "w") as out:
    for p in points @ rotation.T:
        out.write("v %.17g %.17g %.17g\n" % tuple(p))
    for c in cells:
        out.write("f %d %d %d\n" % tuple(c + 1))
