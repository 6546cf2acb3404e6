#pragma once
// The granrad command line (docs/scenes.md, "Running"):
//   granrad run [SCENE.toml] --out DIR [--kernels reference|openmp] [--threads N] [--quiet]
//   granrad check SCENE.toml        validate a scene, write nothing
//   granrad scene                   print the embedded default scene
//   granrad pack PACK.toml --out packing.csv [--quiet]     settle a DEM packing (docs/packing.md)
//   granrad stats PACKING.csv --box ... [--periodic AXES] [--region ...] [--gap G] [--out FILE.json]
//                 [--per-particle FILE.csv] [--quiet]      packing statistics (docs/packing_stats.md)
// Returns the process exit status: 0 on success, 1 on bad input or a failed solve (one
// clear message on stderr, no output files), 2 on bad command-line usage, 128 + the signal
// when SIGINT or SIGTERM stopped a run (staged outputs removed). Outputs are all or nothing,
// sizes are checked against their limits first (docs/reliability.md).
#include <ostream>
#include <string>
#include <vector>

namespace granrad {
int granrad_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
}
