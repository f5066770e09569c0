<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeMesher"
                 class="vtkPolycubeMesher"
                 label="Polycube Mesher">
      <Documentation
        long_help="The whole pipeline in one filter: a closed triangle surface in, a hex mesh that passes the quality gates out, or the closest one with the reason it does not."
        short_help="Hex mesh of a closed surface, whole pipeline with retries.">
        Labeling, I-GA optimisation, deformation and hex extraction with the stages' defaults, as
        polycube run does. When a stage fails or the mesh misses a quality gate (inverted hexes,
        distance to the surface), the filter retries -- remeshed for CAD exports, the labeling
        searched again with the shape kept where the mesh is too far from the surface, other
        seeds, twice the hexes when it is too far -- within TimeBudget seconds,
        and keeps the best attempt. Output 0: the hex mesh (ScaledJacobian, QualityGatesPassed,
        QualityGateFailures, BestAttempt, Attempts); output 1: the best attempt's optimised
        labeling; output 2: one row per attempt. The stage filters expose every option of each
        stage.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed, connected, manifold triangle surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetHexCount" command="SetTargetHexCount" number_of_elements="1" default_values="3000">
        <IntRangeDomain name="range" min="1" max="100000000"/>
        <Documentation>Approximate number of hexes wanted. Default 3000.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Remesh" command="SetRemesh" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Remesh the surface first (CAD exports with long thin triangles). Default off: the search remeshes on its own when the input looks like one and the first attempt fails.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Random seed of the I-GA; the retries use the next seeds. Default 1.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeBudget" command="SetTimeBudget" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds the run and its retries may take; 0 (default): 120 s per 20,000 triangles, at least 120 s. A stage still running when it is used up stops.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumAttempts" command="SetMaximumAttempts" number_of_elements="1" default_values="6" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>Attempts at most (1: no retries). Default 6.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticAxes" command="SetAutomaticAxes" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Turn a model lying at an angle to its axes into the frame a polycube fits best before meshing, and the outputs back (the given frame is kept when within 2 % of the best one's area-weighted L1 norm of the normals). The labels then name the axes of that frame; field data PolycubeAxes gives them in the input's coordinates. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumInvertedHexes" command="SetMaximumInvertedHexes" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Quality gate: inverted hexes allowed. Default 0.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumRelativeHausdorff" command="SetMaximumRelativeHausdorff" number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Quality gate: the largest certified Hausdorff distance to the input over its bounding-box diagonal. Default 0.01.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Hexes" index="0" id="port0"/>
      <OutputPort name="Labeling" index="1" id="port1"/>
      <OutputPort name="Attempts" index="2" id="port2"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface With Edges" port="0"/>
        <PolycubeHideOnApply port="1"/>
        <View type="None" port="2"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
