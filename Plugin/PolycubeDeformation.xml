<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeDeformation"
                 class="vtkPolycubeDeformation"
                 label="Polycube Deformation">
      <Documentation
        long_help="Tetrahedralises a validly labeled surface (TetGen, surface kept) and maps it to its polycube: every chart becomes an axis-aligned plane, no tetrahedron inverted."
        short_help="Volumetric polycube map.">
        Output 0: tetrahedra at their original positions with point array PolycubeCoordinates and
        cell arrays VolumeRatio, Stretch, ConformalDistortion (field data: NumberOfTets,
        InvertedTets, PlanarityError, stretch summary). Output 1: the polycube surface with
        PolycubeLabel, ChartId and OriginalCoordinates. The map shares one unknown per chart
        plane (exact planarity), minimises distortion by as-rigid-as-possible iterations and
        untangles with a foldover-free barrier energy. Labelings invalid by the validity theorem
        are refused with the failing conditions.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1"/>
        <Documentation>A closed triangle surface with a valid labeling (PolycubeLabel).</Documentation>
      </InputProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName" number_of_elements="1" default_values="PolycubeLabel">
        <Documentation>Cell array holding the labels 0..5 (default PolycubeLabel).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="EdgeLengthFactor" command="SetEdgeLengthFactor" number_of_elements="1" default_values="2.5">
        <DoubleRangeDomain name="range" min="0.05" max="100"/>
        <Documentation>Interior tet size as a multiple of the mean surface edge length (used when Maximum Tet Volume is 0). Default 2.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumEdgeFraction" command="SetMinimumEdgeFraction" number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Lower bound of the automatic tet size as a fraction of the bounding-box diagonal (used when Maximum Tet Volume is 0; 0 switches it off). Default 0.02: no effect on ordinary models, a coarse interior on finely remeshed ones.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumTetVolume" command="SetMaximumTetVolume" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Maximum tet volume; 0 (default) derives it from Edge Length Factor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="QualityRatio" command="SetQualityRatio" number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.1" max="10"/>
        <Documentation>TetGen radius-edge quality bound. Default 1.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumArapIterations" command="SetMaximumArapIterations" number_of_elements="1" default_values="50" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>As-rigid-as-possible iterations at most. Default 50.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumUntangleIterations" command="SetMaximumUntangleIterations" number_of_elements="1" default_values="40" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Outer iterations of the foldover-free refinement at most. Default 40.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VolumeWeight" command="SetVolumeWeight" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Weight of the volume term of the refinement energy (0..1). Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundaryWeight" command="SetBoundaryWeight" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Weight of the in-plane term that keeps boundary triangles from folding inside their chart plane. Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreconditionedRefinement" command="SetPreconditionedRefinement" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Start the refinement's quasi-Newton steps from the inverse of the mesh Laplacian instead of the identity: fewer iterations to a better-converged map. Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumDefectFraction" command="SetMaximumDefectFraction" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>A map whose only defects are inverted tets and flipped boundary triangles, at most this fraction of the tets, is passed on with a warning and MapValid = 0 (hex smoothing can still give a valid mesh). Default 0.001; 0 accepts only injective maps.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256"/>
        <Documentation>Worker threads (per-tet loops; with 2 or more, one per axis for the solves). Default 2.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RequireValidLabeling" command="SetRequireValidLabeling" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Refuse labelings that fail the validity theorem (default on).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Tetrahedra" index="0" id="port0"/>
      <OutputPort name="Polycube Surface" index="1" id="port1"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface" port="0"/>
        <!-- The polycube surface lies on top of the model: shown with the eye icon, not on Apply
             (GUI, plugin auto-start). -->
        <PolycubeHideOnApply port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
