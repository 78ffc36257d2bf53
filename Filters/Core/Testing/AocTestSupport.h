// A minimal test harness for the codec core tests: checks that count failures instead of
// aborting, scratch folders that clean up after themselves, and whole-file byte helpers.
#ifndef AocTestSupport_h
#define AocTestSupport_h

#include "AffineOctreeCodec.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace aoctest
{

inline int& FailureCount()
{
  static int failures = 0;
  return failures;
}

inline bool Check(bool condition,
  const char* expression,
  const char* file,
  int line,
  const std::string& detail = std::string())
{
  if (!condition)
  {
    ++FailureCount();
    std::cerr << file << ":" << line << ": check failed: " << expression;
    if (!detail.empty())
    {
      std::cerr << " (" << detail << ")";
    }
    std::cerr << "\n";
  }
  return condition;
}

#define AOC_CHECK(condition) ::aoctest::Check((condition), #condition, __FILE__, __LINE__)
#define AOC_CHECK_MSG(condition, detail)                                                           \
  ::aoctest::Check((condition), #condition, __FILE__, __LINE__, (detail))

/// Runs `action` and checks that it throws aoc::CodecError whose message holds every fragment.
/// Returns the message (empty if nothing was thrown).
inline std::string ExpectCodecError(const std::function<void()>& action,
  std::initializer_list<std::string> fragments,
  const char* file,
  int line)
{
  try
  {
    action();
  }
  catch (const aoc::CodecError& error)
  {
    const std::string message = error.what();
    for (const std::string& fragment : fragments)
    {
      Check(message.find(fragment) != std::string::npos,
        "message names the problem",
        file,
        line,
        "expected \"" + fragment + "\" in \"" + message + "\"");
    }
    return message;
  }
  catch (const std::exception& error)
  {
    Check(false,
      "throws aoc::CodecError",
      file,
      line,
      std::string("threw another exception: ") + error.what());
    return std::string();
  }
  Check(false, "throws aoc::CodecError", file, line, "nothing was thrown");
  return std::string();
}

#define AOC_CHECK_THROWS(action, ...)                                                              \
  ::aoctest::ExpectCodecError([&]() { action; }, { __VA_ARGS__ }, __FILE__, __LINE__)

/// A fresh folder under the system temporary folder, removed with everything in it.
class ScratchFolder
{
public:
  explicit ScratchFolder(const std::string& name)
  {
    std::string pattern =
      (std::filesystem::temp_directory_path() / ("aoc-" + name + "-XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
    {
      std::cerr << "cannot create a scratch folder from " << pattern << "\n";
      std::exit(2);
    }
    this->Folder = pattern;
  }
  ~ScratchFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(this->Folder, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  std::string operator/(const std::string& name) const { return (this->Folder / name).string(); }
  const std::filesystem::path& Path() const { return this->Folder; }
  std::vector<std::string> Entries() const
  {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(this->Folder))
    {
      names.push_back(entry.path().filename().string());
    }
    return names;
  }

private:
  std::filesystem::path Folder;
};

inline std::vector<std::uint8_t> ReadBytes(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  return std::vector<std::uint8_t>(
    std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size)
{
  // A new file rather than a truncated one: ext4 flushes files truncated and rewritten in place
  // (auto_da_alloc), which makes thousands of scratch rewrites crawl.
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!stream)
  {
    std::cerr << "cannot write " << path << "\n";
    std::exit(2);
  }
}

inline void WriteBytes(const std::string& path, const std::vector<std::uint8_t>& bytes)
{
  WriteBytes(path, bytes.data(), bytes.size());
}

/// The shared sequences' folder (../shared/data beside the repository): AOC_SHARED_DATA if set,
/// else the test's first argument (CMake passes the folder), else none (the tests then skip).
inline std::filesystem::path SharedDataFolder(int argc, char** argv)
{
  if (const char* configured = std::getenv("AOC_SHARED_DATA"))
  {
    return configured;
  }
  return argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::path();
}

inline int Finish(const char* testName)
{
  if (FailureCount() != 0)
  {
    std::cerr << testName << ": " << FailureCount() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  std::cout << testName << ": all checks passed\n";
  return EXIT_SUCCESS;
}

} // namespace aoctest

#endif
