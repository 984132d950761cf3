// The review page's embedded data (review_page.hpp, io/documents.hpp review_page_text): the
// page model as one JSON document, which review.html's script reads (docs/REPORT.md, "The
// review page"). Undefined numbers are null.
#include "springopt/io/documents.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/review_page.hpp"

namespace springopt {

namespace {

nlohmann::json checks_json(const std::vector<ReviewCheck>& checks) {
  nlohmann::json a = nlohmann::json::array();
  for (const ReviewCheck& c : checks)
    a.push_back({{"kind", c.kind}, {"name", c.name}, {"value", number_or_null(c.value)}, {"limit", number_or_null(c.limit)},
                 {"margin", number_or_null(c.margin)}, {"relation", c.relation}, {"unit", c.unit}, {"status", c.status},
                 {"advisory", c.advisory}, {"excludes", c.excludes}});
  return a;
}

nlohmann::json design_json(const ReviewDesign& d) {
  nlohmann::json values = nlohmann::json::array(), sheet = nlohmann::json::array();
  for (double v : d.values) values.push_back(number_or_null(v));
  for (const auto& [q, v] : d.sheet) sheet.push_back({q, v});
  std::string map;  // one digit a node (Reason codes are 0..7)
  for (int r : d.map.reasons) map.push_back(static_cast<char>('0' + r));
  return {{"id", d.id}, {"text", d.text}, {"n", number_or_null(d.n)}, {"material", number_or_null(d.material)},
          {"R", number_or_null(d.R)}, {"r", number_or_null(d.r)}, {"H0", number_or_null(d.H0)}, {"part", d.part},
          {"admissible", d.admissible}, {"searched", d.searched}, {"admissible_text", d.admissible_text},
          {"values", values}, {"checks", checks_json(d.checks)}, {"sheet", sheet}, {"map", map}};
}

}  // namespace

std::string review_page_text(const ReviewPage& p) {
  nlohmann::json axes = nlohmann::json::array(), objectives = nlohmann::json::array(), designs = nlohmann::json::array(),
                 marks = nlohmann::json::array(), materials = nlohmann::json::array(), reasons = nlohmann::json::array();
  for (const ReviewAxis& a : p.axes) axes.push_back({{"name", a.name}, {"unit", a.unit}, {"definition", a.definition}});
  for (const ReviewObjective& o : p.objectives) objectives.push_back({{"figure", o.figure}, {"maximise", o.maximise}});
  nlohmann::json constraints = nlohmann::json::array();
  for (const ReviewConstraint& c : p.constraints)
    constraints.push_back({{"figure", c.figure}, {"check", c.check}, {"at_least", c.at_least}, {"value", number_or_null(c.value)}});
  for (const ReviewDesign& d : p.designs) designs.push_back(design_json(d));
  for (const ReviewMark& m : p.marks) marks.push_back({{"role", m.role}, {"label", m.label}, {"id", m.id}});
  for (const auto& [id, text] : p.materials) materials.push_back({{"id", id}, {"text", text}});
  for (const ReviewReason& r : p.reasons) reasons.push_back({{"code", r.code}, {"colour", r.colour}, {"text", r.text}});
  const nlohmann::json j = {
      {"format", "springopt-review/1"}, {"title", p.title}, {"verdict", p.verdict}, {"results_file", p.results_file},
      {"axes", axes}, {"objectives", objectives}, {"constraints", constraints}, {"designs", designs}, {"marks", marks}, {"front", p.front},
      {"optimal", p.optimal}, {"materials", materials}, {"reasons", reasons},
      {"grid", {{"ny", p.ny}, {"ntheta", p.ntheta}, {"theta0", p.theta0}, {"theta1", p.theta1}, {"y0", p.y0}, {"y1", p.y1}}},
      {"map_note", p.map_note}};
  return j.dump(-1) + "\n";
}

}  // namespace springopt
