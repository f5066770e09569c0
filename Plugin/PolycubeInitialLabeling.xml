<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeInitialLabeling"
                 class="vtkPolycubeInitialLabeling"
                 label="Polycube Initial Labeling">
      <Documentation
        long_help="Labels every triangle of a closed surface with one of the six polycube directions (cell array PolycubeLabel: 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z)."
        short_help="Graph-cut polycube labeling.">
        Labels every triangle of a closed, connected, manifold triangle surface with one of
        the six axis directions. Graph Cut minimises a fidelity + compactness energy by
        alpha-expansion; Closest Axis gives each triangle the direction nearest its normal.
        Output: cell array PolycubeLabel, field data LabelingDataEnergy,
        LabelingSmoothnessEnergy, LabelingEnergy, NumberOfCharts, Genus, LabelingSweeps.
        Open, non-manifold, multi-component, degenerate or non-triangle input is rejected with
        a message naming each defect and its count.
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

      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Graph Cut"/>
          <Entry value="1" text="Closest Axis"/>
        </EnumerationDomain>
        <Documentation>Graph Cut (default): alpha-expansion on fidelity + compactness. Closest Axis: the label nearest each normal (baseline).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Fidelity" command="SetFidelity" number_of_elements="1" default_values="3.0">
        <DoubleRangeDomain name="range" min="0" max="20"/>
        <Documentation>Weight of the data term: how strongly labels follow the normals. Default 3.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/></Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Compactness" command="SetCompactness" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="20"/>
        <Documentation>Weight of the smoothness term: larger values give fewer, rounder charts. Default 1.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/></Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="WeightByEdgeLength" command="SetWeightByEdgeLength" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Scale each edge's smoothness cost by its length over the mean edge length. Default on.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="WeightByArea" command="SetWeightByArea" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Scale each triangle's data cost by its area over the mean area. Default on.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumSweeps" command="SetMaximumSweeps" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>Upper bound on alpha-expansion sweeps over the six labels; it stops earlier when a sweep changes nothing. Default 5.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Energy">
        <Property name="Method"/>
        <Property name="Fidelity"/>
        <Property name="Compactness"/>
        <Property name="WeightByEdgeLength"/>
        <Property name="WeightByArea"/>
        <Property name="MaximumSweeps"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
