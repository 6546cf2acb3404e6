#include "reference/contact/contact_registry.hpp"

#include <map>

#include "reference/core/error.hpp"

namespace granrad {

namespace {
std::map<std::string, ContactFactory>& table() {
  static std::map<std::string, ContactFactory> t = {
      {"reference", [](ContactList c) { return std::make_unique<ContactConduction>(std::move(c)); }}};
  return t;
}
}  // namespace

void register_contact_backend(const std::string& backend, ContactFactory f) { table()[backend] = std::move(f); }

std::unique_ptr<ContactConduction> make_contact_conduction(const std::string& backend, ContactList contacts) {
  auto& t = table();
  auto it = t.find(backend);
  if (it == t.end()) throw SolverError("contact", "no '" + backend + "' backend of the contact conduction is registered");
  return it->second(std::move(contacts));
}

}  // namespace granrad
