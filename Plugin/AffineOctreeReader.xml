<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="AffineOctreeReader" class="vtkAffineOctreeReader" label="Affine-Octree Reader">
      <Documentation
        short_help="Read an Affine-Octree compressed animation (.aoc)."
        long_help="Reads an .aoc file as a temporal polygonal mesh or unstructured grid, with its point, cell and field arrays, decoding each time step from the nearest keyframe.">
        Reports the time values stored in the file; playing forward decodes one packet per time
        step. The output carries the frame's packet and codec parameters as field data.
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>
          The .aoc file to read.
        </Documentation>
      </StringVectorProperty>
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
          The time values of the frames stored in the file.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="aoc" file_description="Affine-Octree Animation Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
