<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PolycubeXMLPolyDataReader"
                 class="vtkPolycubeXMLPolyDataReader"
                 label="Polycube XML PolyData Reader">
      <Documentation
        long_help="Reads VTK XML polygonal data (.vtp) in every data mode, also appended files that ParaView's own reader reads as empty on an up-to-date Debian 12."
        short_help="Read VTK XML polygonal data, appended data included.">
        The same reader as ParaView's XML polygonal data reader, with expat's reparse deferral switched
        off: Debian 12's libexpat1 from 2.5.0-1+deb12u5 on makes ParaView 5.11's stock reader fail
        on files written in VTK's default appended mode ("junk after document element", no
        cells). Files written by the Polycube suite use inline binary data and open with either
        reader; choose this one for appended files from elsewhere.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vtp file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Cell"/>
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayStatus" command="SetCellArrayStatus"
                            number_of_elements="0" repeat_command="1" number_of_elements_per_command="2"
                            element_types="2 0" information_property="CellArrayInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="CellArrayInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The cell arrays to read (default: all).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Point"/>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayStatus" command="SetPointArrayStatus"
                            number_of_elements="0" repeat_command="1" number_of_elements_per_command="2"
                            element_types="2 0" information_property="PointArrayInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="PointArrayInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The point arrays to read (default: all).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vtp" file_description="VTK XML polygonal data (Polycube reader, appended data on updated Debian)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="PolycubeXMLUnstructuredGridReader"
                 class="vtkPolycubeXMLUnstructuredGridReader"
                 label="Polycube XML Unstructured Grid Reader">
      <Documentation
        long_help="Reads VTK XML unstructured grids (.vtu) in every data mode, also appended files that ParaView's own reader reads as empty on an up-to-date Debian 12."
        short_help="Read VTK XML unstructured grids, appended data included.">
        The same reader as ParaView's XML unstructured grids reader, with expat's reparse deferral switched
        off: Debian 12's libexpat1 from 2.5.0-1+deb12u5 on makes ParaView 5.11's stock reader fail
        on files written in VTK's default appended mode ("junk after document element", no
        cells). Files written by the Polycube suite use inline binary data and open with either
        reader; choose this one for appended files from elsewhere.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .vtu file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Cell"/>
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayStatus" command="SetCellArrayStatus"
                            number_of_elements="0" repeat_command="1" number_of_elements_per_command="2"
                            element_types="2 0" information_property="CellArrayInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="CellArrayInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The cell arrays to read (default: all).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Point"/>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayStatus" command="SetPointArrayStatus"
                            number_of_elements="0" repeat_command="1" number_of_elements_per_command="2"
                            element_types="2 0" information_property="PointArrayInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="PointArrayInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The point arrays to read (default: all).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vtu" file_description="VTK XML unstructured grids (Polycube reader, appended data on updated Debian)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
