<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeCornerClassifier"
                 class="vtkPolycubeCornerClassifier"
                 label="Polycube Corner Classifier">
      <Documentation
        long_help="Charts, boundary loops and corners (V3/V5/V6, T1..T4) of a polycube labeling, and its validity by the theorem of He et al. 2024 and by the traditional criterion."
        short_help="Validity of a polycube labeling.">
        Finds charts (cell array ChartId), corners (point arrays CornerType: 0 none, 3/5/6 for
        V3/V5/V6, -1 error; CornerConnectivity; TurningPoint) and boundary loops (second output:
        polylines with ChartId, PolycubeLabel, LoopDelta, T1..T4, LoopResidual), and evaluates
        the three conditions of the validity theorem (field data Condition1..3, EnhancedValid,
        ValidityEnergy, ValidityFailures) and the traditional criterion (TraditionalValid,
        InvalidityScore). The third output holds the corners as points for glyphs.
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
        <Documentation>A closed triangle surface with a cell array of labels (PolycubeLabel).</Documentation>
      </InputProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName" number_of_elements="1" default_values="PolycubeLabel">
        <Documentation>Cell array holding the labels 0..5 (default PolycubeLabel).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GeneralValence" command="SetGeneralValence" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Classify corners with 5 or 7+ chart sectors as V_k and use sum_k (4 - k) n(V_k) = 8 - 8g (off by default: the paper's V3/V5/V6 form).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0" id="port0"/>
      <OutputPort name="Boundary Loops" index="1" id="port1"/>
      <OutputPort name="Corners" index="2" id="port2"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface" port="0"/>
        <RepresentationType view="RenderView" type="Wireframe" port="1"/>
        <RepresentationType view="RenderView" type="Point Gaussian" port="2"/>
        <!-- GUI (plugin auto-start): the corners' CornerType legend is the one shown. -->
        <PolycubeLegend port="2"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
