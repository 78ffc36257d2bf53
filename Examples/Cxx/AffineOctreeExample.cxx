// Compress an animated mesh in a VTK C++ pipeline, save it as .aoc, and play it back.
//
//   AffineOctreeExample [OUTPUT.aoc]     (default animation.aoc; --help: usage)
//
// Exit codes: 0 success, 1 the file could not be written or read back whole, 2 bad arguments.
//
// Any temporal vtkPolyData source works in place of DeformingMeshSource (a synthetic animation),
// e.g. a reader of a file series.
#include "DeformingMeshSource.h"

#include "vtkAffineOctreeEncoder.h"
#include "vtkAffineOctreeReader.h"
#include "vtkAffineOctreeWriter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"

#include <algorithm>
#include <cstring>
#include <iostream>

namespace
{
constexpr int BadArguments = 2;

void PrintUsage(std::ostream& stream)
{
  stream
    << "usage: AffineOctreeExample [OUTPUT.aoc]\n"
       "Encodes a synthetic animation of 20 frames with the Affine-Octree codec, writes it to\n"
       "OUTPUT.aoc (default animation.aoc), reads it back and prints its size and ratio.\n"
       "Exit codes: 0 success, 1 the file could not be written or read back whole, 2 bad\n"
       "arguments.\n";
}
}

int main(int argc, char* argv[])
{
  if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0))
  {
    PrintUsage(std::cout);
    return EXIT_SUCCESS;
  }
  // An option is never taken for a file name, so a mistyped one writes nothing.
  if (argc > 2 || (argc > 1 && argv[1][0] == '-'))
  {
    std::cerr << "AffineOctreeExample: "
              << (argc > 2 ? "too many arguments" : std::string("unknown option ") + argv[1])
              << "\n";
    PrintUsage(std::cerr);
    return BadArguments;
  }
  const char* fileName = argc > 1 ? argv[1] : "animation.aoc";

  vtkNew<DeformingMeshSource> animation;
  animation->SetNumberOfFrames(20);

  // The encoder's output at time t is what a decoder will rebuild for frame t.
  vtkNew<vtkAffineOctreeEncoder> encoder;
  encoder->SetInputConnection(animation->GetOutputPort());
  encoder->SetMaximumError(0.01); // 1% of the bounding cube of the previous frame
  encoder->SetQuantizationBits(16);
  encoder->SetKeyframeInterval(10); // frames 0 and 10 are intra: cheap jumps in time

  // The writer walks every time step of its input into one file.
  vtkNew<vtkAffineOctreeWriter> writer;
  writer->SetInputConnection(encoder->GetOutputPort());
  writer->SetFileName(fileName);
  if (!writer->Write())
  {
    std::cerr << "Could not write " << fileName << "\n";
    return EXIT_FAILURE;
  }

  // The reader is a temporal source: ask for any time step.
  vtkNew<vtkAffineOctreeReader> reader;
  reader->SetFileName(fileName);
  reader->UpdateInformation();
  const int frames = reader->GetNumberOfFrames();
  double worstError = 0.0;
  for (int f = 0; f < frames; ++f)
  {
    reader->UpdateTimeStep(animation->TimeOf(f));
    encoder->UpdateTimeStep(animation->TimeOf(f));
    worstError = std::max(worstError,
      encoder->GetOutput()->GetFieldData()->GetArray("AffineOctreeMaxError")->GetTuple1(0));
  }
  const vtkIdType points = reader->GetOutput()->GetNumberOfPoints();
  const double rawBytes = static_cast<double>(frames) * points * 3 * sizeof(float);
  std::cout << fileName << ": " << frames << " frames of " << points << " vertices, "
            << writer->GetBytesWritten() << " bytes, ratio " << rawBytes / writer->GetBytesWritten()
            << " against float coordinates, max error " << 100.0 * worstError
            << "% of the root cube\n";
  return frames == animation->GetNumberOfFrames() ? EXIT_SUCCESS : EXIT_FAILURE;
}
