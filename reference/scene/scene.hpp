#pragma once
// The scene: everything a run needs, as plain SI data, fully validated on reading.
// Format: docs/scenes.md. Every key is checked; unknown or unused keys are errors.
#include <array>
#include <string>
#include <vector>

namespace granrad {

struct Box {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  // [m]
  bool contains(const std::array<double, 3>& p) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
    return true;
  }
};

enum class BoundaryKind { wall, symmetry };

// A rectangle on a wall with its own temperature and emissivity (faces whose centre lies in
// the box take these values; later patches win).
struct WallPatch {
  Box box;
  double temperature;  // [K]
  double emissivity;   // [-], (0, 1]
};

struct BoundarySpec {
  BoundaryKind kind = BoundaryKind::wall;
  double temperature = 0;  // [K]   (wall)
  double emissivity = 1;   // [-]   (wall), grey and diffuse, Eqs. 19-21
  std::vector<WallPatch> patches;
};

// A grey, non-scattering medium given by absorption coefficient and temperature: the RTE
// source of Eq. 14 then is a = kappa, E = 4 kappa sigma T^4. Regions are axis-aligned boxes;
// a cell takes the last region that contains its centre.
struct MediumRegion {
  Box box;
  double absorption;   // [1/m]
  double temperature;  // [K]
};
struct MediumSpec {
  double absorption = 0;   // [1/m] outside all regions
  double temperature = 0;  // [K]
  std::vector<MediumRegion> regions;
};

// Discrete ordinates settings (Eqs. 11-21).
struct DomSpec {
  std::string quadrature = "fvdom";  // fvdom | levelsymmetric
  int n_theta = 4;                   // fvdom: polar bands over [0, pi] (even)
  int n_phi = 3;                     // fvdom: azimuthal bands per quadrant
  int polar_axis = 2;                // fvdom: 0 x, 1 y, 2 z (OpenFOAM: z)
  int sn_order = 8;                  // levelsymmetric: N of S_N (2, 4, 6, 8)
  std::string scheme = "step";       // spatial scheme of Eq. 15
  double tolerance = 1e-8;           // relative change of G between iterations
  int max_iterations = 1000;
};

struct Scene {
  std::string source;  // file name, or the embedded default's name
  std::string title;
  Box domain;
  std::array<std::vector<double>, 3> faces;  // mesh face coordinates per axis [m]
  std::array<BoundarySpec, 6> boundaries;    // xmin, xmax, ymin, ymax, zmin, zmax
  MediumSpec medium;
  std::string radiation_model = "none";  // dom | none
  DomSpec dom;
  std::string backend = "reference";  // reference | openmp
  int threads = 0;                    // 0: OpenMP's default
};

// Parse and validate; throws InputError naming `source_name` and the key.
Scene parse_scene_text(const std::string& text, const std::string& source_name);
Scene load_scene_file(const std::string& path);
Scene default_scene();

}  // namespace granrad
