# Mesh: the data structures every stage shares (triangle, tetrahedral meshes, labels, charts)
# and the surface checks (closed, manifold, finite, self-intersections), closest points.
polycube_core_stage(PolycubeMesh
  SOURCES
    BoundaryLoop.h
    Charts.cpp Charts.h
    Labels.h
    MeshValidator.cpp MeshValidator.h
    ParallelTasks.h
    PointNeighborhood.h
    SurfaceSelfIntersection.cpp SurfaceSelfIntersection.h
    TetLocator.cpp TetLocator.h
    TetMesh.h
    TriangleClosestPoint.cpp TriangleClosestPoint.h
    TriangleMesh.cpp TriangleMesh.h
    UnionFind.h)
