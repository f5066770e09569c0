// Minimal OBJ and binary/ASCII STL readers for the core tests and benchmarks, which must not
// depend on VTK. The product itself reads files with VTK's readers (see Apps/ and Filters/).
#pragma once

#include "TriangleMesh.h"

#include <string>

namespace polycube
{
namespace testing
{

/// Reads "v" and "f" records of an OBJ file (polygons are fan-triangulated, texture and normal
/// indices ignored). Returns false when the file cannot be read.
bool ReadOBJ(const std::string& path, TriangleMesh& mesh);

/// Reads a binary or ASCII STL file, welding exactly coincident vertices.
bool ReadSTL(const std::string& path, TriangleMesh& mesh);

/// Picks ReadOBJ or ReadSTL by the file's extension.
bool ReadMesh(const std::string& path, TriangleMesh& mesh);

/// Writes an OBJ file (for looking at test meshes).
bool WriteOBJ(const std::string& path, const TriangleMesh& mesh);

} // namespace testing
} // namespace polycube
