#include "springopt/material.hpp"

#include <nlohmann/json.hpp>

#include "springopt/bounds.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/types.hpp"
#include "springopt/io/values.hpp"

namespace springopt {

std::vector<Material> parse_materials(const nlohmann::json& array, const std::string& where,
                                      const std::string& path) {
  if (!array.is_array())
    throw InputError(input_error_message(where, path, array, "must be a JSON array of material objects"));
  if (array.empty()) throw InputError(input_error_message(where, path, array, "must list at least one material"));
  std::vector<Material> mats;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const JsonObject o(array[i], where, path + "/" + std::to_string(i));
    o.allow_only({"id", "name", "aliases", "standard", "E", "G", "density", "density_source", "tensile_strength",
                  "source", "notes"});
    Material m;
    m.id = o.integer("id");
    m.name = o.string("name");
    if (m.name.empty()) o.fail("name", "must not be empty");
    if (o.has("aliases")) {
      const nlohmann::json& a = o.at("aliases");
      if (!a.is_array()) o.fail("aliases", "must be an array of strings");
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!a[k].is_string() || material_key(a[k].get<std::string>()).empty())
          throw InputError(input_error_message(where, o.path_of("aliases") + "/" + std::to_string(k), a[k],
                                               "must be a string with at least one letter or digit"));
        m.aliases.push_back(a[k].get<std::string>());
      }
    }
    m.standard = o.string("standard", "");
    o.string("density_source", "");
    m.E = o.positive("E");
    if (const std::string rule = bounds::modulus_rule(m.E); !rule.empty()) o.fail("E", rule);
    m.G = o.positive("G");
    if (const std::string rule = bounds::shear_modulus_rule(m.G, m.E); !rule.empty()) o.fail("G", rule);
    if (o.has("density")) m.density = o.positive("density");
    if (m.density)
      if (const std::string rule = bounds::density_rule(*m.density); !rule.empty()) o.fail("density", rule);
    // Tensile-strength data (EN 10270 tables) are read by the later checks layer; here
    // only their shape is checked.
    if (o.has("tensile_strength") && !o.at("tensile_strength").is_object() &&
        !o.at("tensile_strength").is_array())
      o.fail("tensile_strength", "must be null, a JSON object or a JSON array");
    m.source = o.string("source", "");
    o.string("notes", "");
    for (std::size_t k = 0; k < mats.size(); ++k)
      if (mats[k].id == m.id)
        o.fail("id", "duplicate material id (already used at " + path + "/" + std::to_string(k) + ")");
    // No alias may read as an id (a name or alias shared by two materials is ambiguous and
    // found by neither: find_material).
    for (std::size_t a = 0; a < m.aliases.size(); ++a) {
      const std::string& t = m.aliases[a];
      const auto b = t.find_first_not_of(" \t"), e = t.find_last_not_of(" \t");
      if (t.substr(b, e - b + 1).find_first_not_of("0123456789") == std::string::npos)
        throw InputError(input_error_message(where, o.path_of("aliases") + "/" + std::to_string(a), t,
                                             "must not be a number (it would read as an id)"));
    }
    mats.push_back(std::move(m));
  }
  return mats;
}

std::vector<Material> load_materials(const std::string& file) {
  const nlohmann::json doc = read_json_file(file);
  const JsonObject o(doc, file, "");
  o.allow_only({"format", "description", "materials"});
  if (o.string("format") != "springopt-materials/1") o.fail("format", "must be \"springopt-materials/1\"");
  o.string("description", "");
  return parse_materials(o.at("materials"), file, "/materials");
}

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
