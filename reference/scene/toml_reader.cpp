#include "reference/scene/toml_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reference/core/error.hpp"
#include "reference/core/format.hpp"
#include "reference/scene/limits.hpp"

namespace granrad {

namespace {
std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}
}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()) {}

std::string TomlTable::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool TomlTable::has(const std::string& key) const { return table_->contains(key); }

void TomlTable::fail(const std::string& key, const std::string& problem) const {
  throw InputError(file_, key.empty() ? path_ : key_path(key), problem);
}

const toml::node& TomlTable::node(const std::string& key) const {
  const toml::node* n = table_->get(key);
  if (!n) fail(key, "missing (required)");
  used_->insert(key);
  return *n;
}

namespace {
double number_of(const TomlTable& t, const std::string& key, const toml::node& n) {
  double v;
  if (auto i = n.as_integer()) v = double(i->get());
  else if (auto f = n.as_floating_point()) v = f->get();
  else t.fail(key, "must be a number, got " + type_name(n));
  if (!std::isfinite(v)) t.fail(key, "must be finite, got " + show(v));
  return v;
}
}  // namespace

double TomlTable::get_double(const std::string& key) const { return number_of(*this, key, node(key)); }
double TomlTable::get_double(const std::string& key, double fallback) const {
  return has(key) ? get_double(key) : fallback;
}

int TomlTable::get_int(const std::string& key) const {
  const auto& n = node(key);
  auto i = n.as_integer();
  if (!i) fail(key, "must be an integer, got " + type_name(n));
  const long long v = i->get();
  if (v < -1000000000LL || v > 1000000000LL) fail(key, "integer out of range: " + std::to_string(v));
  return int(v);
}
int TomlTable::get_int(const std::string& key, int fallback) const {
  return has(key) ? get_int(key) : fallback;
}

bool TomlTable::get_bool(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& n = node(key);
  auto b = n.as_boolean();
  if (!b) fail(key, "must be true or false, got " + type_name(n));
  return b->get();
}

std::string TomlTable::get_string(const std::string& key) const {
  const auto& n = node(key);
  auto s = n.as_string();
  if (!s) fail(key, "must be a string, got " + type_name(n));
  return s->get();
}
std::string TomlTable::get_string(const std::string& key, const std::string& fallback) const {
  return has(key) ? get_string(key) : fallback;
}

std::vector<double> TomlTable::get_doubles(const std::string& key) const {
  const auto& n = node(key);
  auto a = n.as_array();
  if (!a) fail(key, "must be an array of numbers, got " + type_name(n));
  std::vector<double> v;
  for (std::size_t i = 0; i < a->size(); ++i)
    v.push_back(number_of(*this, key + "[" + std::to_string(i) + "]", *a->get(i)));
  return v;
}

std::vector<int> TomlTable::get_ints(const std::string& key) const {
  const auto& n = node(key);
  auto a = n.as_array();
  if (!a) fail(key, "must be an array of integers, got " + type_name(n));
  std::vector<int> v;
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto e = a->get(i)->as_integer();
    if (!e) fail(key, "element " + std::to_string(i) + " must be an integer, got " + type_name(*a->get(i)));
    const long long x = e->get();
    if (x < -1000000000LL || x > 1000000000LL)
      fail(key, "element " + std::to_string(i) + ": integer out of range: " + std::to_string(x));
    v.push_back(int(x));
  }
  return v;
}

