#include "springopt/material.hpp"


namespace springopt {

const Material* find_material(const std::vector<Material>& mats, int id) {
  for (const Material& m : mats)
    if (m.id == id) return &m;
  return nullptr;
}

std::string material_key(const std::string& text) {
  std::string k;
  for (char c : text) {
    if (c >= 'A' && c <= 'Z') k += static_cast<char>(c - 'A' + 'a');
    else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) k += c;
  }
  return k;
}

std::vector<const Material*> materials_named(const std::vector<Material>& mats, const std::string& text) {
  std::vector<const Material*> out;
  const std::string key = material_key(text);
  if (key.empty()) return out;
  for (const Material& m : mats) {
    bool match = material_key(m.name) == key;
    for (const std::string& a : m.aliases) match = match || material_key(a) == key;
    if (match) out.push_back(&m);
  }
  return out;
}

const Material* find_material(const std::vector<Material>& mats, const std::string& text) {
  const auto found = materials_named(mats, text);
  return found.size() == 1 ? found[0] : nullptr;
}

}  // namespace springopt
