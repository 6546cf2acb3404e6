// The rows of the corpus (reliability_corpus.hpp). Each bad row changes one thing of a valid
// input; the problem text is the part of the message that says what is wrong.
#include "verification/cli/reliability_corpus.hpp"

#include <string>

namespace granrad::testing::corpus {

namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// `count` random-looking spheres of radius r inside the particle scene's box, for sizes.
std::string many_spheres(int count, double r) {
  std::string t = "x,y,z,r\n";
  char line[128];
  for (long long i = 0; i < count; ++i) {
    const double fx = double((i * 7919) % 1000) / 1000.0, fy = double((i * 104729) % 997) / 997.0,
                 fz = double((i * 1299709) % 991) / 991.0;
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%g\n", 0.1 + 0.8 * fx, 0.1 + 0.3 * fy, 0.05 + 0.15 * fz, r);
    t += line;
  }
  return t;
}

const std::string unused = "unknown or unused key";
const std::string missing = "missing";

void file_rows(std::vector<Case>& c) {
  const std::string s = steady().str();
  c.push_back(scene_file("toml syntax error", s + "x = = 1\n", "TOML syntax error at line"));
  c.push_back(
      scene_file("toml deep dotted key", "x" + repeat(".a", 100000) + " = 1\n" + s, "line 1: keys or values nested"));
  c.push_back(
      scene_file("toml deep arrays", "x = " + repeat("[", 1000) + repeat("]", 1000) + "\n" + s, "nested 1000 levels"));
  c.push_back(scene_file("toml deep inline tables", "x = " + repeat("{a = ", 500) + "1" + repeat("}", 500) + "\n" + s,
                         "nested 500 levels"));
  c.push_back(scene_file("toml deep table header", "[" + repeat("a.", 80) + "b]\n", "nested 82 levels"));
  c.push_back(scene_file("scene file too large", "# " + std::string(std::size_t(65) << 20, 'x') + "\n",
                         "bytes (at most 67108864)"));
  c.push_back(scene("unknown top-level key", steady().set("", "titel", "\"x\""), "titel", unused));
  c.push_back(scene("title not a string", SceneText(steady()).set("", "title", "5"), "title", "must be a string"));
  c.push_back(scene("nan value", SceneText(steady()).set("domain", "max", "[nan, 0.3, 0.2]"), "domain.max[0]",
                    "must be finite"));
  c.push_back(scene("inf value", SceneText(steady()).set("medium", "absorption", "inf"), "medium.absorption",
                    "must be finite"));
  c.push_back(scene("integer out of range", SceneText(steady()).set("mesh", "cells", "[3000000000, 3, 2]"),
                    "mesh.cells", "integer out of range"));
}

void geometry_rows(std::vector<Case>& c) {
  auto s = [] { return steady(); };
  c.push_back(scene("domain.max missing", s().erase("domain", "max"), "domain.max", missing));
  c.push_back(scene("domain.max two components", s().set("domain", "max", "[0.4, 0.3]"), "domain.max",
                    "must have 3 components"));
  c.push_back(scene("domain max below min", s().set("domain", "max", "[0.4, 0.0, 0.2]"), "domain.max",
                    "must exceed min along y"));
  c.push_back(scene("domain coordinate 1e20 m", s().set("domain", "max", "[1e20, 0.3, 0.2]"), "domain.max[0]",
                    "coordinates must lie within +-1e+18 m"));
  c.push_back(scene("domain extent 1e-200 m", s().set("domain", "max", "[4e-200, 0.3, 0.2]"), "domain.max",
                    "the extent along x is 4e-200 m"));
  c.push_back(scene("domain.min string element", s().set("domain", "min", "[0.0, \"a\", 0.0]"), "domain.min[1]",
                    "must be a number, got a string"));
  c.push_back(scene("domain unknown key", s().set("domain", "size", "1.0"), "domain.size", unused));
  c.push_back(scene("mesh.cells zero", s().set("mesh", "cells", "[0, 3, 2]"), "mesh.cells", "must be at least 1"));
  c.push_back(scene("mesh.cells per axis", s().set("mesh", "cells", "[2000000, 1, 1]"), "mesh.cells",
                    "at most 1000000 cells per axis"));
  c.push_back(
      scene("mesh total cells", s().set("mesh", "cells", "[1000, 1000, 100]"), "mesh", "too many cells: 100000000"));
  c.push_back(
      scene("mesh.cells two entries", s().set("mesh", "cells", "[4, 3]"), "mesh.cells", "must be [nx, ny, nz]"));
  c.push_back(
      scene("mesh.cells float", s().set("mesh", "cells", "[4.0, 3, 2]"), "mesh.cells", "element 0 must be an integer"));
  c.push_back(scene("mesh.x two descriptions", s().set("mesh", "x", "{ cells = 4, faces = [0.0, 0.4] }"), "mesh.x",
                    "give exactly one of"));
  c.push_back(scene("mesh.x.faces not increasing", s().set("mesh", "x", "{ faces = [0.0, 0.3, 0.2, 0.4] }"),
                    "mesh.x.faces", "increase strictly"));
  c.push_back(scene("mesh.x.faces ends", s().set("mesh", "x", "{ faces = [0.0, 0.3] }"), "mesh.x.faces",
                    "must start at the domain's min"));
  c.push_back(
      scene("mesh.x.faces one face", s().set("mesh", "x", "{ faces = [0.0] }"), "mesh.x.faces", "at least two"));
  c.push_back(scene("mesh segments lengths", s().set("mesh", "x", "{ segments = [{ length = 0.3, cells = 2 }] }"),
                    "mesh.x.segments", "lengths add up to 0.3 m"));
  c.push_back(scene("mesh segments sum past the axis limit",
                    s().set("mesh", "x",
                            "{ segments = [" + repeat("{ length = 0.1, cells = 1000000 }, ", 3) +
                                "{ length = 0.1, cells = 1000000 }] }"),
                    "mesh.x.segments", "at most 1000000 cells per axis, the segments have 2000000"));
  c.push_back(scene("mesh segment grading",
                    s().set("mesh", "x", "{ segments = [{ length = 0.4, cells = 2, grading = -1.0 }] }"),
                    "mesh.x.segments[0].grading", "must be positive"));
  c.push_back(scene("mesh segment cells", s().set("mesh", "x", "{ segments = [{ length = 0.4, cells = 0 }] }"),
                    "mesh.x.segments[0].cells", "at least 1"));
  c.push_back(scene("mesh segment unknown key",
                    s().set("mesh", "x", "{ segments = [{ length = 0.4, cells = 2, ratio = 1 }] }"),
                    "mesh.x.segments[0].ratio", unused));
  c.push_back(
      scene("mesh.cells with all axis tables",
            s().set("mesh", "x", "{ cells = 4 }").set("mesh", "y", "{ cells = 3 }").set("mesh", "z", "{ cells = 2 }"),
            "mesh.cells", unused));
  c.push_back(
      scene("mesh axis missing", s().erase("mesh", "cells").set("mesh", "x", "{ cells = 4 }"), "mesh.y", "missing"));
  // [boundaries]
  c.push_back(scene("boundaries side missing", s().erase("boundaries.zmax"), "boundaries.zmax", missing));
  c.push_back(
      scene("boundaries unknown side", s().set("boundaries.top", "type", "\"wall\""), "boundaries.top", unused));
  c.push_back(scene("boundary type", s().set("boundaries.xmin", "type", "\"mirror\""), "boundaries.xmin.type",
                    "unknown value 'mirror'"));
  c.push_back(scene("boundary emissivity above 1", s().set("boundaries.xmin", "emissivity", "1.5"),
                    "boundaries.xmin.emissivity", "emissivity must be in (0, 1]"));
  c.push_back(scene("boundary emissivity 0", s().set("boundaries.xmax", "emissivity", "0.0"),
                    "boundaries.xmax.emissivity", "emissivity must be in (0, 1]"));
  c.push_back(scene("boundary temperature negative", s().set("boundaries.xmin", "temperature", "-1.0"),
                    "boundaries.xmin.temperature", "must be non-negative"));
  c.push_back(scene("boundary temperature 1e300 K", s().set("boundaries.xmin", "temperature", "1e300"),
                    "boundaries.xmin.temperature", "at most 100000 K"));
  c.push_back(scene("boundary temperature missing", s().erase("boundaries.ymin", "temperature"),
                    "boundaries.ymin.temperature", "give 'temperature' [K] or a 'temperature_profile'"));
  c.push_back(scene("boundary temperature and profile",
                    s().set("boundaries.ymin", "temperature_profile", "{ axis = \"x\", coefficients = [300.0] }"),
                    "boundaries.ymin.temperature_profile", "give only one"));
  auto profiled = [&](const std::string& profile) {
    return s().erase("boundaries.ymin", "temperature").set("boundaries.ymin", "temperature_profile", profile);
  };
  c.push_back(scene("profile axis normal to the wall", profiled("{ axis = \"y\", coefficients = [300.0] }"),
                    "boundaries.ymin.temperature_profile.axis", "must lie in the wall's plane"));
  c.push_back(scene("profile no coefficients", profiled("{ axis = \"x\", coefficients = [] }"),
                    "boundaries.ymin.temperature_profile.coefficients", "needs 1 to 8 coefficients"));
  c.push_back(scene("profile nine coefficients",
                    profiled("{ axis = \"x\", coefficients = [1, 1, 1, 1, 1, 1, 1, 1, 1] }"),
                    "boundaries.ymin.temperature_profile.coefficients", "needs 1 to 8 coefficients"));
  c.push_back(scene("profile negative", profiled("{ axis = \"x\", coefficients = [300.0, -1000.0] }"),
                    "boundaries.ymin.temperature_profile", "K is not positive"));
  c.push_back(scene("profile too hot", profiled("{ axis = \"x\", coefficients = [300.0, 1e7] }"),
                    "boundaries.ymin.temperature_profile", "K exceeds 100000 K"));
  c.push_back(scene("profile coefficient 1e300", profiled("{ axis = \"x\", coefficients = [300.0, 0.0, 1e300] }"),
                    "boundaries.ymin.temperature_profile.coefficients[2]", "magnitude at most 1e+30"));
  c.push_back(scene("symmetry with a temperature",
                    s().erase("boundaries.ymax", "emissivity").set("boundaries.ymax", "type", "\"symmetry\""),
                    "boundaries.ymax.temperature", unused));
  auto patched = [&](const std::string& patch) { return s().append("[[boundaries.ymin.patch]]\n" + patch); };
  c.push_back(scene("patch outside the domain",
                    patched("min = [0.0, 0.0, 0.0]\nmax = [0.5, 0.1, 0.1]\ntemperature = 400.0\n"),
                    "boundaries.ymin.patch[0]", "lies outside the domain"));
  c.push_back(scene("patch max below min",
                    patched("min = [0.2, 0.0, 0.0]\nmax = [0.1, 0.1, 0.1]\ntemperature = 400.0\n"),
                    "boundaries.ymin.patch[0].max", "must exceed min along x"));
  c.push_back(scene("patch temperature 1e6 K",
                    patched("min = [0.0, 0.0, 0.0]\nmax = [0.1, 0.1, 0.1]\ntemperature = 1e6\n"),
                    "boundaries.ymin.patch[0].temperature", "at most 100000 K"));
  c.push_back(scene("patch emissivity",
                    patched("min = [0.0, 0.0, 0.0]\nmax = [0.1, 0.1, 0.1]\ntemperature = 400.0\nemissivity = 2.0\n"),
                    "boundaries.ymin.patch[0].emissivity", "emissivity must be in (0, 1]"));
  c.push_back(scene("patch unknown key",
                    patched("min = [0.0, 0.0, 0.0]\nmax = [0.1, 0.1, 0.1]\ntemperature = 400.0\ncolour = 1\n"),
                    "boundaries.ymin.patch[0].colour", unused));
  c.push_back(scene("contact conductivity without contacts", s().set("boundaries.xmin", "contact_conductivity", "1.0"),
                    "boundaries.xmin.contact_conductivity", "unused: no particle-wall contact conduction"));
  c.push_back(scene("boundary temperature a string", s().set("boundaries.xmin", "temperature", "\"hot\""),
                    "boundaries.xmin.temperature", "must be a number, got a string"));
  // [medium]
  c.push_back(scene("medium absorption negative", s().set("medium", "absorption", "-1.0"), "medium.absorption",
                    "must be non-negative"));
  c.push_back(scene("medium absorption 1e300", s().set("medium", "absorption", "1e300"), "medium.absorption",
                    "must be 0 or lie in [1e-30, 1e+30]"));
  c.push_back(scene("medium temperature 1e300 K", s().set("medium", "temperature", "1e300"), "medium.temperature",
                    "at most 100000 K"));
  auto region = [&](const std::string& r) { return s().append("[[medium.region]]\n" + r); };
  c.push_back(scene("medium region outside",
                    region("min = [0.0, 0.0, 0.0]\nmax = [1.5, 0.1, 0.1]\nabsorption = 1.0\ntemperature = 300.0\n"),
                    "medium.region[0]", "lies outside the domain"));
  c.push_back(scene("medium region absorption missing",
                    region("min = [0.0, 0.0, 0.0]\nmax = [0.1, 0.1, 0.1]\ntemperature = 300.0\n"),
                    "medium.region[0].absorption", missing));
  c.push_back(scene("medium region temperature negative",
                    region("min = [0.0, 0.0, 0.0]\nmax = [0.1, 0.1, 0.1]\nabsorption = 1.0\ntemperature = -3.0\n"),
                    "medium.region[0].temperature", "must be non-negative"));
  c.push_back(scene("medium unknown key", s().set("medium", "scattering", "1.0"), "medium.scattering", unused));
}

void radiation_rows(std::vector<Case>& c) {
  auto s = [] { return steady(); };
  c.push_back(scene("radiation model missing", s().erase("radiation", "model"), "radiation.model", missing));
  c.push_back(
      scene("radiation model unknown", s().set("radiation", "model", "\"lebedev\""), "radiation.model", "lebedev"));
  c.push_back(scene("quadrature unknown", s().set("radiation", "quadrature", "\"lebedev\""), "radiation.quadrature",
                    "unknown value 'lebedev'; valid: fvdom, levelsymmetric"));
  c.push_back(scene("n_theta odd", s().set("radiation", "n_theta", "3"), "radiation.n_theta", "must be even"));
  c.push_back(scene("n_theta zero", s().set("radiation", "n_theta", "0"), "radiation.n_theta", "at least 2"));
  c.push_back(scene("n_theta 200000", s().set("radiation", "n_theta", "200000"), "radiation.n_theta",
                    "at most 256, got 200000 (800000 directions)"));
  c.push_back(scene("n_phi zero", s().set("radiation", "n_phi", "0"), "radiation.n_phi", "at least 1"));
  c.push_back(scene("n_phi 100000", s().set("radiation", "n_phi", "100000"), "radiation.n_phi", "at most 256"));
  c.push_back(scene(
      "dom memory beyond the budget",
      s().set("mesh", "cells", "[200, 200, 100]").set("radiation", "n_theta", "64").set("radiation", "n_phi", "64"),
      "radiation.n_theta", "the run would need about"));
  c.push_back(scene("polar_axis unknown", s().set("radiation", "polar_axis", "\"w\""), "radiation.polar_axis",
                    "unknown value 'w'"));
  c.push_back(scene("levelsymmetric order 3",
                    s().set("radiation", "quadrature", "\"levelsymmetric\"")
                        .erase("radiation", "n_theta")
                        .erase("radiation", "n_phi")
                        .set("radiation", "order", "3"),
                    "radiation.order", "must be 2, 4, 6 or 8"));
  c.push_back(scene("order with fvdom", s().set("radiation", "order", "4"), "radiation.order", unused));
  c.push_back(scene("n_theta with levelsymmetric",
                    s().set("radiation", "quadrature", "\"levelsymmetric\"").erase("radiation", "n_phi"),
                    "radiation.n_theta", unused));
  c.push_back(scene("dom scheme unknown", s().set("radiation", "scheme", "\"diamond\""), "radiation.scheme",
                    "unknown value 'diamond'"));
  c.push_back(
      scene("dom tolerance zero", s().set("radiation", "tolerance", "0.0"), "radiation.tolerance", "must be positive"));
  c.push_back(scene("dom tolerance 1e-300", s().set("radiation", "tolerance", "1e-300"), "radiation.tolerance",
                    "must lie in [1e-30, 1e+30]"));
  c.push_back(scene("dom max_iterations zero", s().set("radiation", "max_iterations", "0"), "radiation.max_iterations",
                    "at least 1"));
  c.push_back(scene("dom keys with model none", s().set("radiation", "model", "\"none\""), "radiation.n_phi", unused));
  auto p1 = [&] {
    return s().erase("radiation", "n_theta").erase("radiation", "n_phi").set("radiation", "model", "\"p1\"");
  };
  c.push_back(
      scene("p1 tolerance 2", p1().set("radiation", "tolerance", "2.0"), "radiation.tolerance", "must be below 1"));
  c.push_back(scene("p1 preconditioner unknown", p1().set("radiation", "preconditioner", "\"jacobi\""),
                    "radiation.preconditioner", "unknown value 'jacobi'"));
  c.push_back(scene("p1 scattering negative", p1().set("radiation", "scattering", "-1.0"), "radiation.scattering",
                    "must be non-negative"));
  c.push_back(scene("p1 extinction_floor zero", p1().set("radiation", "extinction_floor", "0.0"),
                    "radiation.extinction_floor", "must be positive"));
  auto mc = [] {
    return particles()
        .erase("radiation", "n_theta")
        .erase("radiation", "n_phi")
        .set("radiation", "model", "\"mc_spheres\"");
  };
  c.push_back(scene("mc_spheres rays_per_sphere zero", mc().set("radiation", "rays_per_sphere", "0"),
                    "radiation.rays_per_sphere", "at least 1"));
  c.push_back(scene("mc_spheres seed negative", mc().set("radiation", "seed", "-1"), "radiation.seed", "at least 0"));
  c.push_back(
      scene("coupling key without particles", s().set("radiation", "eq18", "\"paper\""), "radiation.eq18", unused));
  c.push_back(scene("eq18 unknown", particles().set("radiation", "eq18", "\"other\""), "radiation.eq18",
                    "unknown value 'other'"));
  c.push_back(scene("radiation linearization unknown", particles().set("radiation", "linearization", "\"newton\""),
                    "radiation.linearization", "unknown value 'newton'"));
  c.push_back(
      scene("radiation every zero", particles().set("radiation", "every", "0"), "radiation.every", "at least 1"));
  // Solver failures name the keys most likely behind them.
  c.push_back(
      {"p1 does not converge",
       {{"s.toml", p1().set("radiation", "max_iterations", "1").set("radiation", "tolerance", "1e-14").str()}},
       {"run", "s.toml", "--out", "out"},
       1,
       {"granrad: stopped: p1: CG did not converge", "(the likely keys: radiation.tolerance, radiation.max_iterations"},
       {}});
  c.push_back(
      {"dom does not converge",
       {{"s.toml", s().set("boundaries.xmax", "emissivity", "0.5").set("radiation", "max_iterations", "1").str()}},
       {"run", "s.toml", "--out", "out"},
       1,
       {"granrad: stopped: dom: no convergence", "raise radiation.max_iterations"},
       {}});
  // [kernels]
  c.push_back(scene("kernels backend unknown", s().set("kernels", "backend", "\"cuda\""), "kernels.backend",
                    "unknown value 'cuda'"));
  c.push_back(
      scene("kernels threads 100000", s().set("kernels", "threads", "100000"), "kernels.threads", "at most 256"));
  c.push_back(scene("kernels threads negative", s().set("kernels", "threads", "-1"), "kernels.threads", "at least 0"));
  c.push_back(scene("kernels unknown key", s().set("kernels", "gpu", "true"), "kernels.gpu", unused));
}

void particle_rows(std::vector<Case>& c) {
  auto p = [] { return particles(); };
  const std::string set = "particles[0]";
  c.push_back(scene("packing and spheres", p().set("[particles]", "packing", "\"p.csv\""), set, "give exactly one of",
                    {{"p.csv", packing_csv}}));
  c.push_back(scene("neither packing nor spheres", p().erase("[particles]", "spheres"), set, "give exactly one of"));
  c.push_back(scene("spheres empty", p().set("[particles]", "spheres", "[]"), set + ".spheres", "no spheres given"));
  c.push_back(scene("sphere row of 3", p().set("[particles]", "spheres", "[[0.2, 0.2, 0.1]]"), set + ".spheres[0]",
                    "must have 4 numbers, got 3"));
  c.push_back(scene("sphere radius zero", p().set("[particles]", "spheres", "[[0.2, 0.2, 0.1, 0.0]]"),
                    set + ".spheres[0]", "radius must be positive"));
  c.push_back(scene("sphere radius 1e-200 m", p().set("[particles]", "spheres", "[[0.2, 0.2, 0.1, 1e-200]]"),
                    set + ".spheres[0]", "radius 1e-200 m is below 1e-09 m"));
  c.push_back(scene("sphere outside the domain",
                    p().set("[particles]", "spheres", "[[0.2, 0.2, 0.1, 0.05], [0.99, 0.3, 0.1, 0.04]]"),
                    set + ".spheres[1]", "lies outside the domain along x"));
  c.push_back(scene("sphere coordinate 1e300 m", p().set("[particles]", "spheres", "[[1e300, 0.2, 0.1, 0.05]]"),
                    set + ".spheres[0][0]", "coordinates must lie within"));
  c.push_back(scene("set temperature missing", p().erase("[particles]", "temperature"), set + ".temperature", missing));
  c.push_back(scene("set temperature zero", p().set("[particles]", "temperature", "0.0"), set + ".temperature",
                    "must be positive"));
  c.push_back(scene("set temperature 1e300 K", p().set("[particles]", "temperature", "1e300"), set + ".temperature",
                    "at most 100000 K"));
  c.push_back(scene("n_shell zero", p().set("[particles]", "n_shell", "0"), set + ".n_shell", "at least 1"));
  c.push_back(scene("n_shell 20000", p().set("[particles]", "n_shell", "20000"), set + ".n_shell", "at most 10000"));
  c.push_back(scene("particle memory beyond the budget", from_packing().set("[particles]", "n_shell", "10000"),
                    set + ".n_shell", "the run would need about", {{"p.csv", many_spheres(200000, 0.004)}}));
  c.push_back(scene("shell scheme unknown", p().set("[particles]", "scheme", "\"rk4\""), set + ".scheme",
                    "unknown value 'rk4'"));
  c.push_back(scene("set velocity two components", p().set("[particles]", "velocity", "[0.1, 0.0]"), set + ".velocity",
                    "must have 3 components"));
  c.push_back(scene("max_wall_overlap negative", p().set("[particles]", "max_wall_overlap", "-1.0"),
                    set + ".max_wall_overlap", "must be non-negative"));
  c.push_back(scene(
      "duplicate set names",
      p().append("[[particles]]\nname = \"beads\"\nspheres = [[0.4, 0.2, 0.1, 0.03]]\ntemperature = 300.0\n"
                 "[particles.material]\ndensity = 1.0\nheat_capacity = 1.0\nconductivity = 1.0\nemissivity = 1.0\n"),
      "particles[1].name", "duplicate particle set name 'beads'"));
  c.push_back({"packing file missing",
               {{"s.toml", from_packing("nothere.csv").str()}},
               {"run", "s.toml", "--out", "out"},
               1,
               {"granrad: error: nothere.csv: ", "cannot open the packing file"},
               {}});
  c.push_back({"packing is a directory",
               {{"s.toml", from_packing("adir").str()}, {"adir/keep", ""}},
               {"run", "s.toml", "--out", "out"},
               1,
               {"granrad: error: adir: ", "is a directory, not a packing file"},
               {}});
  c.push_back(scene("set name not a string", p().set("[particles]", "name", "3"), set + ".name", "must be a string"));
  c.push_back(scene("set unknown key", p().set("[particles]", "colour", "1"), set + ".colour", unused));
  const std::string m = set + ".material";
  c.push_back(
      scene("density zero", p().set("particles.material", "density", "0.0"), m + ".density", "must be positive"));
  c.push_back(scene("density 1e300", p().set("particles.material", "density", "1e300"), m + ".density",
                    "must lie in [1e-30, 1e+30]"));
  c.push_back(scene("heat_capacity negative", p().set("particles.material", "heat_capacity", "-1.0"),
                    m + ".heat_capacity", "must be positive"));
  c.push_back(scene("conductivity zero", p().set("particles.material", "conductivity", "0.0"), m + ".conductivity",
                    "must be positive"));
  c.push_back(scene("conductivity nine coefficients",
                    p().set("particles.material", "conductivity", "[1, 1, 1, 1, 1, 1, 1, 1, 1]"), m + ".conductivity",
                    "needs 1 to 8 coefficients"));
  c.push_back(scene("conductivity negative at the temperature",
                    p().set("particles.material", "conductivity", "[1.0, -0.01]"), m + ".conductivity",
                    "the conductivity must be positive"));
  c.push_back(scene("conductivity coefficient 1e300", p().set("particles.material", "conductivity", "[1.0, 1e300]"),
                    m + ".conductivity", "magnitude at most 1e+30"));
  c.push_back(scene("material emissivity zero", p().set("particles.material", "emissivity", "0.0"), m + ".emissivity",
                    "emissivity must be in (0, 1]"));
  c.push_back(
      scene("poisson 0.5", p().set("particles.material", "poisson", "0.5"), m + ".poisson", "must be in [0, 0.5)"));
  c.push_back(
      scene("young negative", p().set("particles.material", "young", "-1.0"), m + ".young", "must be positive"));
  c.push_back(scene("material missing", p().erase("particles.material"), m, missing));
  c.push_back(scene("material unknown key", p().set("particles.material", "colour", "1"), m + ".colour", unused));
  // [motion]
  auto moving = [&] { return p().set("[particles]", "velocity", "[0.01, 0.0, 0.0]"); };
  c.push_back(scene("recycle without inlet temperature", moving().set("motion", "recycle", "true"),
                    "motion.inlet_temperature", missing));
  c.push_back(scene("inlet temperature 1e300 K",
                    moving().set("motion", "recycle", "true").set("motion", "inlet_temperature", "1e300"),
                    "motion.inlet_temperature", "at most 100000 K"));
  c.push_back(scene("recycle without velocity",
                    p().set("motion", "recycle", "true").set("motion", "inlet_temperature", "300.0"), "motion",
                    "recycling needs a non-zero particle velocity"));
  c.push_back(scene("inlet temperature without recycle", p().set("motion", "inlet_temperature", "300.0"),
                    "motion.inlet_temperature", unused));
  c.push_back(
      scene("recycle not a boolean", p().set("motion", "recycle", "1"), "motion.recycle", "must be true or false"));
  // [time]
  c.push_back(scene("time missing", p().erase("time"), "time", "a scene with particles needs [time]"));
  c.push_back(scene("time without particles", steady().set("time", "dt", "0.1").set("time", "end", "1.0"), "time",
                    "a time loop needs particles"));
  c.push_back(scene("dt zero", p().set("time", "dt", "0.0"), "time.dt", "must be positive"));
  c.push_back(scene("dt above end", p().set("time", "dt", "2.0"), "time.dt", "larger than the end time"));
  c.push_back(scene("too many steps", p().set("time", "dt", "1e-9"), "time.dt", "more than 1e8 steps"));
  c.push_back(scene("output time outside", p().set("time", "output_times", "[0.5, 2.0]"), "time.output_times",
                    "times must lie in (0, end]"));
  std::string times = "[";
  for (int i = 1; i <= 10001; ++i) times += (i > 1 ? ", " : "") + std::to_string(i * 1e-5);
  c.push_back(scene("too many output times", p().set("time", "output_times", times + "]"), "time.output_times",
                    "at most 10000 times"));
  c.push_back(scene("steady_window without until_steady", p().set("time", "steady_window", "1.0"), "time.steady_window",
                    unused));
  c.push_back(scene("steady_measure unknown",
                    p().set("time", "until_steady", "true").set("time", "steady_measure", "\"median\""),
                    "time.steady_measure", "unknown value 'median'"));
  c.push_back(scene("steady_tolerance zero",
                    p().set("time", "until_steady", "true").set("time", "steady_tolerance", "0.0"),
                    "time.steady_tolerance", "must be positive"));
}

void transfer_rows(std::vector<Case>& c) {
  auto p = [] { return particles(); };
  // [contact]
  c.push_back(scene("contact model unknown", p().set("contact", "model", "\"hertz\""), "contact.model",
                    "unknown value 'hertz'"));
  c.push_back(scene("contact walls without conductivity", p().set("contact", "model", "\"vargas_mccarthy\""),
                    "boundaries.xmin.contact_conductivity", "missing: contact conduction with the walls"));
  c.push_back(scene("contact gap negative", contacts().set("contact", "gap_tolerance", "-1.0"), "contact.gap_tolerance",
                    "must be non-negative"));
  c.push_back(scene("packing_young without young", contacts().set("contact", "packing_young", "1e7"),
                    "contact.packing_young", "needs the real Young's modulus"));
  c.push_back(scene("gas layer without gas", contacts().set("contact", "gas_layer", "true"), "gas",
                    "contact.gas_layer needs a gas"));
  c.push_back(scene("l_min without gas layer", contacts().set("contact", "l_min", "1e-7"), "contact.l_min", unused));
  c.push_back(scene("contact linearization unknown", contacts().set("contact", "linearization", "\"semi\""),
                    "contact.linearization", "unknown value 'semi'"));
  c.push_back(scene("contact without particles", steady().set("contact", "model", "\"vargas_mccarthy\""),
                    "contact.model", "contact conduction needs particles"));
  // [convection]
  c.push_back(scene("convection model unknown", p().set("convection", "model", "\"nusselt\""), "convection.model",
                    "unknown value 'nusselt'"));
  c.push_back(
      scene("fixed convection without h", p().set("convection", "model", "\"fixed\""), "convection.h", missing));
  c.push_back(scene("convection h 1e300", p().set("convection", "model", "\"fixed\"").set("convection", "h", "1e300"),
                    "convection.h", "must lie in [1e-30, 1e+30]"));
  c.push_back(scene("ranz_marshall without gas", p().set("convection", "model", "\"ranz_marshall\""), "gas",
                    "convection needs a gas"));
  c.push_back(scene("convection velocity unknown", prescribed_gas().set("convection", "velocity", "\"slip\""),
                    "convection.velocity", "unknown value 'slip'"));
  c.push_back(scene("convection surface unknown", prescribed_gas().set("convection", "surface", "\"inner\""),
                    "convection.surface", "unknown value 'inner'"));
  c.push_back(scene("h with ranz_marshall", prescribed_gas().set("convection", "h", "10.0"), "convection.h", unused));
  c.push_back(scene("convection without particles",
                    steady().set("convection", "model", "\"fixed\"").set("convection", "h", "10.0"), "convection.model",
                    "convection needs particles"));
  // [gas], prescribed
  auto g = [] { return prescribed_gas(); };
  c.push_back(scene("gas model unknown", g().set("gas", "model", "\"ideal\""), "gas.model", "ideal"));
  c.push_back(
      scene("gas temperature 1e300 K", g().set("gas", "temperature", "1e300"), "gas.temperature", "at most 100000 K"));
  c.push_back(
      scene("gas conductivity zero", g().set("gas", "conductivity", "0.0"), "gas.conductivity", "must be positive"));
  c.push_back(scene("gas viscosity missing", g().erase("gas", "viscosity"), "gas.viscosity", missing));
  c.push_back(scene("gas density negative", g().set("gas", "density", "-1.2"), "gas.density", "must be positive"));
  c.push_back(scene("gas heat_capacity 1e300", g().set("gas", "heat_capacity", "1e300"), "gas.heat_capacity",
                    "must lie in [1e-30, 1e+30]"));
  c.push_back(scene("gas velocity two components", g().set("gas", "velocity", "[0.1, 0.0]"), "gas.velocity",
                    "must have 3 components"));
  const std::string state =
      "temperature = 300.0\nconductivity = 0.026\nviscosity = 1.8e-5\ndensity = 1.2\nheat_capacity = 1005.0\n";
  c.push_back(scene("gas region outside",
                    g().append("[[gas.region]]\nmin = [0.0, 0.0, 0.0]\nmax = [2.0, 0.1, 0.1]\n" + state),
                    "gas.region[0]", "lies outside the domain"));
  c.push_back(scene("gas region temperature zero",
                    g().append("[[gas.region]]\nmin = [0.0, 0.0, 0.0]\nmax = [0.5, 0.1, 0.1]\ntemperature = 0.0\n" +
                               state.substr(state.find('\n') + 1)),
                    "gas.region[0].temperature", "must be positive"));
  c.push_back(scene("prescribed gas unused", p().set("gas", "model", "\"prescribed\""), "gas.model", "unused"));
  // [gas], porous
  auto po = [] { return porous_gas(); };
  c.push_back(scene("porous temperature missing", po().erase("gas", "temperature"), "gas.temperature", missing));
  c.push_back(scene("porous algorithm unknown", po().set("gas", "algorithm", "\"piso\""), "gas.algorithm",
                    "unknown value 'piso'"));
  c.push_back(scene("porous every zero", po().set("gas", "every", "0"), "gas.every", "at least 1"));
  c.push_back(scene("porous relax_u 2", po().set("gas", "relax_u", "2.0"), "gas.relax_u", "2"));
  c.push_back(
      scene("porous scheme unknown", po().set("gas", "scheme", "\"quick\""), "gas.scheme", "unknown value 'quick'"));
  c.push_back(
      scene("porous drag unknown", po().set("gas", "drag", "\"stokes\""), "gas.drag", "unknown value 'stokes'"));
  c.push_back(scene("permeability with ergun", po().set("gas", "permeability", "1e-9"), "gas.permeability", ""));
  c.push_back(scene("porous tolerance zero", po().set("gas", "tolerance", "0.0"), "gas.tolerance", "must be positive"));
  c.push_back(
      scene("porous max_iterations zero", po().set("gas", "max_iterations", "0"), "gas.max_iterations", "at least 1"));
  c.push_back(scene("porous gravity two components", po().set("gas", "gravity", "[0.0, -9.81]"), "gas.gravity",
                    "must have 3 components"));
  c.push_back(scene("gas properties model unknown", po().set("gas.properties", "model", "\"steam\""),
                    "gas.properties.model", "unknown value 'steam'"));
  c.push_back(scene("constant properties without viscosity",
                    po().set("gas.properties", "model", "\"constant\"")
                        .set("gas.properties", "conductivity", "0.03")
                        .set("gas.properties", "heat_capacity", "1000.0"),
                    "gas.properties.viscosity", missing));
  c.push_back(scene("gas boundary type unknown", po().set("gas.boundaries.xmin", "type", "\"porous\""),
                    "gas.boundaries.xmin.type", "unknown value 'porous'"));
  c.push_back(
      scene("gas inlet without velocity",
            po().set("gas.boundaries.xmin", "type", "\"inlet\"").set("gas.boundaries.xmin", "temperature", "300.0"),
            "gas.boundaries.xmin.velocity", missing));
  c.push_back(scene("gas inlet temperature 1e300 K",
                    po().set("gas.boundaries.xmin", "type", "\"inlet\"")
                        .set("gas.boundaries.xmin", "velocity", "0.1")
                        .set("gas.boundaries.xmin", "temperature", "1e300"),
                    "gas.boundaries.xmin.temperature", "at most 100000 K"));
  c.push_back(scene("wall_velocity on an outlet",
                    po().set("gas.boundaries.xmax", "type", "\"outlet\"")
                        .set("gas.boundaries.xmax", "wall_velocity", "[0.0, 0.1, 0.0]"),
                    "gas.boundaries.xmax.wall_velocity", "only a wall moves"));
  c.push_back(scene("wall_velocity normal",
                    po().set("gas.boundaries.ymax", "type", "\"wall\"")
                        .set("gas.boundaries.ymax", "wall_velocity", "[0.0, 0.1, 0.0]"),
                    "gas.boundaries.ymax.wall_velocity", "must be tangential"));
  c.push_back(scene(
      "gas patch off the side",
      po().set("gas.boundaries.xmin", "type", "\"wall\"")
          .append("[[gas.boundaries.xmin.patch]]\nmin = [0.5, 0.0, 0.0]\nmax = [0.6, 0.1, 0.1]\ntype = \"outlet\"\n"),
      "gas.boundaries.xmin.patch[0].min", "must contain the side's plane"));
  // [avm]
  c.push_back(
      scene("avm mapping unknown", p().set("avm", "mapping", "\"nearest\""), "avm.mapping", "unknown value 'nearest'"));
  c.push_back(scene("avm bandwidth zero", p().set("avm", "mapping", "\"gaussian\"").set("avm", "bandwidth", "0.0"),
                    "avm.bandwidth", "must be positive"));
  c.push_back(scene("avm bandwidth with overlap",
                    p().set("avm", "mapping", "\"overlap\"").set("avm", "bandwidth", "0.5"), "avm.bandwidth", unused));
  c.push_back(scene("avm without particles", steady().set("avm", "mapping", "\"overlap\""), "avm", "needs particles"));
}

void csv_rows(std::vector<Case>& c) {
  const std::string h = "x,y,z,r\n";
  c.push_back(csv("csv unknown column", "x,y,z,r,temp\n0.2,0.2,0.1,0.05,300\n", "line 1: ", "unknown column 'temp'"));
  c.push_back(csv("csv duplicate column", "x,y,z,r,x\n0.2,0.2,0.1,0.05,0.2\n", "line 1: ", "duplicate column 'x'"));
  c.push_back(csv("csv missing column", "x,y,z\n0.2,0.2,0.1\n", "", "missing column 'r' in the header"));
  c.push_back(csv("csv too few values", h + "0.2,0.2,0.1,0.05\n0.6,0.3,0.12\n",
                  "row 2 (line 3): ", "expected 4 values, got 3"));
  c.push_back(csv("csv too many values", h + "0.2,0.2,0.1,0.05,1\n", "row 1 (line 2): ", "expected 4 values, got 5"));
  c.push_back(csv("csv nan", h + "0.2,0.2,nan,0.05\n", "row 1 (line 2): ", "column 'z': not a finite number: 'nan'"));
  c.push_back(csv("csv inf", h + "inf,0.2,0.1,0.05\n", "row 1 (line 2): ", "column 'x': not a finite number: 'inf'"));
  c.push_back(csv("csv hexadecimal float", h + "0x1p-3,0.2,0.1,0.05\n",
                  "row 1 (line 2): ", "column 'x': not a finite number: '0x1p-3'"));
  c.push_back(
      csv("csv overflow", h + "0.2,1e400,0.1,0.05\n", "row 1 (line 2): ", "column 'y': not a finite number: '1e400'"));
  c.push_back(csv("csv underflow", h + "0.2,0.2,0.1,1e-400\n",
                  "row 1 (line 2): ", "column 'r': not a finite number: '1e-400'"));
  c.push_back(csv("csv empty value", h + "0.2,,0.1,0.05\n", "row 1 (line 2): ", "column 'y': not a finite number: ''"));
  c.push_back(csv("csv two points", h + "0.2,0.2.5,0.1,0.05\n",
                  "row 1 (line 2): ", "column 'y': not a finite number: '0.2.5'"));
  c.push_back(
      csv("csv bare exponent", h + "0.2,0.2,e5,0.05\n", "row 1 (line 2): ", "column 'z': not a finite number: 'e5'"));
  c.push_back(csv("csv trailing comment", h + "0.2,0.2,0.1,0.05 # note\n",
                  "row 1 (line 2): ", "column 'r': not a finite number"));
  c.push_back(csv("csv radius zero", h + "0.2,0.2,0.1,0\n", "row 1 (line 2): ", "radius r must be positive, got 0"));
  c.push_back(csv("csv radius negative", h + "0.2,0.2,0.1,-0.05\n", "row 1 (line 2): ", "radius r must be positive"));
  c.push_back(csv("csv radius 1e-300 m", h + "0.2,0.2,0.1,1e-300\n",
                  "row 1 (line 2): ", "radius r = 1e-300 m is below 1e-09 m"));
  c.push_back(csv("csv coordinate 1e300 m", h + "1e300,0.2,0.1,0.05\n",
                  "row 1 (line 2): ", "column 'x': coordinates must lie within"));
  c.push_back(csv("csv temperature zero", "x,y,z,r,T\n0.2,0.2,0.1,0.05,0\n",
                  "row 1 (line 2): ", "temperature T must be positive"));
  c.push_back(csv("csv temperature 1e300 K", "x,y,z,r,T\n0.2,0.2,0.1,0.05,1e300\n",
                  "row 1 (line 2): ", "temperature T must be at most 100000 K"));
  c.push_back(csv("csv temperature a word", "x,y,z,r,T\n0.2,0.2,0.1,0.05,hot\n",
                  "row 1 (line 2): ", "column 'T': not a finite number"));
  c.push_back(csv("csv duplicate id", "id,x,y,z,r\n3,0.2,0.2,0.1,0.05\n3,0.6,0.3,0.12,0.04\n",
                  "row 2 (line 3): ", "duplicate id 3"));
  c.push_back(csv("csv fractional id", "id,x,y,z,r\n1.5,0.2,0.2,0.1,0.05\n",
                  "row 1 (line 2): ", "column 'id': not a non-negative integer: '1.5'"));
  c.push_back(csv("csv negative id", "id,x,y,z,r\n-1,0.2,0.2,0.1,0.05\n",
                  "row 1 (line 2): ", "column 'id': not a non-negative integer"));
  c.push_back(csv("csv huge id", "id,x,y,z,r\n99999999999999999999,0.2,0.2,0.1,0.05\n",
                  "row 1 (line 2): ", "column 'id': not a non-negative integer"));
  c.push_back(csv("csv hexadecimal id", "id,x,y,z,r\n0x10,0.2,0.2,0.1,0.05\n", "row 1 (line 2): ", "column 'id'"));
  c.push_back(csv("csv only a header", h, "", "no particles (only a header)"));
  c.push_back(csv("csv empty file", "", "", "empty packing file"));
  c.push_back(csv("csv only comments", "# nothing here\n\n# still nothing\n", "", "empty packing file"));
  c.push_back(csv("csv sphere outside the domain", h + "0.2,0.2,0.1,0.05\n1.2,0.3,0.12,0.04\n",
                  "row 2: ", "lies outside the domain along x"));
  c.push_back(
      stats_csv("stats csv hexadecimal float", h + "0x1p-3,0.2,0.1,0.05\n", "row 1 (line 2): ", "not a finite number"));
  c.push_back(
      stats_csv("stats csv unknown column", "x,y,z,radius\n0.2,0.2,0.1,0.05\n", "line 1: ", "unknown column 'radius'"));
  c.push_back(
      stats_csv("stats csv radius 1e-300 m", h + "0.2,0.2,0.1,1e-300\n", "row 1 (line 2): ", "is below 1e-09 m"));
  c.push_back(stats_csv("stats csv only a header", h, "", "no particles"));
}

void pack_rows(std::vector<Case>& c) {
  auto k = [] { return pack_spec(); };
  c.push_back(pack("pack count zero", k().set("", "count", "0"), "count", "at least 1"));
  c.push_back(pack("pack count 1e9", k().set("", "count", "1000000000"), "count", "at most 1000000 spheres"));
  c.push_back(pack("pack count missing", k().erase("", "count"), "count", missing));
  c.push_back(pack("pack count float", k().set("", "count", "2.5"), "count", "must be an integer"));
  c.push_back(pack("pack radius zero", k().set("", "radius", "0.0"), "radius", "must be positive"));
  c.push_back(pack("pack radius 1e-300 m", k().set("", "radius", "1e-300"), "radius", "1e-300"));
  c.push_back(pack("pack seed negative", k().set("", "seed", "-1"), "seed", "at least 0"));
  c.push_back(pack("pack up unknown", k().set("", "up", "\"w\""), "up", "unknown value 'w'"));
  c.push_back(pack("pack gravity zero", k().set("", "gravity", "0.0"), "gravity", "must be positive"));
  c.push_back(pack("pack thin_to above count", k().set("", "thin_to", "6"), "thin_to", "cannot keep 6 of 5 spheres"));
  c.push_back(pack("pack thin_seed alone", k().set("", "thin_seed", "2"), "thin_seed", "is used only with thin_to"));
  c.push_back(pack("pack box missing", k().erase("box"), "box", missing));
  c.push_back(
      pack("pack box max below min", k().set("box", "max", "[0.03, 0.0, 0.06]"), "box.max", "must exceed min along y"));
  c.push_back(pack("pack box in millimetres", k().set("box", "max", "[30.0, 30.0, 60.0]"), "box.max",
                   "are the box and the radius both in metres?"));
  c.push_back(pack("pack box narrower than a sphere", k().set("box", "max", "[0.005, 0.03, 0.06]"), "box.max",
                   "narrower along x than one sphere diameter"));
  c.push_back(
      pack("pack periodic letter", k().set("box", "periodic", "\"w\""), "box.periodic", "axes are letters x, y, z"));
  c.push_back(pack("pack periodic up axis", k().set("box", "max", "[0.03, 0.03, 0.06]").set("box", "periodic", "\"z\""),
                   "box.periodic", "the up axis (gravity) cannot be periodic"));
  c.push_back(pack("pack periodic twice", k().set("box", "max", "[0.06, 0.03, 0.06]").set("box", "periodic", "\"xx\""),
                   "box.periodic", "axis x given twice"));
  c.push_back(pack("pack box coordinate 1e300 m", k().set("box", "max", "[1e300, 0.03, 0.06]"), "box.max[0]",
                   "coordinates must lie within"));
  c.push_back(pack("pack material missing", k().erase("material"), "material", missing));
  c.push_back(pack("pack density zero", k().set("material", "density", "0.0"), "material.density", "must be positive"));
  c.push_back(pack("pack young negative", k().set("material", "young", "-1e7"), "material.young", "must be positive"));
  c.push_back(
      pack("pack poisson 0.6", k().set("material", "poisson", "0.6"), "material.poisson", "must be in [0, 0.5)"));
  c.push_back(pack("pack restitution 0.01", k().set("material", "restitution", "0.01"), "material.restitution",
                   "must be in [0.05, 1]"));
  c.push_back(pack("pack friction negative", k().set("material", "friction", "-0.3"), "material.friction",
                   "must be non-negative"));
  c.push_back(pack("pack settle steps zero", k().set("settle", "steps", "0"), "settle.steps", "at least 1"));
  c.push_back(
      pack("pack settle steps 1e9", k().set("settle", "steps", "1000000000"), "settle.steps", "at most 100000000"));
  c.push_back(pack("pack steps_per_contact 5", k().set("settle", "steps_per_contact", "5"), "settle.steps_per_contact",
                   "at least 10"));
  c.push_back(pack("pack steps_per_contact 1e6", k().set("settle", "steps_per_contact", "1000000"),
                   "settle.steps_per_contact", "at most 100000"));
  c.push_back(pack("pack max_time 1e20 s", k().set("settle", "max_time", "1e20"), "settle.max_time",
                   "steps (at most 1000000000)"));
  c.push_back(
      pack("pack backend unknown", k().set("settle", "backend", "\"cuda\""), "settle.backend", "unknown value 'cuda'"));
  c.push_back(pack("pack threads with reference", k().set("settle", "threads", "2"), "settle.threads",
                   "is used only with backend = \"openmp\""));
  c.push_back(pack("pack kinetic_energy zero", k().set("settle", "kinetic_energy", "0.0"), "settle.kinetic_energy",
                   "must be positive"));
  c.push_back(pack("pack lid speed zero", k().set("lid", "speed", "0.0"), "lid.speed", "must be positive"));
  c.push_back(pack("pack unknown key", k().set("", "colour", "\"red\""), "colour", unused));
  c.push_back({"pack syntax error",
               {{"k.toml", pack_spec().str() + "count = = 2\n"}},
               {"pack", "k.toml", "--out", "o/p.csv"},
               1,
               {"granrad: error: k.toml: ", "TOML syntax error"},
               {}});
  c.push_back({"pack deep nesting",
               {{"k.toml", "a" + repeat(".b", 5000) + " = 1\n"}},
               {"pack", "k.toml", "--out", "o/p.csv"},
               1,
               {"granrad: error: k.toml: ", "nested 5001 levels"},
               {}});
}

void command_rows(std::vector<Case>& c) {
  c.push_back(command("no subcommand", {}, 2, {"granrad: "}));
  c.push_back(command("unknown subcommand", {"runn", "s.toml"}, 2, {"unknown subcommand 'runn'"}));
  c.push_back(command("run without --out", {"run", "s.toml"}, 2, {"--out is required"}));
  c.push_back(command("run --out empty", {"run", "s.toml", "--out", ""}, 1, {"key '--out': is empty"}));
  c.push_back(command("run --out a file", {"run", "s.toml", "--out", "p.csv"}, 1,
                      {"p.csv: key '--out': exists and is not a directory"}));
  c.push_back(command("run --out below a file", {"run", "s.toml", "--out", "p.csv/sub"}, 1,
                      {"key '--out'", "is not a directory"}));
  c.push_back(command("run --out holds a directory named like an output", {"run", "s.toml", "--out", "out"}, 1,
                      {"out: key '--out': holds a directory named 'cells.vtk'"},
                      {{"out/cells.vtk/keep", "old"}, {"out/summary.json", "old"}}));
  c.push_back(command("run snapshot name taken by a directory", {"run", "t.toml", "--out", "out"}, 1,
                      {"holds a directory named 'particles_t000000.500.csv'"},
                      {{"t.toml", particles().set("time", "output_times", "[0.5]").str()},
                       {"out/particles_t000000.500.csv/keep", ""}}));
  c.push_back(
      command("run --kernels unknown", {"run", "s.toml", "--out", "out", "--kernels", "cuda"}, 2, {"--kernels"}));
  c.push_back(command("run --threads zero", {"run", "s.toml", "--out", "out", "--threads", "0"}, 2, {"--threads"}));
  c.push_back(
      command("run --threads a word", {"run", "s.toml", "--out", "out", "--threads", "many"}, 2, {"--threads"}));
  c.push_back(command("run scene missing", {"run", "nothere.toml", "--out", "out"}, 2, {"nothere.toml"}));
  c.push_back(command("run scene a directory", {"run", "d", "--out", "out"}, 2, {"directory"}, {{"d/keep", ""}}));
  c.push_back(command("run unknown option", {"run", "s.toml", "--out", "out", "--fast"}, 2, {"--fast"}));
  c.push_back(command("run two scenes", {"run", "s.toml", "s.toml", "--out", "out"}, 2, {"granrad: "}));
  c.push_back(command("check without a file", {"check"}, 2, {"scene is required"}));
  c.push_back(command("check a directory", {"check", "d"}, 2, {"directory"}, {{"d/keep", ""}}));
  c.push_back(command("pack without --out", {"pack", "k.toml"}, 2, {"--out is required"}));
  c.push_back(command("pack --out empty", {"pack", "k.toml", "--out", ""}, 1, {"key '--out': is empty"}));
  c.push_back(
      command("pack --out a directory path", {"pack", "k.toml", "--out", "o/"}, 1, {"key '--out': must name a file"}));
  c.push_back(command("pack --out names a directory", {"pack", "k.toml", "--out", "o"}, 1,
                      {"holds a directory named 'o'"}, {{"o/keep", ""}}));
  c.push_back(command("pack contacts name taken by a directory", {"pack", "k.toml", "--out", "o/bed.csv"}, 1,
                      {"holds a directory named 'bed_contacts.csv'"}, {{"o/bed_contacts.csv/keep", ""}}));
  c.push_back(command("pack file missing", {"pack", "nothere.toml", "--out", "o/p.csv"}, 2, {"nothere.toml"}));
  c.push_back(command("stats without --box", {"stats", "p.csv"}, 2, {"--box is required"}));
  c.push_back(command("stats --box five numbers", {"stats", "p.csv", "--box", "0,0,0,1,0.5"}, 1,
                      {"key '--box': needs 6 numbers"}));
  c.push_back(command("stats --box nan", {"stats", "p.csv", "--box", "0,0,nan,1,0.5,0.25"}, 1,
                      {"key '--box': 'nan' is not a finite"}));
  c.push_back(
      command("stats --box a word", {"stats", "p.csv", "--box", "0,0,zero,1,0.5,0.25"}, 1, {"key '--box': 'zero'"}));
  c.push_back(command("stats --box min above max", {"stats", "p.csv", "--box", "0,0,0,1,0.5,-0.25"}, 1,
                      {"key '--box': min >= max along z"}));
  c.push_back(command("stats --region outside --box", {"stats", "p.csv", "--box", stats_box, "--region", "0,0,0,5,5,5"},
                      1, {"key '--region': must lie inside --box"}));
  c.push_back(command("stats --region malformed", {"stats", "p.csv", "--box", stats_box, "--region", "0,0,0"}, 1,
                      {"key '--region': needs 6 numbers"}));
  c.push_back(command("stats --periodic letter", {"stats", "p.csv", "--box", stats_box, "--periodic", "w"}, 1,
                      {"key '--periodic'"}));
  c.push_back(
      command("stats --gap negative", {"stats", "p.csv", "--box", stats_box, "--gap", "-1"}, 1, {"key '--gap'"}));
  c.push_back(command("stats --gap nan", {"stats", "p.csv", "--box", stats_box, "--gap", "nan"}, 1, {"key '--gap'"}));
  c.push_back(
      command("stats --out empty", {"stats", "p.csv", "--box", stats_box, "--out", ""}, 1, {"key '--out': is empty"}));
  c.push_back(command("stats --out and --per-particle the same file",
                      {"stats", "p.csv", "--box", stats_box, "--out", "o/a.txt", "--per-particle", "o/a.txt"}, 1,
                      {"key '--per-particle': names the same file as --out"}));
  c.push_back(command("stats --out names a directory", {"stats", "p.csv", "--box", stats_box, "--out", "o"}, 1,
                      {"holds a directory named 'o'"}, {{"o/keep", ""}}));
  c.push_back(command("stats --per-particle a directory path",
                      {"stats", "p.csv", "--box", stats_box, "--per-particle", "o/"}, 1,
                      {"key '--per-particle': must name a file"}));
  c.push_back(command("stats packing missing", {"stats", "nothere.csv", "--box", stats_box}, 2, {"nothere.csv"}));
  c.push_back(command("stats spheres outside the box",
                      {"stats", "p.csv", "--box", "0,0,0,0.5,0.5,0.25", "--out", "o/st.json"}, 1, {"p.csv"}));
  c.push_back(command("stats --out under a file", {"stats", "p.csv", "--box", stats_box, "--out", "p.csv/st.json"}, 1,
                      {"key '--out'", "is not a directory"}));
}

}  // namespace

