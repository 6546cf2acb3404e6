// Tests of the granrad command line (reference/cli/cli.hpp, docs/scenes.md "Command line"):
// exit statuses, messages, the output files, and that a failing run writes nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "reference/cli/cli.hpp"
#include "reference/scene/embedded.hpp"
#include "verification/support/files.hpp"
#include "verification/support/scene_text.hpp"

namespace fs = std::filesystem;

namespace {

using granrad::testing::TempDir;
using granrad::testing::CliResult;
using granrad::testing::read_file;
using granrad::testing::run_granrad;
using granrad::testing::write_file;



// A tiny valid scene: 4 x 3 x 2 cells, black walls, a hot xmin wall, an absorbing medium.
// `ymax` and `radiation` lines can be replaced to make variants.
std::string tiny_scene(const std::string& ymax = "type = \"wall\"\ntemperature = 300.0\nemissivity = 1.0\n",
                       const std::string& radiation_extra = "") {
  return "title = \"tiny\"\n"
         "[domain]\nmin = [0.0, 0.0, 0.0]\nmax = [0.4, 0.3, 0.2]\n"
         "[mesh]\ncells = [4, 3, 2]\n"
         "[boundaries.xmin]\ntype = \"wall\"\ntemperature = 1000.0\nemissivity = 1.0\n"
         "[boundaries.xmax]\ntype = \"wall\"\ntemperature = 300.0\nemissivity = 1.0\n"
         "[boundaries.ymin]\ntype = \"wall\"\ntemperature = 300.0\nemissivity = 1.0\n"
         "[boundaries.ymax]\n" + ymax +
         "[boundaries.zmin]\ntype = \"wall\"\ntemperature = 300.0\nemissivity = 1.0\n"
         "[boundaries.zmax]\ntype = \"wall\"\ntemperature = 300.0\nemissivity = 1.0\n"
         "[medium]\nabsorption = 1.0\ntemperature = 500.0\n"
         "[radiation]\nmodel = \"dom\"\nquadrature = \"fvdom\"\nn_theta = 2\nn_phi = 1\n" + radiation_extra;
}

// Entries of a directory (names), to check that nothing was left behind.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The number after "key": inside the object "object" of summary.json (minimal, no JSON library).
double json_number(const std::string& json, const std::string& object, const std::string& key) {
  std::size_t at = 0;
  if (!object.empty()) {
    at = json.find("\"" + object + "\": {");
    if (at == std::string::npos) throw std::runtime_error("no object " + object);
  }
  at = json.find("\"" + key + "\": ", at);
  if (at == std::string::npos) throw std::runtime_error("no key " + key);
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("cli: a good run writes summary.json, cells.csv and cells.vtk", "[cli]") {
  TempDir tmp;
  write_file(tmp / "tiny.toml", tiny_scene());
  const fs::path out = tmp / "out";
  const auto r = run_granrad({"run", (tmp / "tiny.toml").string(), "--out", out.string()});
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "tiny"));
  CHECK(contains(r.out, "4 x 3 x 2 = 24 cells"));
  CHECK(contains(r.out, "wrote"));
  REQUIRE(fs::is_directory(out));
  CHECK(entries(out) == std::vector<std::string>{"cells.csv", "cells.vtk", "summary.json"});
  CHECK(entries(tmp.path) == std::vector<std::string>{"out", "tiny.toml"});  // no staging directory left

  const std::string json = read_file(out / "summary.json");
  for (const char* key : {"walls", "xmin", "xmax", "ymin", "ymax", "zmin", "zmax", "area_m2", "q_in_W_m2", "q_net_W_m2",
                          "Q_net_W", "radiation", "directions", "iterations", "converged", "seconds", "energy_balance",
                          "residual_W", "relative"})
    CHECK(contains(json, std::string("\"") + key + "\""));
  CHECK(contains(json, "\"converged\": true"));
  CHECK(json_number(json, "radiation", "directions") == 8.0);  // fvdom 2 x (4 x 1)
  CHECK(json_number(json, "radiation", "iterations") >= 1.0);
  CHECK(json_number(json, "xmin", "area_m2") == Approx(0.3 * 0.2));
  CHECK(json_number(json, "ymax", "area_m2") == Approx(0.4 * 0.2));
  CHECK(json_number(json, "zmin", "area_m2") == Approx(0.4 * 0.3));
  // the hot xmin wall loses heat (negative net absorption), the cold xmax wall gains
  CHECK(json_number(json, "xmin", "Q_net_W") < 0);
  CHECK(json_number(json, "xmax", "Q_net_W") > 0);
  CHECK(std::abs(json_number(json, "energy_balance", "relative")) < 1e-9);

