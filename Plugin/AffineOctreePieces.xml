<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="AffineOctreePieceWriter" class="vtkAffineOctreePieceWriter"
                 label="Affine-Octree Piece Writer" supports_parallel="1">
      <Documentation short_help="Write a partitioned or composite animated mesh as one .aoc file per piece and a piece index.">
        Every leaf of the input (a block of a multiblock or multi-part .pvd, a partition of a
        partitioned data set or collection, or the piece a rank holds of a distributed mesh) is
        encoded and written by the rank that holds it, all ranks at the same time, to an .aoc
        file of its own in the folder named after the index; the first rank then writes the small
        piece index under File Name. Block names and the hierarchy are kept.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <Documentation>
          A composite animated mesh (for a mesh split over ranks, create this writer by name).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>
          The piece index to write; the pieces go to the folder of the same name beside it.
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
          time steps coded so far, per piece. Integer, bit, string and ghost arrays are always exact.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ArrayBounds" label="Array Bounds" command="AddArrayBound"
                            clean_command="RemoveAllArrayBounds" repeat_command="1"
                            number_of_elements_per_command="3" element_types="2 2 1"
                            number_of_elements="0">
        <Documentation>
          Used only when the input is not already encoded: per-array bounds replacing Field Error,
          one row per array: name, kind (absolute, relative or lossless) and value, as in the
          Affine-Octree Encoder. Every piece takes the same table.
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <WriterFactory extensions="aoc" file_description="Affine-Octree Piece Index"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="AffineOctreePieceReader" class="vtkAffineOctreePieceReader"
                 label="Affine-Octree Piece Reader">
      <Documentation
        short_help="Read a data-parallel Affine-Octree time series (a piece index .aoc)."
        long_help="Reads a piece index and its piece files as the composite data set they were written from.">
        On M ranks each rank decodes its share of the pieces, reading only their files; the
        serial GUI decodes every piece. Block names and the hierarchy are kept.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>
          The piece index to read.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>
          The time values of the frames stored in the pieces.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="aoc" file_description="Affine-Octree Piece Index"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