std::vector<Case> bad_cases() {
  std::vector<Case> c;
  file_rows(c);
  geometry_rows(c);
  radiation_rows(c);
  particle_rows(c);
  transfer_rows(c);
  csv_rows(c);
  pack_rows(c);
  command_rows(c);
  return c;
}

std::vector<Case> valid_cases() {
  std::vector<Case> c;
  const std::vector<std::string> outputs{"out/summary.json", "out/cells.csv", "out/cells.vtk"};
  auto run = [&](const std::string& name, const SceneText& t, Files more = {}, std::vector<std::string> says = {}) {
    more.insert(more.begin(), {"s.toml", t.str()});
    c.push_back({name, more, {"run", "s.toml", "--out", "out", "--quiet"}, 0, says, outputs});
  };
  auto check = [&](const std::string& name, const SceneText& t, Files more = {}) {
    more.insert(more.begin(), {"s.toml", t.str()});
    c.push_back({name, more, {"check", "s.toml"}, 0, {"s.toml: valid scene", "memory estimate"}, {}});
  };
  run("a small steady run", steady());
  check("temperature exactly at the limit", steady().set("boundaries.xmin", "temperature", "1e5"));
  check("n_theta at its limit", steady().set("radiation", "n_theta", "256"));
  check("segments summing to the axis limit",
        steady()
            .erase("mesh", "cells")
            .set("mesh", "x", "{ segments = [{ length = 0.2, cells = 500000 }, { length = 0.2, cells = 500000 }] }")
            .set("mesh", "y", "{ cells = 1 }")
            .set("mesh", "z", "{ cells = 1 }"));
  check("a sphere of radius 1e-9 m", particles().set("[particles]", "spheres", "[[0.2, 0.2, 0.1, 1e-9]]"));
  check("dots and brackets inside strings and comments",
        steady()
            .set("", "title", "\"" + repeat("a.[{", 200) + " \\\" " + repeat(".", 100) + "\"")
            .append("# " + repeat(".[", 300) + "\n"));
  check("a multi-line string full of dots", steady().set("", "title", "\"\"\"\n" + repeat("x.y.", 100) + "\n\"\"\""));
  c.push_back({"a byte-order mark before the scene",
               {{"s.toml", "\xEF\xBB\xBF" + steady().str()}},
               {"check", "s.toml"},
               0,
               {"valid scene"},
               {}});
  check("a packing CSV with a byte-order mark", from_packing(), {{"p.csv", "\xEF\xBB\xBF" + packing_csv}});
  check("a packing CSV with CRLF lines, spaces and comments", from_packing(),
        {{"p.csv",
          "# made by hand\r\n x , y , z , r \r\n\r\n0.2, 0.2, 0.1, 0.05\r\n# between\r\n+0.6,3e-1,.12,4E-2\r\n"}});
  run("--out with a trailing slash", steady());
  c.back().args[3] = "out/";
  run("--out with missing parents", steady());
  c.back().args[3] = "a/b/out";
  c.back().makes = {"a/b/out/summary.json", "a/b/out/cells.csv", "a/b/out/cells.vtk"};
  run("--out that exists with other files", steady(), {{"out/notes.txt", "kept"}, {"out/summary.json", "old"}});
  c.back().makes.push_back("out/notes.txt");
  c.push_back({"a small transient run with a snapshot",
               {{"s.toml", particles().set("time", "output_times", "[0.5]").str()}},
               {"run", "s.toml", "--out", "out", "-q"},
               0,
               {},
               {"out/summary.json", "out/cells.csv", "out/cells.vtk", "out/particles.csv", "out/particles.vtk",
                "out/particles_t000000.500.csv"}});
  c.push_back({"a small pack",
               {{"k.toml", pack_spec().str()}},
               {"pack", "k.toml", "--out", "o/bed.csv", "-q"},
               0,
               {},
               {"o/bed.csv", "o/bed_contacts.csv"}});
  c.push_back({"stats with the region equal to the box",
               {{"p.csv", packing_csv}},
               {"stats", "p.csv", "--box", stats_box, "--region", stats_box, "--out", "o/st.json", "--per-particle",
                "o/pp.csv", "-q"},
               0,
               {},
               {"o/st.json", "o/pp.csv"}});
  c.push_back({"--version", {}, {"--version"}, 0, {"0.", "("}, {}});
  c.push_back({"--help lists the commands", {}, {"--help"}, 0, {"run", "check", "pack", "stats"}, {}});
  c.push_back({"scene prints the default scene", {}, {"scene"}, 0, {"[domain]", "[boundaries.xmin]"}, {}});
  c.push_back({"check prints the memory estimate",
               {{"s.toml", steady().set("mesh", "cells", "[100, 100, 10]").str()}},
               {"check", "s.toml"},
               0,
               {"memory estimate", "dom: 8 directions x 100000 cells"},
               {}});
  return c;
}

}  // namespace granrad::testing::corpus
