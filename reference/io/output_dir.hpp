#pragma once
// An output directory that is never half-written: files go to a hidden staging directory
// beside the target and are moved into place only by commit(); if the run fails first, the
// staging directory is removed and the target is left as it was (not even created).
#include <filesystem>
#include <string>

namespace granrad {

class OutputDir {
 public:
  explicit OutputDir(const std::filesystem::path& target);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  void commit();  // move every staged file into the target (created if missing)
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace granrad
