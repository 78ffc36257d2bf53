<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="AffineOctreeWriter" class="vtkAffineOctreeWriter" label="Affine-Octree Writer"
                 supports_parallel="1">
      <Documentation short_help="Write all time steps of an animated mesh to one .aoc file.">
        Writes every time step of its input to one Affine-Octree file. The packets of an
        Affine-Octree Encoder (or reader) output are written as they are; any other polygonal data
        or unstructured grid is encoded with the properties below, with every point, cell and
        field array (to leave arrays out, save the output of an Affine-Octree Encoder whose array
        lists drop them). The file is written to a temporary name and renamed
        on success, so a failed write never harms an existing file.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>
          An animated polygonal mesh or unstructured grid, encoded or not.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>
          The .aoc file to write.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MaximumError" label="Maximum Error" command="SetMaximumError"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Used only when the input is not already encoded: the largest vertex error as a fraction
          of the root cube edge, from 0.000001 to 1, or 0 for lossless (Predictive mode only).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Mode" label="Mode" command="SetMode"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper"/>
          <Entry value="1" text="Predictive"/>
        </EnumerationDomain>
        <Documentation>
          Used only when the input is not already encoded (packets keep their mode). How frames are coded; both modes keep every vertex within Maximum Error of the root
          cube. Predictive (default): positions quantized in space with a step tied to Maximum
          Error, per-cluster affine motion predicted from the parent cube and the previous frame,
          sparse corrections, context-adaptive range coding; files several times smaller. Its
          intra frames are lossy too (within Maximum Error of their own root cube). Paper: Wang and
          DeSouza as published, 12 affine entries quantized to Quantization Bits bits; intra frames
          are lossless. Decoding follows the mode stored in the packets.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="QuantizationBits" label="Quantization Bits" command="SetQuantizationBits"
                         number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="4" max="24"/>
        <Documentation>
          Used only when the input is not already encoded, in Paper mode: bits per quantized
          affine entry.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="KeyframeInterval" label="Keyframe Interval" command="SetKeyframeInterval"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Used only when the input is not already encoded: every N-th frame is intra coded (0: the
          first frame only).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Used only when the input is not already encoded: threads used to code one frame (0 =
          one per hardware thread, 1 = single thread). The file is identical whatever the value.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FieldError" label="Field Error" command="SetFieldError"
                            number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Used only when the input is not already encoded: the bound of every floating-point array
          without an Array Bounds entry, relative to the range of each of its components over the
          time steps coded so far. Integer, bit, string and ghost arrays are always exact.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ArrayBounds" label="Array Bounds" command="AddArrayBound"
                            clean_command="RemoveAllArrayBounds" repeat_command="1"
                            number_of_elements_per_command="3" element_types="2 2 1"
                            number_of_elements="0">
        <Documentation>
          Used only when the input is not already encoded: per-array bounds replacing Field Error,
          one row per array: name, kind (absolute, relative or lossless) and value, as in the
          Affine-Octree Encoder.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <WriterFactory extensions="aoc" file_description="Affine-Octree Animation Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
