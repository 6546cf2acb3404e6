#include "reference/particles/particle_set.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "reference/core/error.hpp"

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

}  // namespace

std::vector<SphereRecord> read_packing_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the packing file");
  std::string line;
  std::size_t lineno = 0;
  // Header (skipping blank lines and '#' comments).
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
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
    const std::string where = "row " + std::to_string(row) + " (line " + std::to_string(lineno) + ")";
    auto v = split(line);
    if (v.size() != header.size())
      throw InputError(path, "", where + ": expected " + std::to_string(header.size()) + " values, got " + std::to_string(v.size()));
    auto number = [&](const std::string& name) {
      const std::string& s = v[col[name]];
      char* end = nullptr;
      errno = 0;
      const double d = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
        throw InputError(path, "", where + ": column '" + name + "': not a finite number: '" + s + "'");
      return d;
    };
    SphereRecord rec{number("x"), number("y"), number("z"), number("r"), NAN, -1, row};
    if (!(rec.r > 0)) throw InputError(path, "", where + ": radius r must be positive, got " + v[col["r"]]);
    if (col.count("T")) {
      rec.T = number("T");
      if (!(rec.T > 0)) throw InputError(path, "", where + ": temperature T must be positive [K], got " + v[col["T"]]);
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
