// A temporary directory for one test, removed with everything in it when the test ends.
#pragma once

#include <string>

namespace facet::testing {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const noexcept { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `contents` to file(name) and returns its path.
  std::string write(const std::string& name, const std::string& contents) const;
  // The names of the files in the directory, sorted.
  std::string listing() const;

 private:
  std::string path_;
};

}  // namespace facet::testing