  const std::string csv = read_file(out / "cells.csv");
  CHECK(csv.rfind("i,j,k,x,y,z,G", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 24);
  CHECK(contains(csv, "\n0,0,0,0.05,0.05,0.05,"));
  CHECK(contains(csv, "\n3,2,1,0.35,0.25,0.15,"));

  const std::string vtk = read_file(out / "cells.vtk");
  CHECK(vtk.rfind("# vtk DataFile", 0) == 0);
  CHECK(contains(vtk, "DIMENSIONS 5 4 3"));
  CHECK(contains(vtk, "CELL_DATA 24"));
  CHECK(contains(vtk, "SCALARS G double 1"));
}

TEST_CASE("cli: --kernels openmp, --threads and --quiet", "[cli]") {
  TempDir tmp;
  write_file(tmp / "tiny.toml", tiny_scene());
  const auto r = run_granrad({"run", (tmp / "tiny.toml").string(), "--out", (tmp / "omp").string(), "--kernels", "openmp",
                          "--threads", "2", "--quiet"});
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.empty());  // quiet
  CHECK(r.err.empty());
  const std::string json = read_file(tmp / "omp" / "summary.json");
  CHECK(contains(json, "\"backend\": \"openmp\""));
  CHECK(json_number(json, "radiation", "threads") == 2.0);
  CHECK(contains(json, "\"converged\": true"));

  const auto ref = run_granrad({"run", (tmp / "tiny.toml").string(), "--out", (tmp / "ref").string(), "--quiet"});
  REQUIRE(ref.status == 0);
  const std::string jr = read_file(tmp / "ref" / "summary.json");
  CHECK(contains(jr, "\"backend\": \"reference\""));
  // both backends agree on the wall fluxes
  for (const char* side : {"xmin", "xmax", "ymax"})
    CHECK(json_number(json, side, "Q_net_W") == Approx(json_number(jr, side, "Q_net_W")).epsilon(1e-10));

  CHECK(run_granrad({"run", (tmp / "tiny.toml").string(), "--out", (tmp / "x").string(), "--kernels", "cuda"}).status == 2);
  CHECK(run_granrad({"run", (tmp / "tiny.toml").string(), "--out", (tmp / "x").string(), "--threads", "0"}).status == 2);
  CHECK_FALSE(fs::exists(tmp / "x"));
}

TEST_CASE("cli: a bad scene fails with the file and key and writes nothing", "[cli]") {
  TempDir tmp;
  std::string bad = tiny_scene("type = \"wall\"\ntemperature = 300.0\nemissivity = 1.5\n");
  write_file(tmp / "bad.toml", bad);
  const fs::path out = tmp / "out";
  const auto r = run_granrad({"run", (tmp / "bad.toml").string(), "--out", out.string()});
  CHECK(r.status == 1);
  CHECK(contains(r.err, "bad.toml"));
  CHECK(contains(r.err, "boundaries.ymax.emissivity"));
  CHECK(contains(r.err, "(0, 1]"));
  CHECK(r.out.empty());
  CHECK_FALSE(fs::exists(out));
  CHECK(entries(tmp.path) == std::vector<std::string>{"bad.toml"});  // no hidden staging directory
}

TEST_CASE("cli: a failing run leaves an existing output directory unchanged", "[cli]") {
  TempDir tmp;
  const fs::path out = tmp / "out";
  fs::create_directories(out);
  write_file(out / "summary.json", "previous results\n");
  write_file(tmp / "bad.toml", tiny_scene() + "unknown_key = 1\n");  // in [radiation]
  const auto r = run_granrad({"run", (tmp / "bad.toml").string(), "--out", out.string()});
  CHECK(r.status == 1);
  CHECK(contains(r.err, "radiation.unknown_key"));
  CHECK(entries(out) == std::vector<std::string>{"summary.json"});
  CHECK(read_file(out / "summary.json") == "previous results\n");
  CHECK(entries(tmp.path) == std::vector<std::string>{"bad.toml", "out"});

  // a good run then replaces the files it writes and leaves others alone
  write_file(out / "notes.txt", "mine\n");
  write_file(tmp / "good.toml", tiny_scene());
  REQUIRE(run_granrad({"run", (tmp / "good.toml").string(), "--out", out.string(), "-q"}).status == 0);
  CHECK(entries(out) == std::vector<std::string>{"cells.csv", "cells.vtk", "notes.txt", "summary.json"});
  CHECK(read_file(out / "notes.txt") == "mine\n");
  CHECK(contains(read_file(out / "summary.json"), "\"walls\""));
  CHECK(entries(tmp.path) == std::vector<std::string>{"bad.toml", "good.toml", "out"});

  // --out naming an existing file is an input error
  write_file(tmp / "file", "x");
  const auto f = run_granrad({"run", (tmp / "good.toml").string(), "--out", (tmp / "file").string()});
  CHECK(f.status == 1);
  CHECK(contains(f.err, "not a directory"));
  CHECK(read_file(tmp / "file") == "x");
}

