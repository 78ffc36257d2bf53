<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AffineOctreeEncoder" class="vtkAffineOctreeEncoder" label="Affine-Octree Encoder">
      <Documentation
        short_help="Compress an animated mesh or simulation time series with the Affine-Octree codec."
        long_help="Encodes each time step of an animated surface or unstructured grid, with its point, cell and field arrays, against the reconstruction of the previous one and shows the reconstruction.">
        The output at each time is the reconstruction of that frame exactly as a decoder rebuilds
        it, of the input's data set type (polygonal data or unstructured grid), with every point,
        cell and field array of the input (integer, bit, string and ghost arrays exactly,
        floating-point arrays within Field Error or their Array Bounds entry), a point array
        ReconstructionError (distance to the input vertex, world units), per floating-point point
        or cell array NAME an array NAMEReconstructionError (per tuple, the largest error over its
        components), and field data holding the frame's packet (AffineOctreePacket), the codec
        parameters and statistics (bytes, affine matrices, directly coded vertices, maximum error
        as a fraction of the root cube). Arrays unchecked in Point Arrays or Cell Arrays are
        dropped with a warning naming them. Save the result with File > Save Data as an .aoc file.
        A composite input (a multiblock, such as a multi-part .pvd, a partitioned data set or a
        partitioned data set collection) gives an output of the same kind, with the same
        hierarchy and block names, each block that holds points encoded on its own (its own
        root cube, packets and statistics); saved, it is written as one .aoc piece per block.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>
          An animated mesh or simulation time series: a temporal polygonal dataset or unstructured
          grid (any point set) whose points move while its cells stay the same, or a composite
          dataset of them (multiblock, multi-part .pvd, partitioned dataset or collection), each
          block encoded on its own. The blocks holding points must be the same at every time
          step. In a parallel run each rank encodes the blocks it holds.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaximumError" label="Maximum Error" command="SetMaximumError"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          ME: the largest allowed distance of a reconstructed vertex from its input position, as a
          fraction of the edge of the root cube (the bounding cube of the previous reconstructed
          frame), from 0.000001 to 1. 0.01 is the paper's 1%. 0 is lossless (Predictive mode only):
          every coordinate decodes bit for bit.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Mode" label="Mode" command="SetMode"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Paper"/>
          <Entry value="1" text="Predictive"/>
        </EnumerationDomain>
        <Documentation>
          How frames are coded; both modes keep every vertex within Maximum Error of the root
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
          k, Paper mode only: bits per quantized affine-matrix entry and per directly stored
          coordinate.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="KeyframeInterval" label="Keyframe Interval" command="SetKeyframeInterval"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Every N-th frame is intra coded (bounds the work of jumping to a time step); 0 codes only
          the first frame as intra, as in the paper.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CheckpointMemoryBudget" label="Checkpoint Memory Budget"
                         command="SetCheckpointMemoryBudget" number_of_elements="1"
                         default_values="1024" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="65536"/>
        <Documentation>
          Memory, in MiB, for copies of the encoder state kept while walking through time
          (0: none). Stepping back to a time step already passed then encodes at most one
          checkpoint spacing, chosen from this budget, the state's size and the number of time
          steps, instead of everything since the last keyframe. A 1M-vertex triangle mesh's
          state is about 70 MB. A script that steps through time forward only (pvpython, pvbatch,
          Save Data) never uses the copies: 0 saves their memory.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Threads used to code one frame: 0 = one per hardware thread, 1 = single thread. The
          output is identical whatever the value.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PointArrayInfo" command="GetPointDataArraySelection"
                            number_of_elements_per_command="2" information_only="1"
                            si_class="vtkSIDataArraySelectionProperty"/>
      <StringVectorProperty name="PointArrayStatus" label="Point Arrays"
                            command="GetPointDataArraySelection"
                            information_property="PointArrayInfo"
                            number_of_elements_per_command="2" element_types="2 0"
                            repeat_command="1" si_class="vtkSIDataArraySelectionProperty">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property function="ArrayList" name="PointArrayInfo"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>
          The point arrays to encode; all of them by default. An unchecked array is dropped from
          the output (and the file) with a warning naming it. The list shows the input's arrays
          once the input has been updated.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayInfo" command="GetCellDataArraySelection"
                            number_of_elements_per_command="2" information_only="1"
                            si_class="vtkSIDataArraySelectionProperty"/>
      <StringVectorProperty name="CellArrayStatus" label="Cell Arrays"
                            command="GetCellDataArraySelection"
                            information_property="CellArrayInfo"
                            number_of_elements_per_command="2" element_types="2 0"
                            repeat_command="1" si_class="vtkSIDataArraySelectionProperty">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property function="ArrayList" name="CellArrayInfo"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>
          The cell arrays to encode; all of them by default. An unchecked array is dropped from
          the output (and the file) with a warning naming it.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FieldError" label="Field Error" command="SetFieldError"
                            number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The bound of every floating-point array without an Array Bounds entry, relative to the
          range of each of its components over the time steps coded so far (the first up to the
          current one): every decoded value is within Field Error times that range of its input
          value, in every frame and every component. Integer, bit, string and ghost arrays are
          always exact.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ArrayBounds" label="Array Bounds" command="AddArrayBound"
                            clean_command="RemoveAllArrayBounds" repeat_command="1"
                            number_of_elements_per_command="3" element_types="2 2 1"
                            number_of_elements="0">
        <Documentation>
          Per-array bounds replacing Field Error, one row per array: the array's name, the kind
          (absolute: every decoded value within the value, in the array's units; relative: within
          the value times each component's range so far, like Field Error; lossless: bit for bit,
          the value is not used) and the value. For example pressure, absolute, 0.5.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>
          The time steps of the input, each one a frame of the sequence.
        </Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>
  <ParaViewFilters>
    <Category name="Compression" menu_label="Compression">
      <Proxy group="filters" name="AffineOctreeEncoder"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
