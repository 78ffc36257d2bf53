// VTK's error reports, kept off the terminal so that the tool can throw one clear line instead.
#ifndef VtkMessages_h
#define VtkMessages_h

#include <string>

namespace aoctree
{

/// Routes VTK's messages to the capture (once; call from the main thread before any VTK use).
void CaptureVtkMessages();

/// The last line of the first VTK error since the previous call ("" if none), then forgets it.
/// Safe from any thread.
std::string TakeVtkError();

/// Throws "<path>: <what>[: <VTK's error>]" when `succeeded` is false or VTK reported an error.
void ThrowIfVtkFailed(const std::string& path, bool succeeded, const char* what);

} // namespace aoctree

#endif
