#include "reference/core/error.hpp"

namespace granrad {

namespace {
std::string format_input(const std::string& file, const std::string& key, const std::string& problem) {
  std::string s = file;
  if (!key.empty()) s.append(": key '").append(key).append("'");
  s.append(": ").append(problem);
  return s;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& key, const std::string& problem)
    : std::runtime_error(format_input(file, key, problem)), file_(file), key_(key) {}

SolverError::SolverError(const std::string& solver, const std::string& problem)
    : std::runtime_error(solver + ": " + problem) {}

}  // namespace granrad
