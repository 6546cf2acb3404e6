#include "reference/io/output_dir.hpp"

#include <pthread.h>
#include <unistd.h>

#include <csignal>

#include "reference/core/error.hpp"

namespace granrad {

namespace fs = std::filesystem;

namespace {

// Absolute, without "." or ".." and without a trailing separator ("out/" names "out").
fs::path normalised(const fs::path& p, const std::string& option) {
  if (p.empty()) throw InputError("command line", option, "is empty: give a directory (e.g. --out results)");
  fs::path t = fs::absolute(p).lexically_normal();
  if (t.filename().empty() && t != t.root_path()) t = t.parent_path();
  return t;
}

bool exists_no_follow(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

// The target must be a directory or absent; each file granrad writes must be absent or a file.
void check_names(const fs::path& target, const std::string& given, const std::vector<std::string>& names,
                 const std::string& option) {
  std::error_code ec;
  const auto st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_directory(st)) throw InputError(given, option, "exists and is not a directory");
  if (!fs::exists(st)) return;
  for (const auto& n : names) {
    const fs::path p = target / n;
    if (fs::is_directory(fs::status(p, ec)))
      throw InputError(given, option,
                       "holds a directory named '" + n + "' where granrad writes that file; nothing was written");
    if (exists_no_follow(p) && !fs::is_regular_file(fs::status(p, ec)) && !fs::is_symlink(fs::symlink_status(p, ec)))
      throw InputError(given, option, "'" + n + "' exists and is not a regular file; nothing was written");
  }
}

// Where the staging directory goes: inside the target if it exists, else in its nearest
// existing ancestor (which must be a directory).
fs::path staging_path(const fs::path& target, const std::string& given, const std::string& option) {
  std::error_code ec;
  const std::string pid = std::to_string(::getpid());
  if (fs::is_directory(fs::status(target, ec))) return target / (".granrad-staging-" + pid);
  fs::path parent = target.parent_path();
  while (!exists_no_follow(parent) && parent != parent.parent_path()) parent = parent.parent_path();
  if (!fs::is_directory(fs::status(parent, ec)))
    throw InputError(given, option, "cannot be created: " + parent.string() + " is not a directory");
  return parent / ("." + target.filename().string() + ".granrad-staging-" + pid);
}

void make_staging(const fs::path& staging, const std::string& given, const std::string& option) {
  std::error_code ec;
  if (!fs::create_directory(staging, ec) || ec)
    throw InputError(given, option,
                     "cannot write there (making " + staging.filename().string() + " in " +
                         staging.parent_path().string() + " failed: " + (ec ? ec.message() : "it exists") + ")");
}

}  // namespace

TerminationSignalsHeld::TerminationSignalsHeld() {
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  ::pthread_sigmask(SIG_BLOCK, &block, &old_);
}

TerminationSignalsHeld::~TerminationSignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

void OutputDir::check(const fs::path& target, const std::vector<std::string>& names, const std::string& option) {
  const fs::path t = normalised(target, option);
  check_names(t, target.string(), names, option);
  const fs::path staging = staging_path(t, target.string(), option);
  // The probe directory lives for microseconds; SIGINT and SIGTERM wait until it is gone, so
  // that a program ended by one leaves nothing behind.
  const TerminationSignalsHeld held;
  make_staging(staging, target.string(), option);
  std::error_code ec;
  fs::remove_all(staging, ec);
}

OutputDir::OutputDir(const fs::path& target, const std::vector<std::string>& names, const std::string& option)
    : target_(normalised(target, option)), given_(target.string()), option_(option) {
  check_names(target_, given_, names, option_);
  const fs::path staging = staging_path(target_, given_, option_);
  make_staging(staging, given_, option_);
  staging_ = staging;
}

OutputDir::~OutputDir() {
  if (staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputDir::verify() const {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(staging_)) names.push_back(e.path().filename().string());
  check_names(target_, given_, names, option_);
}

void OutputDir::commit() {
  std::error_code ec;
  if (!exists_no_follow(target_)) {
    // The missing parents are made now; if the move then fails they are removed again.
    fs::path top = target_.parent_path();
    while (!exists_no_follow(top.parent_path()) && top.parent_path() != top) top = top.parent_path();
    const bool made_parents = !exists_no_follow(target_.parent_path());
    fs::create_directories(target_.parent_path(), ec);
    if (ec) throw InputError(given_, option_, "cannot create the directory: " + ec.message() + "; nothing was written");
    fs::rename(staging_, target_, ec);
    if (!ec) {
      committed_ = true;
      staging_.clear();
      return;
    }
    if (!fs::is_directory(fs::status(target_))) {
      std::error_code ignore;
      if (made_parents) fs::remove_all(top, ignore);
      throw InputError(given_, option_,
                       "cannot move the outputs into place: " + ec.message() + "; nothing was written");
    }
    // Someone made the target meanwhile: move the files one by one, below.
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(staging_)) names.push_back(e.path().filename().string());
  check_names(target_, given_, names, option_);
  // Old files aside (into the staging directory), new files in; on a failure, back again.
  const fs::path aside = staging_ / ".previous";
  fs::create_directory(aside, ec);
  if (ec) throw InputError(given_, option_, "cannot prepare the move: " + ec.message() + "; nothing was written");
  std::vector<std::string> moved_aside, moved_in;
  auto undo = [&](const std::string& what, const std::string& name) {
    std::error_code ignore;
    for (const auto& n : moved_in) fs::rename(target_ / n, staging_ / n, ignore);
    for (const auto& n : moved_aside) fs::rename(aside / n, target_ / n, ignore);
    throw InputError(given_, option_,
                     "cannot " + what + " " + name + ": " + ec.message() + "; the directory is as it was");
  };
  for (const auto& n : names) {
    if (!exists_no_follow(target_ / n)) continue;
    fs::rename(target_ / n, aside / n, ec);
    if (ec) undo("move aside the old", n);
    moved_aside.push_back(n);
  }
  for (const auto& n : names) {
    fs::rename(staging_ / n, target_ / n, ec);
    if (ec) undo("move into place", n);
    moved_in.push_back(n);
  }
  committed_ = true;
}

}  // namespace granrad