std::array<double, 3> TomlTable::get_vec3(const std::string& key) const {
  auto v = get_doubles(key);
  if (v.size() != 3) fail(key, "must have 3 components [x, y, z], got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

std::vector<std::vector<double>> TomlTable::get_rows(const std::string& key, std::size_t width) const {
  const auto& n = node(key);
  auto a = n.as_array();
  if (!a) fail(key, "must be an array of arrays, got " + type_name(n));
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    auto inner = a->get(i)->as_array();
    if (!inner) fail(k, "must be an array of " + std::to_string(width) + " numbers");
    if (inner->size() != width)
      fail(k, "must have " + std::to_string(width) + " numbers, got " + std::to_string(inner->size()));
    std::vector<double> row;
    for (std::size_t j = 0; j < inner->size(); ++j)
      row.push_back(number_of(*this, k + "[" + std::to_string(j) + "]", *inner->get(j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

bool TomlTable::is_array(const std::string& key) const {
  const toml::node* n = table_->get(key);
  return n && n->is_array();
}

TomlTable TomlTable::get_table(const std::string& key) const {
  const auto& n = node(key);
  auto t = n.as_table();
  if (!t) fail(key, "must be a table, got " + type_name(n));
  return TomlTable(*t, file_, key_path(key));
}

std::vector<TomlTable> TomlTable::get_tables(const std::string& key) const {
  const auto& n = node(key);
  auto a = n.as_array();
  if (!a) fail(key, "must be an array of tables ([[" + key_path(key) + "]]), got " + type_name(n));
  std::vector<TomlTable> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto t = a->get(i)->as_table();
    if (!t) fail(key, "element " + std::to_string(i) + " must be a table");
    out.emplace_back(*t, file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void TomlTable::finish() const {
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (!used_->count(key)) fail(key, "unknown or unused key (not valid here, or not used by the chosen model)");
  }
}

double require_positive(const TomlTable& t, const std::string& key, double v) {
  if (!(v > 0)) t.fail(key, "must be positive, got " + show(v));
  if (v < limits::min_magnitude || v > limits::max_magnitude)
    t.fail(key, "must lie in [" + show(limits::min_magnitude) + ", " + show(limits::max_magnitude) + "] (powers of " +
                    show(v) + " over- or underflow a double), got " + show(v));
  return v;
}
double require_nonnegative(const TomlTable& t, const std::string& key, double v) {
  if (!(v >= 0)) t.fail(key, "must be non-negative, got " + show(v));
  if (v != 0 && (v < limits::min_magnitude || v > limits::max_magnitude))
    t.fail(key, "must be 0 or lie in [" + show(limits::min_magnitude) + ", " + show(limits::max_magnitude) +
                    "] (powers of " + show(v) + " over- or underflow a double), got " + show(v));
  return v;
}
double require_temperature(const TomlTable& t, const std::string& key, double v, bool zero_allowed) {
  if (zero_allowed ? !(v >= 0) : !(v > 0))
    t.fail(key, std::string("must be ") + (zero_allowed ? "non-negative" : "positive") + ", got " + show(v));
  if (v > limits::max_temperature) {
    const double emitted = 5.670374419e-8 * v * v * v * v;  // sigma T^4 [W/m^2]
    t.fail(key, "at most " + show(limits::max_temperature) + " K (sigma T^4 " +
                    (std::isfinite(emitted) ? "= " + show(emitted) + " W/m^2" : std::string("overflows a double")) +
                    "), got " + show(v));
  }
  return v;
}
double require_emissivity(const TomlTable& t, const std::string& key, double v) {
  if (!(v > 0 && v <= 1)) t.fail(key, "emissivity must be in (0, 1], got " + show(v));
  return v;
}
double require_coordinate(const TomlTable& t, const std::string& key, double v) {
  if (!(std::abs(v) <= limits::max_coordinate))
    t.fail(key, "coordinates must lie within +-" + show(limits::max_coordinate) + " m, got " + show(v));
  return v;
}
int require_at_least(const TomlTable& t, const std::string& key, int v, int lo) {
  if (v < lo) t.fail(key, "must be at least " + std::to_string(lo) + ", got " + std::to_string(v));
  return v;
}
const std::string& require_choice(const TomlTable& t, const std::string& key, const std::string& v,
                                  const std::vector<std::string>& valid) {
  for (const auto& c : valid)
    if (c == v) return v;
  std::string list;
  for (const auto& c : valid) list += (list.empty() ? "" : ", ") + c;
  t.fail(key, "unknown value '" + v + "'; valid: " + list);
}

namespace {
// The deepest nesting in a TOML text, found without parsing it: the parts of a dotted key
// (dots in one run of key characters) and the brackets and braces open at once, outside
// strings and comments. A conservative bound on how deep the parser will recurse.
struct Nesting {
  int depth = 0;
  std::size_t line = 0;
};
Nesting toml_nesting(const std::string& text) {
  Nesting worst;
  std::size_t line = 1;
  int open = 0, dots = 0;
  auto note = [&](int d) {
    if (d > worst.depth) worst = {d, line};
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      dots = 0;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      // Skip a string: basic or literal, single-line or multi-line (""" or '''); an
      // unterminated one ends the scan of its line (the parser reports it).
      const std::size_t w = text.compare(i, 3, std::string(3, c)) == 0 ? 3 : 1;
      std::size_t j = i + w;
      while (j < text.size() && text.compare(j, w, std::string(w, c)) != 0) {
        if (text[j] == '\n') {
          if (w == 1) break;
          ++line;
        }
        if (c == '"' && text[j] == '\\') {  // an escaped character, e.g. \" (or a line-ending backslash)
          if (j + 1 < text.size() && text[j + 1] == '\n') ++line;
          ++j;
        }
        ++j;
      }
      if (j < text.size() && text[j] == '\n')
        i = j - 1;  // the newline is counted above
      else
        i = std::min(text.size(), j + w) - 1;
    } else if (c == '[' || c == '{') {
      note(++open);
      dots = 0;
    } else if (c == ']' || c == '}') {
      open = std::max(0, open - 1);
      dots = 0;
    } else if (c == '=' || c == ',') {
      dots = 0;
    } else if (c == '.') {
      note(open + ++dots + 1);
    }
  }
  return worst;
}
}  // namespace

toml::table parse_toml_text(const std::string& text, const std::string& source_name) {
  const Nesting n = toml_nesting(text);
  if (n.depth > limits::max_toml_depth)
    throw InputError(source_name, "",
                     "line " + std::to_string(n.line) + ": keys or values nested " + std::to_string(n.depth) +
                         " levels deep (at most " + std::to_string(limits::max_toml_depth) + ")");
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_name, "",
                     "TOML syntax error at line " + std::to_string(b.line) + ", column " + std::to_string(b.column) +
                         ": " + std::string(e.description()));
  }
}

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::is_directory(st)) throw InputError(path, "", "is a directory, not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open " + what);
  if (!ec && std::filesystem::is_regular_file(st)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
      throw InputError(path, "",
                       what + " has " + std::to_string(size) + " bytes (at most " + std::to_string(max_bytes) + ")");
  }
  // Read in blocks so that a pipe or device without a size also stops at the limit.
  std::string text;
  char block[65536];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    text.append(block, std::size_t(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(path, "", what + " is larger than " + std::to_string(max_bytes) + " bytes");
  }
  return text;
}

}  // namespace granrad
