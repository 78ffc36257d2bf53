// A small simulation-like time series for the tests and the C++ example: a block of hexahedra,
// wedges, tetrahedra, a polyhedron, a quadratic tetrahedron, a line and a vertex (an unstructured
// grid) that bends over NumberOfFrames time steps, with point, cell and field arrays of every
// kind a solver writes: float and double fields (component names, active vectors and scalars,
// NaN and infinity values), ids (vtkIdTypeArray as global ids), char, bit, string and ghost
// arrays, a material id that never changes. It can add an array from a given frame on.
#ifndef DeformingGridSource_h
#define DeformingGridSource_h

#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

class DeformingGridSource : public vtkUnstructuredGridAlgorithm
{
public:
  static DeformingGridSource* New();
  vtkTypeMacro(DeformingGridSource, vtkUnstructuredGridAlgorithm);

  vtkSetMacro(NumberOfFrames, int);
  vtkGetMacro(NumberOfFrames, int);
  /// First frame that carries the extra point array "Damage" (-1: none).
  vtkSetMacro(NewArrayFrame, int);
  double TimeOf(int frame) const { return 0.5 * frame; }

  /// Blocks of the grid along x, y and z.
  static constexpr int BlocksX = 6, BlocksY = 3, BlocksZ = 2;

  /// The grid of one frame, as the pipeline produces it.
  void Generate(int frame, vtkUnstructuredGrid* output) const
  {
    const int nx = BlocksX + 1, ny = BlocksY + 1, nz = BlocksZ + 1;
    auto id = [&](int i, int j, int k) { return static_cast<vtkIdType>(i + nx * (j + ny * k)); };
    const double bend = 0.04 * frame;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    vtkNew<vtkFloatArray> displacement;
    displacement->SetName("displacement");
    displacement->SetNumberOfComponents(3);
    displacement->SetComponentName(0, "dx");
    displacement->SetComponentName(1, "dy");
    displacement->SetComponentName(2, "dz");
    vtkNew<vtkDoubleArray> pressure;
    pressure->SetName("pressure");
    vtkNew<vtkFloatArray> temperature;
    temperature->SetName("temperature");
    vtkNew<vtkIdTypeArray> nodeIds;
    nodeIds->SetName("GlobalNodeId");
    vtkNew<vtkBitArray> fixed;
    fixed->SetName("fixed");
    vtkNew<vtkCharArray> code;
    code->SetName("code");
    code->SetNumberOfComponents(2);
    for (int k = 0; k < nz; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          const double x = 0.5 * i, y = 0.5 * j, z = 0.5 * k;
          const double dz = bend * x * x * std::cos(0.7 * frame), dx = 0.01 * frame * z;
          points->InsertNextPoint(x + dx, y, z + dz);
          displacement->InsertNextTuple3(dx, 0.002 * frame * y, dz);
          pressure->InsertNextValue(1e5 + 250.0 * std::sin(0.5 * frame + x) * (1.0 + y));
          temperature->InsertNextValue(static_cast<float>(300.0 + 5.0 * frame * z + x));
          nodeIds->InsertNextValue(1000000000000LL + id(i, j, k));
          fixed->InsertNextValue(i == 0 ? 1 : 0);
          const char letters[2] = { static_cast<char>('a' + i), static_cast<char>(-1 - k) };
          code->InsertNextTypedTuple(letters);
        }
      }
    }
    // Masks and invalid regions: exact data, not errors.
    temperature->SetValue(1, std::numeric_limits<float>::quiet_NaN());
    temperature->SetValue(2,
      frame % 2 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity());

    output->Initialize();
    output->SetPoints(points);
    output->Allocate();
    for (int k = 0; k < BlocksZ; ++k)
    {
      for (int j = 0; j < BlocksY; ++j)
      {
        for (int i = 0; i < BlocksX; ++i)
        {
          const vtkIdType c[8] = { id(i, j, k),
            id(i + 1, j, k),
            id(i + 1, j + 1, k),
            id(i, j + 1, k),
            id(i, j, k + 1),
            id(i + 1, j, k + 1),
            id(i + 1, j + 1, k + 1),
            id(i, j + 1, k + 1) };
          if (i < 2)
          {
            output->InsertNextCell(VTK_HEXAHEDRON, 8, c);
          }
          else if (i < 4)
          {
            const vtkIdType first[6] = { c[0], c[1], c[3], c[4], c[5], c[7] };
            const vtkIdType second[6] = { c[1], c[2], c[3], c[5], c[6], c[7] };
            output->InsertNextCell(VTK_WEDGE, 6, first);
            output->InsertNextCell(VTK_WEDGE, 6, second);
          }
          else if (i < 5)
          {
            const vtkIdType tetras[5][4] = { { c[0], c[1], c[3], c[4] },
              { c[1], c[2], c[3], c[6] },
              { c[1], c[4], c[5], c[6] },
              { c[3], c[4], c[6], c[7] },
              { c[1], c[3], c[4], c[6] } };
            for (const auto& tetra : tetras)
            {
              output->InsertNextCell(VTK_TETRA, 4, tetra);
            }
          }
          else
          {
            const vtkIdType faces[30] = { 4,
              c[0],
              c[3],
              c[2],
              c[1],
              4,
              c[4],
              c[5],
              c[6],
              c[7],
              4,
              c[0],
              c[1],
              c[5],
              c[4],
              4,
              c[1],
              c[2],
              c[6],
              c[5],
              4,
              c[2],
              c[3],
              c[7],
              c[6],
              4,
              c[3],
              c[0],
              c[4],
              c[7] };
            output->InsertNextCell(VTK_POLYHEDRON, 8, c, 6, faces);
          }
        }
      }
    }
    const vtkIdType quadratic[10] = { id(0, 0, 0),
      id(1, 0, 0),
      id(0, 1, 0),
      id(0, 0, 1),
      id(1, 1, 0),
      id(1, 1, 1),
      id(2, 0, 0),
      id(2, 1, 0),
      id(0, 2, 0),
      id(2, 2, 2) };
    output->InsertNextCell(VTK_QUADRATIC_TETRA, 10, quadratic);
    const vtkIdType line[2] = { id(0, 0, 0), id(BlocksX, BlocksY, BlocksZ) };
    output->InsertNextCell(VTK_LINE, 2, line);
    const vtkIdType vertex[1] = { id(3, 1, 1) };
    output->InsertNextCell(VTK_VERTEX, 1, vertex);

    vtkPointData* pointData = output->GetPointData();
    pointData->SetVectors(displacement);
    pointData->SetScalars(pressure);
    pointData->AddArray(temperature);
    pointData->SetGlobalIds(nodeIds);
    pointData->AddArray(fixed);
    pointData->AddArray(code);
    if (this->NewArrayFrame >= 0 && frame >= this->NewArrayFrame)
    {
      vtkNew<vtkFloatArray> damage;
      damage->SetName("Damage");
      damage->SetNumberOfValues(points->GetNumberOfPoints());
      damage->Fill(0.1 * frame);
      pointData->AddArray(damage);
    }

    const vtkIdType cells = output->GetNumberOfCells();
    vtkNew<vtkIntArray> material;
    material->SetName("material");
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    vtkNew<vtkStringArray> labels;
    labels->SetName("label");
    vtkNew<vtkDoubleArray> stress;
    stress->SetName("stress");
    stress->SetNumberOfComponents(6);
    vtkNew<vtkFloatArray> energy;
    energy->SetName("energy");
    for (vtkIdType cell = 0; cell < cells; ++cell)
    {
      material->InsertNextValue(static_cast<int>(output->GetCellType(cell)));
      ghosts->InsertNextValue(cell % 7 == 3 ? vtkDataSetAttributes::DUPLICATECELL : 0);
      labels->InsertNextValue("cell " + std::to_string(cell) + (cell % 3 ? "" : " (boundary)"));
      double tensor[6];
      for (int c = 0; c < 6; ++c)
      {
        tensor[c] = 1e6 * std::sin(0.3 * frame + cell + c) * (c < 3 ? 1.0 : 0.25);
      }
      stress->InsertNextTuple(tensor);
      energy->InsertNextValue(static_cast<float>(std::exp(-0.1 * frame) * (1 + cell)));
    }
    vtkCellData* cellData = output->GetCellData();
    cellData->AddArray(material);
    cellData->AddArray(ghosts);
    cellData->AddArray(labels);
    cellData->SetTensors(stress);
    cellData->AddArray(energy);

    vtkNew<vtkDoubleArray> time;
    time->SetName("TimeValue");
    time->InsertNextValue(this->TimeOf(frame));
    vtkNew<vtkStringArray> run;
    run->SetName("run");
    run->InsertNextValue("plate impact, run 7");
    run->InsertNextValue("solver: explicit");
    output->GetFieldData()->AddArray(time);
    output->GetFieldData()->AddArray(run);
  }

protected:
  DeformingGridSource() { this->SetNumberOfInputPorts(0); }

  int RequestInformation(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* outputVector) override
  {
    std::vector<double> times;
    for (int f = 0; f < this->NumberOfFrames; ++f)
    {
      times.push_back(this->TimeOf(f));
    }
    vtkInformation* info = outputVector->GetInformationObject(0);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), this->NumberOfFrames);
    const double range[2] = { times.front(), times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    return 1;
  }

  int RequestData(vtkInformation*,
    vtkInformationVector**,
    vtkInformationVector* outputVector) override
  {
    vtkInformation* info = outputVector->GetInformationObject(0);
    int frame = 0;
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      frame = static_cast<int>(
        std::lround(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) / 0.5));
      frame = std::max(0, std::min(frame, this->NumberOfFrames - 1));
    }
    vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(info);
    this->Generate(frame, output);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), this->TimeOf(frame));
    return 1;
  }

private:
  int NumberOfFrames = 10;
  int NewArrayFrame = -1;
};
vtkStandardNewMacro(DeformingGridSource);

#endif
