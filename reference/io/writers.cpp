#include "reference/io/writers.hpp"

#include <cstdio>
#include <fstream>

#include "reference/core/error.hpp"
#include "reference/io/json.hpp"

namespace granrad {

namespace {
std::ofstream open(const std::filesystem::path& file) {
  std::ofstream os(file);
  if (!os) throw SolverError("output", "cannot write " + file.string());
  return os;
}
void close(std::ofstream& os, const std::filesystem::path& file) {
  os.close();
  if (!os) throw SolverError("output", "error while writing " + file.string());
}
}  // namespace

void write_summary_json(const std::filesystem::path& file, const Problem& p, const RunResult& r, const RunInfo& info) {
  auto os = open(file);
  JsonWriter j(os);
  j.begin_object();
  j.value("granrad_version", info.version);
  j.value("scene", p.scene.source);
  j.value("title", p.scene.title);
  j.begin_object("mesh");
  j.value("cells", p.mesh.cells());
  j.value("nx", p.mesh.n(0));
  j.value("ny", p.mesh.n(1));
  j.value("nz", p.mesh.n(2));
  j.end_object();
  j.begin_object("walls");
  for (int side = 0; side < n_sides; ++side) {
    const auto& w = r.walls[side];
    j.begin_object(side_name(side));
    j.value("type", w.kind == BoundaryKind::wall ? "wall" : "symmetry");
    j.value("area_m2", w.area);
    j.value("q_in_W_m2", w.q_in);
    j.value("q_out_W_m2", w.q_out);
    j.value("q_net_W_m2", w.q_net);
    j.value("Q_net_W", w.Q_net);
    j.end_object();
  }
  j.end_object();
  j.begin_object("radiation");
  j.value("model", p.scene.radiation_model);
  j.value("description", r.radiation_description);
  j.value("directions", r.radiation.directions);
  j.value("iterations", r.radiation.iterations);
  j.value("converged", r.radiation.converged);
  j.value("residual", r.radiation.residual);
  j.value("tolerance", p.scene.dom.tolerance);
  j.value("seconds", r.radiation.seconds);
  j.value("backend", info.backend);
  j.value("threads", info.threads);
  j.end_object();
  j.begin_object("energy_balance");
  j.value("emitted_W", r.energy.emitted);
  j.value("walls_net_W", r.energy.walls_net);
  j.value("medium_net_absorbed_W", r.energy.medium_net);
  j.value("residual_W", r.energy.residual);
  j.value("relative", r.energy.relative);
  j.end_object();
  j.end_object();
  close(os, file);
}

void write_cells_csv(const std::filesystem::path& file, const Problem& p) {
  auto os = open(file);
  const Mesh& m = p.mesh;
  const auto& G = p.radiation->G();
  os << "i,j,k,x,y,z,G,absorption,emission,T\n";
  char b[256];
  for (int k = 0; k < m.n(2); ++k)
    for (int j = 0; j < m.n(1); ++j)
      for (int i = 0; i < m.n(0); ++i) {
        const std::size_t c = m.index(i, j, k);
        std::snprintf(b, sizeof b, "%d,%d,%d,%.9g,%.9g,%.9g,%.12g,%.12g,%.12g,%.12g\n", i, j, k, m.centre(0, i),
                      m.centre(1, j), m.centre(2, k), G[c], p.absorption[c], p.emission[c], p.temperature[c]);
        os << b;
      }
  close(os, file);
}

void write_cells_vtk(const std::filesystem::path& file, const Problem& p) {
  auto os = open(file);
  const Mesh& m = p.mesh;
  os << "# vtk DataFile Version 3.0\ngranrad cells: " << p.scene.source << "\nASCII\nDATASET RECTILINEAR_GRID\n";
  os << "DIMENSIONS " << m.n(0) + 1 << " " << m.n(1) + 1 << " " << m.n(2) + 1 << "\n";
  char b[64];
  for (int a = 0; a < 3; ++a) {
    os << "XYZ"[a] << "_COORDINATES " << m.n(a) + 1 << " double\n";
    for (double f : m.faces(a)) { std::snprintf(b, sizeof b, "%.12g\n", f); os << b; }
  }
  os << "CELL_DATA " << m.cells() << "\n";
  auto field = [&](const char* name, const std::vector<double>& v) {
    os << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (double x : v) { std::snprintf(b, sizeof b, "%.12g\n", x); os << b; }
  };
  field("G", p.radiation->G());
  field("absorption", p.absorption);
  field("emission", p.emission);
  field("T", p.temperature);
  close(os, file);
}

}  // namespace granrad
