#pragma once
// The malformed-input corpus of the granrad program (docs/reliability.md, "The corpus"): one row
// per case, each a few input files, a command line, the exit status and the parts of the one
// message it must print. Built from valid inputs changed in one place, so that each row fails
// for exactly the reason it names. Also the valid edge cases that must pass.
// Units: as in the inputs (m, K, s).
#include <string>
#include <utility>
#include <vector>

#include "verification/support/scene_text.hpp"

namespace granrad::testing::corpus {

using Files = std::vector<std::pair<std::string, std::string>>;  // (relative path, content)

struct Case {
  std::string name;
  Files files;                     // written into the case's empty directory (its working directory)
  std::vector<std::string> args;   // granrad's arguments
  int status = 1;                  // the exit status
  std::vector<std::string> says;   // each must appear in the one line on stderr (on stdout when status is 0)
  std::vector<std::string> makes;  // status 0: files that must exist afterwards (else nothing may be created)
};

// ---------------------------------------------------------------- valid inputs
// A steady scene: 4 x 3 x 2 cells, black walls at 300 K (xmin 1000 K), an absorbing medium, the
// DOM with 8 directions.
inline SceneText steady() {
  SceneText t = walled_box("corpus", "[0.4, 0.3, 0.2]", "[4, 3, 2]", "300.0");
  t.set("boundaries.xmin", "temperature", "1000.0");
  t.set("medium", "absorption", "1.0");
  t.set("medium", "temperature", "500.0");
  t.set("radiation", "n_theta", "2");
  t.set("radiation", "n_phi", "1");
  return t;
}
// Two inline spheres in a 1 x 0.5 x 0.25 m box, 10 steps.
inline SceneText particles() {
  SceneText t = walled_box("corpus", "[1.0, 0.5, 0.25]", "[4, 3, 2]", "300.0");
  t.set("radiation", "n_theta", "2");
  t.set("radiation", "n_phi", "1");
  t.set("[particles]", "name", "\"beads\"");
  t.set("[particles]", "spheres", "[[0.2, 0.2, 0.1, 0.05], [0.6, 0.3, 0.12, 0.04]]");
  t.set("[particles]", "temperature", "350.0");
  t.set("particles.material", "density", "2500.0");
  t.set("particles.material", "heat_capacity", "800.0");
  t.set("particles.material", "conductivity", "1.2");
  t.set("particles.material", "emissivity", "0.9");
  t.set("time", "dt", "0.1");
  t.set("time", "end", "1.0");
  return t;
}
// The same spheres from the packing CSV p.csv.
inline SceneText from_packing(const std::string& file = "p.csv") {
  SceneText t = particles();
  t.erase("[particles]", "spheres");
  t.set("[particles]", "packing", "\"" + file + "\"");
  return t;
}
inline const std::string packing_csv = "x,y,z,r\n0.2,0.2,0.1,0.05\n0.6,0.3,0.12,0.04\n";
// Convection with a prescribed gas, and with the porous gas solver.
inline SceneText prescribed_gas() {
  SceneText t = particles();
  t.set("convection", "model", "\"ranz_marshall\"");
  t.set("gas", "model", "\"prescribed\"");
  t.set("gas", "temperature", "300.0");
  t.set("gas", "conductivity", "0.026");
  t.set("gas", "viscosity", "1.8e-5");
  t.set("gas", "density", "1.2");
  t.set("gas", "heat_capacity", "1005.0");
  return t;
}
inline SceneText porous_gas() {
  SceneText t = particles();
  t.set("convection", "model", "\"ranz_marshall\"");
  t.set("gas", "model", "\"porous\"");
  t.set("gas", "temperature", "300.0");
  return t;
}
// Contact conduction with the walls (each wall's conductivity given).
inline SceneText contacts() {
  SceneText t = particles();
  for (const char* side : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"})
    t.set(std::string("boundaries.") + side, "contact_conductivity", "1.0");
  t.set("contact", "model", "\"vargas_mccarthy\"");
  return t;
}
// PACK.toml: 5 spheres in a 3 x 3 x 6 cm box (settles in well under a second).
inline SceneText pack_spec() {
  SceneText t;
  t.set("", "count", "5");
  t.set("", "radius", "0.005");
  t.set("", "seed", "1");
  t.set("box", "min", "[0.0, 0.0, 0.0]");
  t.set("box", "max", "[0.03, 0.03, 0.06]");
  t.set("material", "density", "2500.0");
  t.set("material", "young", "1e7");
  t.set("material", "poisson", "0.25");
  t.set("material", "restitution", "0.5");
  t.set("material", "friction", "0.3");
  return t;
}
inline const std::string stats_box = "0,0,0,1,0.5,0.25";

// ---------------------------------------------------------------- case makers
// A scene that `granrad run` must reject naming `key`.
inline Case scene(const std::string& name, const SceneText& t, const std::string& key, const std::string& problem,
                  Files more = {}) {
  more.insert(more.begin(), {"s.toml", t.str()});
  return {name, more, {"run", "s.toml", "--out", "out"}, 1, {"s.toml: key '" + key + "': ", problem}, {}};
}
// A scene rejected as a whole file (no key): syntax, nesting, size.
inline Case scene_file(const std::string& name, const std::string& text, const std::string& problem) {
  return {name, {{"s.toml", text}}, {"check", "s.toml"}, 1, {"granrad: error: s.toml: ", problem}, {}};
}
// A packing CSV p.csv, read through a scene, rejected naming `where` (a row, a line).
inline Case csv(const std::string& name, const std::string& text, const std::string& where,
                const std::string& problem) {
  return {name, {{"s.toml", from_packing().str()}, {"p.csv", text}}, {"run", "s.toml", "--out", "out"},
          1,    {"granrad: error: p.csv: " + where, problem},        {}};
}
// The same file read by `granrad stats`.
inline Case stats_csv(const std::string& name, const std::string& text, const std::string& where,
                      const std::string& problem) {
  return {name,
          {{"p.csv", text}},
          {"stats", "p.csv", "--box", stats_box, "--out", "o/st.json"},
          1,
          {"granrad: error: p.csv: " + where, problem},
          {}};
}
// A PACK file k.toml that `granrad pack` must reject naming `key`.
inline Case pack(const std::string& name, const SceneText& t, const std::string& key, const std::string& problem) {
  return {name,
          {{"k.toml", t.str()}},
          {"pack", "k.toml", "--out", "o/packing.csv"},
          1,
          {"k.toml: key '" + key + "': ", problem},
          {}};
}
// A command line with the valid inputs present.
inline Case command(const std::string& name, std::vector<std::string> args, int status, std::vector<std::string> says,
                    Files more = {}) {
  Files f{{"s.toml", steady().str()}, {"k.toml", pack_spec().str()}, {"p.csv", packing_csv}};
  f.insert(f.end(), more.begin(), more.end());
  return {name, f, std::move(args), status, std::move(says), {}};
}

std::vector<Case> bad_cases();  // reliability_corpus.cpp
std::vector<Case> valid_cases();

}  // namespace granrad::testing::corpus
