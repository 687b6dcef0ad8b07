// A temporary directory owned by one test: created empty with a unique name under the system's
// temporary directory (<tmp>/flexwave-test-<name>-<pid>-XXXXXX, the suffix from mkdtemp, so two
// runs of the suite at once never share one) and removed with everything in it when the TempDir
// goes out of scope.
#pragma once

#include <filesystem>
#include <string>

namespace flexwave::test {

class TempDir {
 public:
  // name: a readable part of the directory's name (letters, digits, '-', '_').
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(TempDir&& other) noexcept;
  TempDir& operator=(TempDir&& other) noexcept;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  void remove() noexcept;

  std::filesystem::path path_;  // empty once moved from
};

}  // namespace flexwave::test
