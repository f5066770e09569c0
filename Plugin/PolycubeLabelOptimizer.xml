<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeLabelOptimizer"
                 class="vtkPolycubeLabelOptimizer"
                 label="Polycube Label Optimizer">
      <Documentation
        long_help="Immune genetic algorithm (He et al. 2024, Algorithm 1) that turns a labeling into one valid by the validity theorem, with low distortion, high fidelity and compact charts."
        short_help="I-GA polycube label optimisation.">
        Fitness w1 Ev + w2 Ew + w3 Ef + w4 Ec: validity energy of the theorem (or Evocube's
        invalidity score in Traditional mode), distortion of a fast surface polycube map, fidelity
        to the normals, compactness of the charts. Output 0: the optimised labeling with the
        corner classifier's arrays and field data. Output 1: a table with one row per generation
        (Generation, BestFitness, ValidityEnergy, Distortion, Fidelity, Compactness, Charts,
        Seconds) that a Line Chart View can plot. Deterministic for a given seed.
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
        <Documentation>A labeled closed surface (PolycubeLabel), e.g. from Polycube Initial Labeling.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ValidityMode" command="SetValidityMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Enhanced (validity theorem)"/>
          <Entry value="1" text="Traditional (PolyCut/Evocube)"/>
        </EnumerationDomain>
        <Documentation>Solvable space to search: the validity theorem (default) or the traditional criterion.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Random seed (default 1). The same seed gives the same labels whatever the thread count.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumGenerations" command="SetMaximumGenerations" number_of_elements="1" default_values="300">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Generations t at most. Default 300.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PopulationSize" command="SetPopulationSize" number_of_elements="1" default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="10000"/>
        <Documentation>Population size M. Default 16.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OffspringCount" command="SetOffspringCount" number_of_elements="1" default_values="24" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Children per generation N. Default 24.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StallGenerations" command="SetStallGenerations" number_of_elements="1" default_values="15" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Stop after this many generations without improvement once a valid labeling exists. Default 15.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InvalidStallGenerations" command="SetInvalidStallGenerations" number_of_elements="1" default_values="80" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Stop after this many generations without a lower validity energy while no valid labeling exists. Default 80.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Restarts" command="SetRestarts" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>When the search for validity stalls, start again from its best labeling with a new population, at most this many times. Default 3.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RestartStallGenerations" command="SetRestartStallGenerations" number_of_elements="1" default_values="40" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>A restart stops after this many generations without a lower validity energy. Default 40.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ValidityWeight" command="SetValidityWeight" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w1, weight of the validity energy. Default 1000.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DistortionWeight" command="SetDistortionWeight" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w2, weight of the surface polycube distortion. Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DistortionInSearch" command="SetDistortionInSearch" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Count the distortion Ew in the fitness while the population evolves (the paper's fitness; on a coarse remeshing of about 5,000 triangles, the labeling returned gets its exact Ew); off, Ew only chooses among the archived valid labelings at the end. Default off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FidelityWeight" command="SetFidelityWeight" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w3, weight of the fidelity term (area-weighted mean of 1 - n.d). Default 10; 30 left rocker-arm without a valid labeling for two seeds of three.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CompactnessWeight" command="SetCompactnessWeight" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>w4, weight of the compactness term (chart boundary length over the square root of the area). Default 0.05.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumMutations" command="SetMaximumMutations" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Mutations per child at most. Default 2.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumMutationRadius" command="SetMaximumMutationRadius" number_of_elements="1" default_values="8" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Largest mutation radius in rings of triangles. Default 8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CrossoverProbability" command="SetCrossoverProbability" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Probability that a child comes from crossover. Default 0.2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CornerMergeProbability" command="SetCornerMergeProbability" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Probability that a mutation merges the two V5 corners of a short polycube edge into one 4-connected V6, the only move that builds a V6. Default 0 (off).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for fitness evaluation; 0 (default) uses all cores. Results do not depend on it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RequireRealisable" command="SetRequireRealisable" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also require what the deformation needs beyond the validity theorem (all six labels, no opposite labels across an edge, every chart bordering both other axes, no flattened triangle). Default on; off, the theorem alone decides and the deformation refuses what it cannot realise.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeneralValence" command="SetGeneralValence" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the general-valence form of the theorem. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairTurningBoundaries" command="SetRepairTurningBoundaries" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>After the I-GA, relabel next to polycube edges that turn back along their axis (a hairpin beside a corner, which any map must fold), keeping the labeling valid and realisable. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairFacingAway" command="SetRepairFacingAway" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Then relabel clusters of at least 5 triangles whose label faces away from their normal to the closest direction, where that keeps the labeling valid and realisable. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairChartOverlaps" command="SetRepairChartOverlaps" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Then cut steps into the charts that overlap themselves along their axis by at least 2 % of the diagonal (the top of a helical ramp, which the map would flatten onto itself): the triangles where such a chart's height crosses the middle of its two layers take the label of the direction the surface descends in, where that keeps the labeling valid and realisable. Default off; polycube run's retries turn it on where a labeling with such charts failed. Field data OptimizerOverlapSteps and OptimizerOverlappingCharts.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProxyTriangles" command="SetProxyTriangles" number_of_elements="1" default_values="20000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Triangles of the proxy a large surface is searched on: a surface of more than 1.5 times this many is remeshed to about this many (features kept), the search runs there and its labeling is carried back and checked on the surface (when it is not valid there, repaired near its defects, keeping the proxy's charts). 0 searches on the surface itself. Default 20000.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName" number_of_elements="1" default_values="PolycubeLabel" panel_visibility="advanced">
        <Documentation>Cell array holding the start labels (default PolycubeLabel).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Optimized Labeling" index="0" id="port0"/>
      <OutputPort name="Run Table" index="1" id="port1"/>
      <Hints>
        <ShowInMenu category="Polycube"/>
        <RepresentationType view="RenderView" type="Surface" port="0"/>
        <!-- The run table (one row per generation) is not shown on Apply; open it in a line
             chart or spreadsheet view with the eye icon. -->
        <View type="None" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
