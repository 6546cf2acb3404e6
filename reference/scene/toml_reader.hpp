#pragma once
// Strict reading of TOML tables for scene files: every value is type-checked and finite,
// every key that is read is recorded, and finish() rejects the keys nobody read (an unused
// scene key is an error, never silently ignored). Errors are InputError naming the file
// and the full dotted key.
#include <toml++/toml.h>

#include <array>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "reference/core/enum_names.hpp"
#include "reference/scene/limits.hpp"

namespace granrad {

class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string file, std::string path);

  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;  // "boundaries.xmin.emissivity"
  bool has(const std::string& key) const;

  double get_double(const std::string& key) const;  // required, finite (integers accepted)
  double get_double(const std::string& key, double fallback) const;
  int get_int(const std::string& key) const;
  int get_int(const std::string& key, int fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  std::vector<double> get_doubles(const std::string& key) const;  // array of finite numbers
  std::vector<int> get_ints(const std::string& key) const;
  std::array<double, 3> get_vec3(const std::string& key) const;
  // Array of arrays of finite numbers, each inner array of length `width`.
  std::vector<std::vector<double>> get_rows(const std::string& key, std::size_t width) const;
  bool is_array(const std::string& key) const;
  TomlTable get_table(const std::string& key) const;
  std::vector<TomlTable> get_tables(const std::string& key) const;  // array of tables

  // Throws for the first key of this table that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  const toml::node& node(const std::string& key) const;
  const toml::table* table_;
  std::string file_, path_;
  std::shared_ptr<std::set<std::string>> used_;
};

// Parses TOML text; a syntax error is an InputError naming `source_name`, the line and column.
// Text nested deeper than limits::max_toml_depth is rejected before parsing (the parser
// recurses per level).
toml::table parse_toml_text(const std::string& text, const std::string& source_name);
// The whole of a text file; an InputError naming `path` when it cannot be opened, is a
// directory, or is larger than `max_bytes`. `what` names the file's role in the message ("the
// scene file", "the PACK file").
std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes = limits::max_toml_bytes);

// Value checks with the standard messages. Positive magnitudes must lie in
// [limits::min_magnitude, limits::max_magnitude] (docs/reliability.md).
double require_positive(const TomlTable& t, const std::string& key, double v);     // v > 0
double require_nonnegative(const TomlTable& t, const std::string& key, double v);  // v >= 0
// A temperature [K]: > 0 (or >= 0 when `zero_allowed`) and at most limits::max_temperature.
double require_temperature(const TomlTable& t, const std::string& key, double v, bool zero_allowed = false);
// A coordinate [m]: |v| <= limits::max_coordinate.
double require_coordinate(const TomlTable& t, const std::string& key, double v);
double require_emissivity(const TomlTable& t, const std::string& key, double v);   // 0 < v <= 1
int require_at_least(const TomlTable& t, const std::string& key, int v, int lo);
// The choice must be one of `valid`; the message lists them.
const std::string& require_choice(const TomlTable& t, const std::string& key, const std::string& v,
                                  const std::vector<std::string>& valid);

// An option read as its enum (reference/core/enum_names.hpp): the keyword must be one of the
// enum's names; the message is require_choice's. Without the key: `fallback`.
template <NamedEnum E>
E get_choice(const TomlTable& t, const std::string& key) {
  const std::string v = t.get_string(key);
  require_choice(t, key, v, enum_names<E>());
  return *enum_from_name<E>(v);
}
template <NamedEnum E>
E get_choice(const TomlTable& t, const std::string& key, E fallback) {
  return t.has(key) ? get_choice<E>(t, key) : fallback;
}

}  // namespace granrad
