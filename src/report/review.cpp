// The interactive review page (review.hpp).
#include "review.hpp"

#include <map>

#include "springopt/reasons.hpp"
#include "springopt/verdict.hpp"

#include "front_table.hpp"
#include "html.hpp"
#include "springopt/figures.hpp"
#include "style.hpp"

namespace springopt::report_detail {

extern const char* const kReviewScript;  // src/report/review.js (review_assets.cpp, generated)
extern const char* const kReviewStyle;   // src/report/review.css

namespace {

// value − limit for a lower bound, limit − value for an upper one: positive passes.
double margin_of(double value, double limit, const std::string& relation) {
  if (relation == ">=" || relation == ">") return value - limit;
  if (relation == "<=" || relation == "<") return limit - value;
  return kNaN;
}

std::vector<ReviewCheck> checks_of(const Row& r, const std::vector<Exclusion>& out) {
  std::vector<ReviewCheck> v;
  for (const CheckResult* c : r.checks) {
    ReviewCheck k;
    k.kind = "check";
    k.name = c->name;
    k.value = c->value;
    k.limit = c->limit;
    k.relation = c->relation;
    k.unit = c->unit;
    k.margin = margin_of(c->value, c->limit, c->relation);
    k.status = status_name(c->status);
    k.advisory = c->advisory;
    for (const Exclusion& x : out) k.excludes = k.excludes || (x.kind != "figure" && x.name == c->name);
    v.push_back(k);
  }
  return v;
}

ReviewDesign design_of(const Results& results, const Row& r, const std::optional<Datasheet>& sheet) {
  ReviewDesign d;
  d.id = r.id;
  d.text = design_text(r);
  d.n = r.n;
  d.material = r.material;
  d.R = r.R;
  d.r = r.r;
  d.H0 = r.H0;
  d.part = r.e->design.part;
  d.admissible = r.admissible;
  d.searched = r.searched;
  d.admissible_text = r.admissible_text;
  for (const FigureDef& f : figure_table()) d.values.push_back(f.value(*r.e));
  d.checks = checks_of(r, exclusions(results.study, *r.e));
  if (sheet)
    for (const auto& row : report_html::datasheet_cells(*sheet)) d.sheet.emplace_back(row.at(0), row.at(1));
  return d;
}

void add_maps(const DesignFigureData& dd, ReviewPage* p) {
  std::size_t drawn = 0;
  for (const auto& [id, m] : dd.review) {
    if (!m.drawn || id >= p->designs.size()) continue;
    if (drawn++ == 0) {
      p->ny = m.ny;
      p->ntheta = m.ntheta;
      p->theta0 = m.limits.theta_min;
      p->theta1 = m.limits.theta_max;
      p->y0 = m.limits.y_min;
      p->y1 = m.limits.y_max;
    }
    if (m.ny != p->ny || m.ntheta != p->ntheta) continue;  // one grid for the page
    std::vector<int>& codes = p->designs[id].map.reasons;
    for (const MapNode& n : m.map) codes.push_back(static_cast<int>(n.reason));
  }
  p->map_note = drawn == 0 ? "No workspace maps: the report had no problem to compute them in (pass --problem)."
                           : std::to_string(drawn) + " of " + std::to_string(p->designs.size()) +
                                 " designs have a workspace map, on a grid of " + std::to_string(p->ntheta) + " × " +
                                 std::to_string(p->ny) + " cells in (θ, y).";
}

}  // namespace

ReviewPage review_page(const Results& results, const DesignFigureData& dd, const std::vector<Row>& rows, const Marks& mk,
                       const FrontSummary& front, const std::vector<std::optional<Datasheet>>& sheets,
                       const std::string& results_file) {
  ReviewPage p;
  p.title = problem_name(results);
  p.results_file = results_file;
  for (const FigureDef& f : figure_table()) p.axes.push_back({f.name, axis_unit(&f, rows), f.definition});
  for (const Objective& o : results.study.objectives) p.objectives.push_back({o.figure.name(), o.maximise});
  p.verdict = verdict(results);
  for (const FigureConstraint& c : results.study.constraints) p.constraints.push_back({c.figure.name(), c.check, c.at_least, c.value});
  std::map<double, std::string> materials;
  for (const Row& r : rows) {
    p.designs.push_back(design_of(results, r, r.id < sheets.size() ? sheets[r.id] : std::nullopt));
    materials.emplace(r.material, material_text(r));
  }
  p.materials.assign(materials.begin(), materials.end());
  auto mark = [&](const char* role, const std::string& label, const std::optional<std::size_t>& id) {
    if (id && *id < rows.size()) p.marks.push_back({role, label, *id});
  };
  mark("selected", "selected", mk.selected);
  mark("runner-up", "runner-up", mk.runner_up);
  mark("reference", mk.reference_label, mk.reference);
  mark("knee", "knee", front.knee);
  mark("compromise", "compromise", front.compromise);
  p.front = front.members;
  p.optimal = mk.optimal;
  for (const ReasonStyle& s : kReasons) p.reasons.push_back({static_cast<int>(s.reason), s.colour, s.text});
  add_maps(dd, &p);
  return p;
}

std::string review_html(const ReviewPage& p, std::string data) {
  // Inside <script>, "</" could close the element: JSON allows "<\/" for it.
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3)) data.insert(at + 1, "\\");
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                  "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
                  "style-src 'unsafe-inline'; img-src data:\">\n<title>Review: " +
                  html(p.title) + " (springopt)</title>\n<style>" + kReviewStyle + "</style>\n</head>\n<body>\n";
  h += "<noscript><p>This page needs JavaScript; index.html beside it is the static report.</p></noscript>\n";
  h += "<script type=\"application/json\" id=\"review-data\">" + data + "</script>\n";
  h += "<script>\n" + std::string(kReviewScript) + "\n</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace springopt::report_detail
