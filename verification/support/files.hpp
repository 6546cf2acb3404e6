#pragma once
// Test helpers: whole-file reading and writing, and granrad's command line run in-process.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/cli/cli.hpp"

namespace granrad::testing {

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `file`, creating missing parent directories.
inline void write_file(const std::filesystem::path& file, const std::string& text) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
}

struct CliResult {
  int status;
  std::string out, err;
};
// `granrad ARGS...` in-process (granrad_main), capturing stdout and stderr.
inline CliResult run_granrad(std::vector<std::string> args) {
  args.insert(args.begin(), "granrad");
  std::ostringstream out, err;
  const int status = granrad_main(args, out, err);
  return {status, out.str(), err.str()};
}

}  // namespace granrad::testing
