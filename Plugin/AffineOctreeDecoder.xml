<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AffineOctreeDecoder" class="vtkAffineOctreeDecoder" label="Affine-Octree Decoder">
      <Documentation
        short_help="Rebuild an animated mesh from Affine-Octree packets."
        long_help="Decodes the AffineOctreePacket field data of each time step, ignoring the input's points and cells.">
        The input is the output of the Affine-Octree Encoder (or of the .aoc reader): each time
        step carries one encoded frame in its field data. The output is rebuilt from those packets
        alone and is bit-identical to the encoder's reconstruction. The encoder's output for a
        composite input (a multiblock, partitioned dataset or collection) is decoded block by
        block, into the same hierarchy with the same block names.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>
          Temporal data whose field data holds AffineOctreePacket and AffineOctreeParameters, or a
          composite dataset whose blocks do (the encoder's output for a composite input).
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="CheckpointMemoryBudget" label="Checkpoint Memory Budget"
                         command="SetCheckpointMemoryBudget" number_of_elements="1"
                         default_values="1024" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="65536"/>
        <Documentation>
          Memory, in MiB, for copies of the decoder state kept while walking through time
          (0: none). Stepping back to a time step already passed then decodes at most one
          checkpoint spacing, chosen from this budget, the state's size and the number of time
          steps, instead of everything since the last keyframe. A 1M-vertex triangle mesh's
          state is about 50 MB. A script that steps through time forward only (pvpython, pvbatch,
          Save Data) never uses the copies: 0 saves their memory.
        </Documentation>
      </IntVectorProperty>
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
      <Proxy group="filters" name="AffineOctreeDecoder"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
