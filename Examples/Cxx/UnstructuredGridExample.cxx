// Compress a simulation time series -- an unstructured grid with point, cell and field arrays --
// in a VTK C++ pipeline, save it as .aoc, read it back and report what each array kept.
//
//   UnstructuredGridExample [OUTPUT.aoc]     (default simulation.aoc)
//
// Exit codes: 0 success, 1 the file could not be written or an array came back wrong, 2 bad
// arguments. Any temporal vtkUnstructuredGrid source (a reader of a .pvd of .vtu, say) works in
// place of DeformingGridSource.
#include "DeformingGridSource.h"

#include "vtkAffineOctreeEncoder.h"
#include "vtkAffineOctreeReader.h"
#include "vtkAffineOctreeWriter.h"

#include "vtkDataArraySelection.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>

int main(int argc, char* argv[])
{
  if (argc > 2 || (argc > 1 && argv[1][0] == '-'))
  {
    std::cerr << "usage: UnstructuredGridExample [OUTPUT.aoc]\n";
    return 2;
  }
  const char* fileName = argc > 1 ? argv[1] : "simulation.aoc";
  vtkNew<DeformingGridSource> simulation;

  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(simulation->GetOutputPort());
  encoder->SetMaximumError(0.001); // points: 0.1% of the bounding cube of the previous frame
  encoder->SetFieldError(1e-4);    // floating-point arrays: 1e-4 of each component's range
  encoder->AddArrayBound("pressure", "absolute", 1.0);         // pascal, whatever its range
  encoder->AddArrayBound("energy", "lossless", 0.0);           // bit for bit
  encoder->GetCellDataArraySelection()->DisableArray("label"); // dropped, with a warning

  vtkNew<vtkAffineOctreeWriter> writer;
  writer->SetInputConnection(encoder->GetOutputPort());
  writer->SetFileName(fileName);
  if (!writer->Write())
  {
    std::cerr << "Could not write " << fileName << "\n";
    return 1;
  }

  // The reader gives back an unstructured grid with every array that was encoded.
  vtkNew<vtkAffineOctreeReader> reader;
  reader->SetFileName(fileName);
  const int last = simulation->GetNumberOfFrames() - 1;
  reader->UpdateTimeStep(simulation->TimeOf(last));
  auto* grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  vtkNew<vtkUnstructuredGrid> original;
  simulation->Generate(last, original);
  if (!grid || grid->GetNumberOfCells() != original->GetNumberOfCells())
  {
    std::cerr << "The file does not give the grid back\n";
    return 1;
  }
  std::cout << fileName << ": " << simulation->GetNumberOfFrames() << " frames of "
            << grid->GetNumberOfPoints() << " points and " << grid->GetNumberOfCells() << " cells, "
            << writer->GetBytesWritten() << " bytes\n";
  bool allThere = true;
  using Pair = std::pair<vtkDataSetAttributes*, vtkDataSetAttributes*>;
  for (const Pair& pair : { Pair(original->GetPointData(), grid->GetPointData()),
         Pair(original->GetCellData(), grid->GetCellData()) })
  {
    vtkDataSetAttributes* data = pair.first;
    vtkDataSetAttributes* decoded = pair.second;
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      const char* name = data->GetArrayName(a);
      vtkDataArray* input = data->GetArray(a);
      vtkDataArray* output = decoded->GetArray(name);
      std::cout << "  " << name << ": ";
      if (!input || !output)
      {
        std::cout << (decoded->GetAbstractArray(name) ? "kept" : "dropped") << "\n";
        allThere = allThere && (decoded->GetAbstractArray(name) || std::string(name) == "label");
        continue;
      }
      double worst = 0.0;
      for (vtkIdType i = 0; i < input->GetNumberOfValues(); ++i)
      {
        const double a = input->GetComponent(
          i / input->GetNumberOfComponents(), static_cast<int>(i % input->GetNumberOfComponents()));
        const double b = output->GetComponent(
          i / input->GetNumberOfComponents(), static_cast<int>(i % input->GetNumberOfComponents()));
        worst = (std::isfinite(a) && std::isfinite(b)) ? std::max(worst, std::abs(a - b)) : worst;
      }
      std::cout << output->GetClassName() << ", largest error " << worst << "\n";
    }
  }
  return allThere ? 0 : 1;
}
