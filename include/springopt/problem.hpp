// Problem files (JSON, SI units; schema in docs/PROBLEM-FORMAT.md): the joint, cables,
// limits, the spring's free height, materials, model options and optionally a design.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "springopt/design.hpp"
#include "springopt/joint.hpp"
#include "springopt/manufacturing.hpp"
#include "springopt/material.hpp"
#include "springopt/spring.hpp"
#include "springopt/tolerance.hpp"
#include "springopt/workspace.hpp"

namespace springopt {

/// Model options as the problem file declares them (all have defaults).
struct ModelOptions {
  SpringOptions spring;
  WorkspaceOptions workspace;
};

struct Problem {
  std::string file;              ///< path it was loaded from ("<memory>" otherwise)
  std::string name;
  std::string description;
  Joint joint;
  Limits limits;
  double free_height = 0.0;      ///< spring free height H0 [m]
  std::vector<Material> materials;
  std::string materials_source;  ///< the catalogue file, or "inline"
  ModelOptions model;
  std::optional<Design> design;
  /// The spring maker's checks (/checks; defaults if absent) and the tensile-strength
  /// table they use (/checks/tensile_catalog, resolved against the problem's folder;
  /// empty when none is named: the stress checks are then not evaluable).
  MakerOptions checks;
  TensileTable tensile;
  /// Manufacturing tolerances (/tolerances, docs/TOLERANCES.md): when set, every
  /// evaluation also gives the intervals of its figures over the tolerance box.
  std::optional<ToleranceSpec> tolerances;
  /// Sections for later layers (search, objectives, selection), kept as parsed JSON and
  /// validated by those layers; null when absent.
  nlohmann::json search;
  nlohmann::json raw;            ///< the whole document as read
  std::string document;          ///< the whole document as read, as compact JSON text (dump())
};

/// Loads and validates a problem file. A catalogue named in it is resolved relative to
/// the problem file's folder. Throws InputError naming file, JSON path, value and rule.
Problem load_problem(const std::string& file);

/// Validates a parsed document; `where` names it in messages; `base_dir` resolves
/// catalogue paths.
Problem parse_problem(const nlohmann::json& doc, const std::string& where,
                      const std::string& base_dir);

/// Parses "n=10,material=4,R=0.015,r=0.0015[,H0=0.105]" (keys in any order, each once).
/// Lengths may carry a unit (mm, cm, m, in; a bare number is in metres): the coil as one of
/// R, D, OD, ID, the wire as r or d, the free length as H0 or L0 ("D=30mm,d=3mm,L0=105mm").
/// n may be fractional; material is an id, or a name or alias of `materials`. A length
/// implausible for its quantity (a radius of 15 m) is refused with the likely unit slip.
/// Throws InputError quoting the text and the offending item.
Design parse_design(const std::string& text, const std::vector<Material>& materials = {});

class JsonObject;
/// Reads a design object {n, material, R, r, H0?, part?} and checks it against the problem
/// (known material, n ≥ 1, 0 < r < R, H0 > 0): InputError with the object's file and path.
Design parse_design_object(const JsonObject& o, const Problem& p);

/// Checks a design against the problem (known material, n ≥ 1, 0 < r < R, H0 > 0) and
/// builds the spring. `where` names the design's source in messages.
Spring make_spring(const Problem& p, const Design& d, const std::string& where = "--design");

/// JSON forms used in outputs (and read back by round-trip tests). A design's vendor data
/// (stock lists) is written under "vendor" (docs/RESULTS-FORMAT.md).
nlohmann::json to_json(const Design& d);
nlohmann::json to_json(const VendorData& v);
/// Reads to_json(VendorData) back (results files); throws InputError naming `where`.
VendorData vendor_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json to_json(const ModelOptions& m);

}  // namespace springopt
