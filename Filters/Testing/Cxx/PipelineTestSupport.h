// What the pipeline tests share: a CHECK that counts failures, an observer of the messages an
// object emits, and the frame contents every decoded path must reproduce bit for bit.
#ifndef PipelineTestSupport_h
#define PipelineTestSupport_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>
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

/// Collects the error and warning messages an object emits (and keeps them off the console).
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)
      .emplace_back(static_cast<const char*>(data));
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool HasError(const std::string& text) const { return Contains(this->Errors, text); }
  bool HasWarning(const std::string& text) const { return Contains(this->Warnings, text); }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  std::vector<std::string> Errors, Warnings;

private:
  static bool Contains(const std::vector<std::string>& messages, const std::string& text)
  {
    return std::any_of(messages.begin(),
      messages.end(),
      [&](const std::string& message) { return message.find(text) != std::string::npos; });
  }
};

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
