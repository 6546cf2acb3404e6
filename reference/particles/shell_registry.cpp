#include "reference/particles/shell_registry.hpp"

#include <map>

#include "reference/core/error.hpp"

namespace granrad {

namespace {
std::map<std::string, ShellFactory>& table() {
  static std::map<std::string, ShellFactory> t = {
      {"reference", [](const Material& m, int n, TimeScheme s) { return std::make_unique<ShellConduction>(m, n, s); }}};
  return t;
}
}  // namespace

void register_shell_backend(const std::string& backend, ShellFactory f) { table()[backend] = std::move(f); }

std::unique_ptr<ShellConduction> make_shell_conduction(const std::string& backend, const Material& m, int n_shell,
                                                       TimeScheme scheme) {
  auto& t = table();
  auto it = t.find(backend);
  if (it == t.end()) throw SolverError("particles", "no '" + backend + "' backend of the shell conduction is registered");
  return it->second(m, n_shell, scheme);
}

}  // namespace granrad
