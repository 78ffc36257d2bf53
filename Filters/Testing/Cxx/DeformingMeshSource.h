// A small animated mesh for the tests and the C++ example: a wavy sheet of triangles (plus a
// line, a vertex and a strip, so every vtkPolyData cell kind travels) that rotates, translates
// and ripples over NumberOfFrames time steps. It counts its executions so tests can show what
// a downstream filter asked for, and can inject bad frames.
#ifndef DeformingMeshSource_h
#define DeformingMeshSource_h

#include "TemporalSourceSupport.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <limits>
#include <vector>

class DeformingMeshSource : public TemporalTestSource<vtkPolyDataAlgorithm>
{
public:
  static DeformingMeshSource* New();
  vtkTypeMacro(DeformingMeshSource, TemporalTestSource<vtkPolyDataAlgorithm>);

  vtkSetMacro(NumberOfFrames, int);
  int GetNumberOfFrames() override { return this->NumberOfFrames; }
  /// Time of frame f is TimeOffset + f * TimeSpacing.
  vtkSetMacro(TimeSpacing, double);
  vtkSetMacro(TimeOffset, double);
  /// Frame with a NaN coordinate (-1: none).
  vtkSetMacro(NaNFrame, int);
  /// Frame whose execution fails, as a reader of a damaged file does (-1: none).
  vtkSetMacro(FailFrame, int);
  /// First frame with one row of the sheet removed (-1: none).
  vtkSetMacro(TopologyChangeFrame, int);
  /// Adds a point-data array the codec does not carry.
  vtkSetMacro(WithPointArray, bool);
  vtkGetMacro(ExecutionCount, int);
  /// The sheet's size in points (default 12 x 15); tests of memory budgets want larger ones.
  vtkSetMacro(Rows, int);
  vtkSetMacro(Columns, int);
  /// Frame f shows the pose of frame f mod MotionPeriod, a periodic motion (0: none).
  vtkSetMacro(MotionPeriod, int);
  double TimeOf(int frame) const override { return this->TimeOffset + frame * this->TimeSpacing; }

  /// The mesh of one frame, as the pipeline produces it.
  void Generate(int frame, vtkPolyData* output) const
  {
    const int rows = (this->TopologyChangeFrame >= 0 && frame >= this->TopologyChangeFrame)
      ? this->Rows - 1
      : this->Rows;
    const int pose = this->MotionPeriod > 0 ? frame % this->MotionPeriod : frame;
    const double angle = 0.05 * pose;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    for (int r = 0; r < rows; ++r)
    {
      for (int c = 0; c < this->Columns; ++c)
      {
        const double x = 0.1 * c, y = 0.1 * r;
        const double z = 0.15 * std::sin(2.0 * x + 0.3 * pose) * std::cos(1.5 * y);
        points->InsertNextPoint(std::cos(angle) * x - std::sin(angle) * y + 0.02 * pose,
          std::sin(angle) * x + std::cos(angle) * y,
          z + 0.01 * pose * x);
      }
    }
    if (frame == this->NaNFrame)
    {
      points->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    }
    vtkNew<vtkCellArray> polys;
    for (int r = 0; r + 1 < rows; ++r)
    {
      for (int c = 0; c + 1 < this->Columns; ++c)
      {
        const vtkIdType a = r * this->Columns + c, b = a + 1, d = a + this->Columns, e = d + 1;
        const vtkIdType first[3] = { a, b, e };
        const vtkIdType second[3] = { a, e, d };
        polys->InsertNextCell(3, first);
        polys->InsertNextCell(3, second);
      }
    }
    vtkNew<vtkCellArray> lines;
    const vtkIdType line[3] = { 0, 1, 2 };
    lines->InsertNextCell(3, line);
    vtkNew<vtkCellArray> verts;
    const vtkIdType vertex[1] = { 5 };
    verts->InsertNextCell(1, vertex);
    vtkNew<vtkCellArray> strips;
    const vtkIdType strip[4] = {
      0, static_cast<vtkIdType>(this->Columns), 1, static_cast<vtkIdType>(this->Columns) + 1
    };
    strips->InsertNextCell(4, strip);
    output->SetPoints(points);
    output->SetPolys(polys);
    output->SetLines(lines);
    output->SetVerts(verts);
    output->SetStrips(strips);
    if (this->WithPointArray)
    {
      vtkNew<vtkFloatArray> temperature;
      temperature->SetName("Temperature");
      temperature->SetNumberOfValues(points->GetNumberOfPoints());
      temperature->Fill(frame);
      output->GetPointData()->AddArray(temperature);
    }
  }

protected:
  DeformingMeshSource() = default;

  bool ProduceFrame(int frame, vtkDataObject* output) override
  {
    ++this->ExecutionCount;
    if (frame == this->FailFrame)
    {
      vtkErrorMacro("Frame " << frame << " cannot be produced");
      return false;
    }
    this->Generate(frame, vtkPolyData::SafeDownCast(output));
    return true;
  }

private:
  int NumberOfFrames = 12;
  double TimeSpacing = 0.25;
  double TimeOffset = 1.0;
  int NaNFrame = -1;
  int FailFrame = -1;
  int TopologyChangeFrame = -1;
  bool WithPointArray = false;
  int ExecutionCount = 0;
  int Rows = 12;
  int Columns = 15;
  int MotionPeriod = 0;
};
vtkStandardNewMacro(DeformingMeshSource);

#endif
