#include "reference/particles/particle_set.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "reference/core/error.hpp"
#include "reference/core/format.hpp"
#include "reference/scene/limits.hpp"

namespace granrad {

void ParticleSet::resize(std::size_t n) {
  id.resize(n);
  x.resize(n);
  y.resize(n);
  z.resize(n);
  r.resize(n);
  T.resize(n * std::size_t(n_shell));
  passes.resize(n);
  active.resize(n, 1);
  Q_rad.resize(n);
  Q_conv.resize(n);
  Q_contact.resize(n);
  Q_eff.resize(n);
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// A decimal number as the packing CSV allows it: [+-] digits [. digits] [(e|E) [+-] digits], at
// least one digit before the exponent; strtod alone would also take hexadecimal floats,
// "inf" and "nan".
bool is_decimal(const std::string& s) {
  std::size_t i = 0, digits = 0;
  auto is_digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  while (is_digit(i)) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (is_digit(i)) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!is_digit(i)) return false;
    while (is_digit(i)) ++i;
  }
  return i == s.size();
}

}  // namespace

std::vector<SphereRecord> read_packing_csv(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::is_directory(st)) throw InputError(path, "", "is a directory, not a packing file");
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the packing file");
  if (!ec && std::filesystem::is_regular_file(st)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > limits::max_csv_bytes)
      throw InputError(path, "",
                       "the packing file has " + std::to_string(size) + " bytes (at most " +
                           std::to_string(limits::max_csv_bytes) + ")");
  }
  std::string line;
  std::size_t lineno = 0;
  // Header (skipping blank lines and '#' comments).
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    // A UTF-8 byte-order mark (some spreadsheet exports write one) is not part of the first column's name.
    if (lineno == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t\r")] == '#') continue;
    header = split(line);
    break;
  }
  if (header.empty()) throw InputError(path, "", "empty packing file (expected a header x,y,z,r[,T][,id])");
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    if (h != "x" && h != "y" && h != "z" && h != "r" && h != "T" && h != "id")
      throw InputError(path, "", "line " + std::to_string(lineno) + ": unknown column '" + h + "' (valid: x, y, z, r, T, id)");
    if (col.count(h)) throw InputError(path, "", "line " + std::to_string(lineno) + ": duplicate column '" + h + "'");
    col[h] = i;
  }
  for (const char* need : {"x", "y", "z", "r"})
    if (!col.count(need)) throw InputError(path, "", std::string("missing column '") + need + "' in the header");
  std::vector<SphereRecord> out;
  std::set<long long> ids;
  std::size_t row = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    ++row;
    if (double(row) > limits::max_particles)
      throw InputError(path, "",
                       "more than " + show(limits::max_particles) + " spheres (row " + std::to_string(row) + ", line " +
                           std::to_string(lineno) + ")");
    const std::string where = "row " + std::to_string(row) + " (line " + std::to_string(lineno) + ")";
    auto v = split(line);
    if (v.size() != header.size())
      throw InputError(path, "", where + ": expected " + std::to_string(header.size()) + " values, got " + std::to_string(v.size()));
    auto number = [&](const std::string& name) {
      const std::string& s = v[col[name]];
      char* end = nullptr;
      errno = 0;
      const double d = std::strtod(s.c_str(), &end);
      if (s.empty() || !is_decimal(s) || *end != '\0' || errno == ERANGE || !std::isfinite(d))
        throw InputError(path, "", where + ": column '" + name + "': not a finite number: '" + s + "'");
      return d;
    };
    SphereRecord rec{number("x"), number("y"), number("z"), number("r"), NAN, -1, row};
    if (!(rec.r > 0)) throw InputError(path, "", where + ": radius r must be positive, got " + v[col["r"]]);
    // Areas and volumes are r^2 and r^3: a radius of 1e-300 m underflows them to 0.
    if (!(rec.r >= limits::min_length))
      throw InputError(path, "",
                       where + ": radius r = " + v[col["r"]] + " m is below " + show(limits::min_length) + " m");
    for (const char* c : {"x", "y", "z"})
      if (!(std::abs(number(c)) <= limits::max_coordinate))
        throw InputError(path, "",
                         where + ": column '" + c + "': coordinates must lie within +-" + show(limits::max_coordinate) +
                             " m, got " + v[col[c]]);
    if (col.count("T")) {
      rec.T = number("T");
      if (!(rec.T > 0)) throw InputError(path, "", where + ": temperature T must be positive [K], got " + v[col["T"]]);
      if (!(rec.T <= limits::max_temperature))
        throw InputError(
            path, "",
            where + ": temperature T must be at most " + show(limits::max_temperature) + " K, got " + v[col["T"]]);
    }
    if (col.count("id")) {
      const std::string& s = v[col["id"]];
      char* end = nullptr;
      errno = 0;
      const long long id = std::strtoll(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || errno == ERANGE || id < 0)
        throw InputError(path, "", where + ": column 'id': not a non-negative integer: '" + s + "'");
      if (!ids.insert(id).second) throw InputError(path, "", where + ": duplicate id " + s);
      rec.id = id;
    }
    out.push_back(rec);
  }
  if (out.empty()) throw InputError(path, "", "no particles (only a header)");
  return out;
}

}  // namespace granrad
