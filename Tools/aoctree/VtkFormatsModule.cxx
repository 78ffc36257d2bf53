// The entry point of aoctree-vtk.so: its table of the VTK formats' readers and writers.
#include "VtkFormats.h"

extern "C" __attribute__((visibility("default"))) const aoctree::VtkFormats*
AOCTREE_VTK_FORMATS_ENTRY()
{
  static const aoctree::VtkFormats formats{ &aoctree::vtkio::OpenVtkSource,
    &aoctree::vtkio::OpenPvdPart,
    &aoctree::vtkio::ReadPvd,
    &aoctree::vtkio::CreatePvdSink };
  return &formats;
}
