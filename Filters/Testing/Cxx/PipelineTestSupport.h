// What the pipeline tests share: a CHECK that counts failures, and the frame contents every
// decoded path must reproduce bit for bit.
#ifndef PipelineTestSupport_h
#define PipelineTestSupport_h

#include "vtkAlgorithm.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cstring>
#include <iostream>
#include <vector>

namespace
{
int Failures = 0;

#define CHECK(condition, message)                                                                  \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": FAILED: " << #condition << " -- " << message  \
                << std::endl;                                                                      \
      ++Failures;                                                                                  \
    }                                                                                              \
  } while (false)

/// One frame as the encoder gave it: what every other path must reproduce exactly.
struct Frame
{
  std::vector<float> Points;
  std::vector<unsigned char> Packet;
};

std::vector<float> PointsOf(vtkPolyData* mesh)
{
  auto* data =
    vtkFloatArray::SafeDownCast(mesh->GetPoints() ? mesh->GetPoints()->GetData() : nullptr);
  if (!data)
  {
    return {};
  }
  return std::vector<float>(data->GetPointer(0), data->GetPointer(0) + data->GetNumberOfValues());
}

std::vector<unsigned char> PacketOf(vtkPolyData* mesh)
{
  auto* packet = vtkUnsignedCharArray::SafeDownCast(
    mesh->GetFieldData()->GetAbstractArray("AffineOctreePacket"));
  if (!packet)
  {
    return {};
  }
  return std::vector<unsigned char>(
    packet->GetPointer(0), packet->GetPointer(0) + packet->GetNumberOfValues());
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

vtkPolyData* UpdateAt(vtkAlgorithm* algorithm, double time)
{
  algorithm->UpdateTimeStep(time);
  return vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(0));
}
}

#endif
