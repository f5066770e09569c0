<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeSurfaceRemeshing"
                 class="vtkPolycubeSurfaceRemeshing"
                 label="Polycube Surface Remeshing">
      <Documentation
        long_help="Rebuilds a closed surface with well-shaped triangles of a target edge length, keeping sharp features exactly."
        short_help="Feature-preserving isotropic remeshing.">
        Prepares CAD exports (few, long, thin triangles) for polycube labeling: split, collapse,
        flip and tangential smoothing with projection onto the input (Botsch-Kobbelt). Feature
        edges (dihedral angle above Feature Angle) are kept: feature vertices slide only along
        their feature line, corners never move. Field data: RemeshTargetEdgeLength,
        RemeshMinimumAngle, RemeshFeatureEdges, RemeshCornerVertices, RemeshMaximumDistance.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Target edge length. 0 (default): the smaller of the input's mean edge length and its bounding-box diagonal / 50.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="1" max="179"/>
        <Documentation>Angle in degrees between adjacent normals above which an edge is a sharp feature. Default 40.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Rounds of split, collapse, flip and smoothing. Default 5.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CollapseShortEdges" command="SetCollapseShortEdges" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Collapse edges shorter than 4/5 of the target (default on). Off refines only and keeps every input vertex.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PruneFeatureLength" command="SetPruneFeatureLength" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Dangling feature chains shorter than this many target lengths are dropped as noise (default 1; 0 keeps all).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfTriangles" command="SetMaximumNumberOfTriangles" number_of_elements="1" default_values="5000000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>The filter fails rather than produce more triangles than this (default 5,000,000).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
