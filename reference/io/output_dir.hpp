#pragma once
// An output directory that is never half-written (docs/reliability.md, "All or nothing"):
// files go to a hidden staging directory and are moved into place only by commit(); if the
// run fails first, the staging directory is removed and the target is left as it was (not
// even created). commit() itself is all or nothing: it first checks every file's place, then
// moves the old files aside, the new ones in, and on any failure moves the new ones out and
// the old ones back.
//
// Where the staging directory is made: inside the target when the target exists (so a
// writable target in a read-only parent works, and the moves stay on one file system), else in
// the nearest existing ancestor (so that a failed run creates no directory at all).
//
// check() is the same test of the place without making anything that stays: a command runs it
// before computing, and makes its OutputDir only when it has something to write.
// Errors are InputError naming the target and `option` (the command-line option that gave it).
#include <filesystem>
#include <string>
#include <vector>

#include <csignal>

namespace granrad {

// While alive, SIGINT and SIGTERM are held back (blocked for the calling thread, delivered when
// it ends), so that a step which must not be cut short (moving outputs into place, a probe
// directory that must not be left behind) completes before the signal is handled.
class TerminationSignalsHeld {
 public:
  TerminationSignalsHeld();
  ~TerminationSignalsHeld();
  TerminationSignalsHeld(const TerminationSignalsHeld&) = delete;
  TerminationSignalsHeld& operator=(const TerminationSignalsHeld&) = delete;

 private:
  sigset_t old_;
};

class OutputDir {
 public:
  // `names`: the files the command will write (each is checked not to be a directory).
  explicit OutputDir(const std::filesystem::path& target, const std::vector<std::string>& names = {},
                     const std::string& option = "--out");
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Throws unless `target` can receive `names`: not empty, not an existing non-directory, no
  // name an existing directory, and a staging directory can be made (made and removed again).
  static void check(const std::filesystem::path& target, const std::vector<std::string>& names,
                    const std::string& option = "--out");

  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  void verify() const;  // throws if a staged file's place in the target is now a directory
  void commit();        // move every staged file into the target (created if missing), all or nothing
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_, staging_;
  std::string given_, option_;
  bool committed_ = false;
};

}  // namespace granrad
