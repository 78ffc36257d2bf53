#include "VtkMessages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <mutex>
#include <sstream>
#include <stdexcept>

namespace aoctree
{
namespace
{
class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { this->Remember(text); }
  void DisplayErrorText(const char* text) override { this->Remember(text); }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  std::string TakeError()
  {
    std::lock_guard<std::mutex> lock(this->Guard);
    std::string error;
    error.swap(this->FirstError);
    return error;
  }

protected:
  CapturingOutputWindow() = default;
  ~CapturingOutputWindow() override = default;

private:
  std::mutex Guard;
  std::string FirstError;
  void Remember(const char* text)
  {
    std::lock_guard<std::mutex> lock(this->Guard);
    if (!this->FirstError.empty() || !text)
    {
      return;
    }
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
    {
      if (line.find_first_not_of(" \t\r") != std::string::npos)
      {
        this->FirstError = line;
      }
    }
  }
};
vtkStandardNewMacro(CapturingOutputWindow);

CapturingOutputWindow& OutputWindow()
{
  static vtkSmartPointer<CapturingOutputWindow> window = []
  {
    auto created = vtkSmartPointer<CapturingOutputWindow>::New();
    vtkOutputWindow::SetInstance(created);
    // VTK also logs every error to stderr through vtkLogger; the captured copy is enough.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    return created;
  }();
  return *window;
}
} // namespace

void CaptureVtkMessages()
{
  OutputWindow();
}

std::string TakeVtkError()
{
  return OutputWindow().TakeError();
}

void ThrowIfVtkFailed(const std::string& path, bool succeeded, const char* what)
{
  const std::string error = TakeVtkError();
  if (!succeeded || !error.empty())
  {
    throw std::runtime_error(path + ": " + what + (error.empty() ? "" : ": " + error));
  }
}

} // namespace aoctree
