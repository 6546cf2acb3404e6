#include "reference/io/output_dir.hpp"

#include <unistd.h>

#include "reference/core/error.hpp"

namespace granrad {

namespace fs = std::filesystem;

namespace {
// Absolute, without "." or ".." and without a trailing separator ("out/" names "out").
fs::path normalised(const fs::path& p) {
  fs::path t = fs::absolute(p).lexically_normal();
  if (t.filename().empty() && t != t.root_path()) t = t.parent_path();
  return t;
}
}  // namespace

OutputDir::OutputDir(const fs::path& target) : target_(normalised(target)) {
  if (fs::exists(target_) && !fs::is_directory(target_))
    throw InputError(target.string(), "--out", "exists and is not a directory");
  // Stage in the nearest existing ancestor, so that a failed run creates no directory at all;
  // missing parents of the target are created by commit().
  fs::path parent = target_.parent_path();
  while (!fs::exists(parent) && parent != parent.parent_path()) parent = parent.parent_path();
  std::string name = ".";
  name.append(target_.filename().string()).append(".granrad-staging-").append(std::to_string(::getpid()));
  staging_ = parent / name;
  std::error_code ec;
  fs::create_directories(staging_, ec);
  if (ec) throw InputError(target.string(), "--out", "cannot create the output directory: " + ec.message());
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputDir::commit() {
  std::error_code ec;
  if (!fs::exists(target_)) {
    fs::create_directories(target_.parent_path(), ec);
    fs::rename(staging_, target_, ec);
    if (!ec) { committed_ = true; return; }
    fs::create_directories(target_, ec);
  }
  for (const auto& e : fs::directory_iterator(staging_)) {
    fs::rename(e.path(), target_ / e.path().filename(), ec);
    if (ec) throw InputError(target_.string(), "--out", "cannot move " + e.path().filename().string() + " into place: " + ec.message());
  }
  committed_ = true;
}

}  // namespace granrad
