#pragma once
// Errors granrad reports to users. InputError names the file, the key (or row) and the
// problem; SolverError says which solver stopped and why. Both end a run with a non-zero
// exit status before any output is written.
#include <stdexcept>
#include <string>

namespace granrad {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, const std::string& problem);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
};

class SolverError : public std::runtime_error {
 public:
  SolverError(const std::string& solver, const std::string& problem);
};

}  // namespace granrad
