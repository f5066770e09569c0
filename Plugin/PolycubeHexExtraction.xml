<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeHexExtraction"
                 class="vtkPolycubeHexExtraction"
                 label="Polycube Hex Extraction">
      <Documentation
        long_help="All-hexahedral mesh from the output of Polycube Deformation: integer grid in the polycube, mapped back, measured by the scaled Jacobian."
        short_help="Hex mesh from a polycube map.">
        Quantises the chart planes to an integer grid (distinct planes stay distinct and in
        order), takes every grid cell inside the polycube as a hexahedron and maps its corners
        back through the tetrahedral map. Optional padding layer and smoothing. Output: cell arrays
        ScaledJacobian (vtkMeshQuality) and SurfaceDeviation (distance between the hex's boundary
        faces and the input surface; 0 inside) and field data NumberOfHexes, Min/Mean/MaxScaledJacobian,
        InvertedHexes, HausdorffDistance, RelativeHausdorffDistance (two-sided, certified to
        0.01 % of the diagonal unless RelativeHausdorffUncertainty says more), HausdorffPoint
        (where it is attained), HexScale, GridExtents.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>The tetrahedra (output 0) of Polycube Deformation.</Documentation>
      </InputProperty>
      <IntVectorProperty name="TargetHexCount" command="SetTargetHexCount" number_of_elements="1" default_values="3000">
        <IntRangeDomain name="range" min="1" max="10000000"/>
        <Documentation>Approximate number of hexes (used when Scale and Target Hex Size are 0). Default 3000.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Hexes per unit length of the model; 0 (default) derives it from Target Hex Size or Target Hex Count.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetHexSize" command="SetTargetHexSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Target hex edge length in model units; 0 (default) uses Target Hex Count.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepExtents" command="SetKeepExtents" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep each axis' extent at round(scale x length); fails, naming the charts and a finer scale, when a chart cannot be realised. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CollapseThinLayers" command="SetCollapseThinLayers" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Remove the sheets of hexes that the quantisation puts between two chart planes closer than half a cell (hexes as thin as the planes are close), where no chart needs them and the boundary keeps its topology; with Target Hex Count the scale grows to keep the hex count. Field data CollapsedLayers counts them. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PaddingMode" command="SetPaddingMode" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
          <Entry value="2" text="Automatic"/>
          <Entry value="3" text="Selective"/>
        </EnumerationDomain>
        <Documentation>Padding (pillow) layer at the boundary, inserted into the smoothed mesh, which is then smoothed again. The layer helps where a polycube edge lies on a smooth part of the surface. On: under every boundary quad. Selective: under the charts that have a polycube edge on a smooth part of the surface (boundary quads less than 40 degrees apart across it), closed over concave polycube edges; sharp features keep their hexes. Automatic (default): build the mesh without a layer, with the full one and, when it differs, with the selective one, each at PaddingThickness and SecondPaddingThickness, and keep the best (fewer inverted hexes, then within the distance gate, then the higher minimum scaled Jacobian); field data Padded and PaddedSelectively say which.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PaddingThickness" command="SetPaddingThickness" number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="0.45"/>
        <Documentation>Padding layer thickness in mean hex edge lengths at each boundary vertex. Default 0.3.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PaddingMode" value="0" inverse="1"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SecondPaddingThickness" command="SetSecondPaddingThickness" number_of_elements="1" default_values="0.4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.45"/>
        <Documentation>Automatic padding builds the full and the selective layer at PaddingThickness and at this thickness, and keeps the best of all; field data PaddingThickness says which thickness the kept layer has. Default 0.4; 0: at PaddingThickness only.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PaddingMode" value="2"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothEdgeAngle" command="SetSmoothEdgeAngle" number_of_elements="1" default_values="40" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>Selective padding (Selective, and the selective candidate of Automatic) pads the charts that have a polycube edge whose two boundary quads' normals are less than this many degrees apart, where a hex with a face on each is nearly flat. Default 40.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PaddingMode" value="0" inverse="1"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Smoothing" command="SetSmoothing" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Smooth vertices, keeping the boundary on the input surface and never lowering the local quality. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Smoothing iterations. Default 10.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="OptimizationIterations" command="SetOptimizationIterations" number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Sweeps of the worst-hex optimisation after smoothing (moves that raise the minimum scaled Jacobian of the incident hexes; repairs inverted hexes). Default 30.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="InversionRepairIterations" command="SetInversionRepairIterations" number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Extra worst-hex sweeps run only while hexes are still inverted after the regular ones, on the hexes within two vertex rings of them (meshes without inverted hexes are unchanged); hexes still inverted after them get up to 60 untangling sweeps, each vertex around them taking the position of least corner energy, kept only when fewer hexes end inverted. Default 100; 0 turns the repair and the untangling off.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="OptimizationThreshold" command="SetOptimizationThreshold" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Hexes whose scaled Jacobian is below this are optimised. Default 1: every hex (above 0.5 the pass raises the mean; 0.5 is faster).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FittingTolerance" command="SetFittingTolerance" number_of_elements="1" default_values="0.004" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Surface fidelity tolerance relative to the bounding-box diagonal: smoothing may not let the two-sided deviation of the boundary quads from the input surface grow past max(before, tolerance), and the fitting lowers it where it is above. Default 0.004; 0 turns guard and fitting off.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FittingIterations" command="SetFittingIterations" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Sweeps of the surface fitting (boundary moves that lower the deviation while no hex drops below a scaled Jacobian of 0.2, or its value before when lower). Default 20.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="FinalFitting" command="SetFinalFitting" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>After the worst-hex optimisation, fit once more while keeping every incident hex at or above the worst of them before the move (the minimum scaled Jacobian cannot drop): brings back quads the repair of inverted hexes pushed off the surface. Default on.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="CornerOptimization" command="SetCornerOptimization" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Last, the vertices of the hexes below a scaled Jacobian of 0.3 at a polycube corner try the worst-hex moves once more with the corner itself free to slide on the surface, within the fitting tolerance: opens the hexes at a corner that lies on a straight crease of the surface (two collinear edges). It cannot lower the minimum. Default on.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Smoothing" value="1"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumInvertedHexes" command="SetMaximumInvertedHexes" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Quality gate: a mesh with more inverted hexes than this fails (field data QualityGatesPassed = 0, QualityGateFailures, a warning); it is still the output. Default 0.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumRelativeHausdorff" command="SetMaximumRelativeHausdorff" number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Quality gate: a mesh whose certified Hausdorff distance to the input surface exceeds this fraction of the bounding-box diagonal fails. Default 0.01 (1 %).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
