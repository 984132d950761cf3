// Problem files (JSON, SI units; schema in docs/PROBLEM-FORMAT.md): the joint, cables,
// limits, the spring's free height, materials, model options and optionally a design.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
  /// spring.valid() and workspace.valid(), the broken rule prefixed "spring: " or "workspace: ".
  bool valid(std::string* why = nullptr) const;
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
  /// The whole document as read, as compact JSON text (the JSON library's compact dump): what the
  /// results file embeds (/problem/document) and digests, and what the io layer reads the
  /// study from (io/load.hpp: parse_search). Empty for a Problem not read from a document.
  std::string document;
};

// Loading (load_problem, load_study) is in io/load.hpp; the JSON forms (parse_problem,
// parse_design_object, to_json of Design and ModelOptions) are in io/problem.hpp.

/// Parses "n=10,material=4,R=0.015,r=0.0015[,H0=0.105]" (keys in any order, each once).
/// Lengths may carry a unit (mm, cm, m, in; a bare number is in metres): the coil as one of
/// R, D, OD, ID, the wire as r or d, the free length as H0 or L0 ("D=30mm,d=3mm,L0=105mm").
/// n may be fractional; material is an id, or a name or alias of `materials`. A length
/// implausible for its quantity (a radius of 15 m) is refused with the likely unit slip.
/// Throws InputError "WHAT "TEXT": ITEM: RULE" (`what` names where the text was given:
/// "--design" by default, "--expect 2 design" for a design inside an expectation).
Design parse_design(const std::string& text, const std::vector<Material>& materials = {},
                    const std::string& what = "--design");

/// The first rule design `d` breaks against problem `p`, in this order: n >= 1 (and
/// finite), R > 0, r > 0, r < R, H0 > 0, the bounds of bounds.hpp (H0 defaulting to the
/// problem's free height), a known material id. `key` is the design key ("n", "material",
/// "R", "r", "H0") and `rule` the message's rule; key is null when the design breaks none.
struct DesignViolation {
  const char* key = nullptr;
  std::string rule;
};
DesignViolation design_violation(const Problem& p, const Design& d);

/// Checks a design against the problem (known material, n ≥ 1, 0 < r < R, H0 > 0) and
/// builds the spring. `where` names the design's source in messages.
Spring make_spring(const Problem& p, const Design& d, const std::string& where = "--design");

}  // namespace springopt