TEST_CASE("cli: a run that does not converge fails and writes nothing", "[cli]") {
  TempDir tmp;
  write_file(tmp / "slow.toml", tiny_scene("type = \"wall\"\ntemperature = 300.0\nemissivity = 0.5\n", "max_iterations = 1\n"));
  const fs::path out = tmp / "out";
  const auto r = run_granrad({"run", (tmp / "slow.toml").string(), "--out", out.string()});
  CHECK(r.status == 1);
  CHECK(contains(r.err, "convergence"));
  CHECK(contains(r.err, "max_iterations"));
  CHECK_FALSE(fs::exists(out));
  CHECK(entries(tmp.path) == std::vector<std::string>{"slow.toml"});
  // the solve fails after the output directory is staged: missing parents are not created,
  // and a trailing slash in --out changes nothing
  const fs::path deep = tmp / "a" / "b" / "out";
  CHECK(run_granrad({"run", (tmp / "slow.toml").string(), "--out", deep.string()}).status == 1);
  CHECK_FALSE(fs::exists(tmp / "a"));
  CHECK(run_granrad({"run", (tmp / "slow.toml").string(), "--out", out.string() + "/"}).status == 1);
  CHECK_FALSE(fs::exists(out));
  CHECK(entries(tmp.path) == std::vector<std::string>{"slow.toml"});
  // with enough iterations the same scene converges
  write_file(tmp / "ok.toml", tiny_scene("type = \"wall\"\ntemperature = 300.0\nemissivity = 0.5\n", "tolerance = 1e-6\n"));
  const auto ok = run_granrad({"run", (tmp / "ok.toml").string(), "--out", out.string(), "-q"});
  CHECK(ok.status == 0);
  const std::string json = read_file(out / "summary.json");
  CHECK(contains(json, "\"converged\": true"));
  CHECK(json_number(json, "radiation", "iterations") > 1.0);
  // a good run creates missing parents, and "DIR/" names DIR
  REQUIRE(run_granrad({"run", (tmp / "ok.toml").string(), "--out", deep.string() + "/", "-q"}).status == 0);
  CHECK(entries(deep) == std::vector<std::string>{"cells.csv", "cells.vtk", "summary.json"});
  CHECK(entries(tmp / "a") == std::vector<std::string>{"b"});
  CHECK(entries(tmp / "a" / "b") == std::vector<std::string>{"out"});
  CHECK(entries(tmp.path) == std::vector<std::string>{"a", "ok.toml", "out", "slow.toml"});
}

TEST_CASE("cli: check validates without writing", "[cli]") {
  TempDir tmp;
  write_file(tmp / "good.toml", tiny_scene());
  const auto g = run_granrad({"check", (tmp / "good.toml").string()});
  CHECK(g.status == 0);
  CHECK(contains(g.out, "valid scene"));
  CHECK(contains(g.out, "4 x 3 x 2 cells"));
  CHECK(contains(g.out, "radiation dom"));
  CHECK(g.err.empty());

  write_file(tmp / "bad.toml", tiny_scene() + "n_theta = 3\n");  // duplicate key: TOML syntax error
  const auto b = run_granrad({"check", (tmp / "bad.toml").string()});
  CHECK(b.status == 1);
  CHECK(contains(b.err, "bad.toml"));
  CHECK(contains(b.err, "TOML syntax error at line"));

  write_file(tmp / "odd.toml", tiny_scene() + "tolerance = -1\n");
  const auto o = run_granrad({"check", (tmp / "odd.toml").string()});
  CHECK(o.status == 1);
  CHECK(contains(o.err, "odd.toml: key 'radiation.tolerance': must be positive"));
  CHECK(entries(tmp.path) == std::vector<std::string>{"bad.toml", "good.toml", "odd.toml"});

  // a missing file is a usage error
  CHECK(run_granrad({"check", (tmp / "missing.toml").string()}).status == 2);
  CHECK(run_granrad({"check"}).status == 2);
}

TEST_CASE("cli: scene prints the embedded default scene", "[cli]") {
  const auto r = run_granrad({"scene"});
  CHECK(r.status == 0);
  CHECK(r.out == granrad::default_scene_text());
  CHECK(contains(r.out, "[domain]"));
  CHECK(r.err.empty());
}

TEST_CASE("cli: usage errors return 2", "[cli]") {
  TempDir tmp;
  write_file(tmp / "good.toml", tiny_scene());
  const auto none = run_granrad({});
  CHECK(none.status == 2);
  CHECK_FALSE(none.err.empty());
  const auto unknown = run_granrad({"frobnicate"});
  CHECK(unknown.status == 2);
  CHECK(contains(unknown.err, "unknown subcommand 'frobnicate'"));
  const auto option = run_granrad({"run", (tmp / "good.toml").string(), "--out", (tmp / "o").string(), "--fast"});
  CHECK(option.status == 2);
  CHECK(contains(option.err, "--fast"));
  const auto no_out = run_granrad({"run", (tmp / "good.toml").string()});
  CHECK(no_out.status == 2);
  CHECK(contains(no_out.err, "--out"));
  CHECK(run_granrad({"run", (tmp / "missing.toml").string(), "--out", (tmp / "o").string()}).status == 2);
  CHECK(run_granrad({"scene", "extra"}).status == 2);
  CHECK(entries(tmp.path) == std::vector<std::string>{"good.toml"});
  // help and version are not errors
  const auto help = run_granrad({"--help"});
  CHECK(help.status == 0);
  CHECK(contains(help.out, "run"));
  CHECK(run_granrad({"--version"}).status == 0);
}
