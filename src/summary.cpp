// summary (results.hpp): the lines the CLI prints after a run, from the typed Results.
#include <cmath>
#include <sstream>

#include "springopt/enum_names.hpp"
#include "springopt/text.hpp"

#include "springopt/results.hpp"
#include "springopt/verdict.hpp"

namespace springopt {
namespace {

std::string lines(const Results& r, std::optional<double> wall_s) {
  const SearchOutcome& out = r.outcome;
  std::ostringstream s;
  s.precision(6);
  s << "problem " << r.recorded.name << ": " << out.evaluations.size() << " designs evaluated ("
    << io::name_of(io::kMethods, r.study.method());
  if (wall_s) s << ", " << *wall_s << " s";
  s << ")\n";
  for (const StageOutcome& st : out.stages) {
    s << "  stage " << st.name << ": ";
    if (st.selection.selected == SelectionResult::npos) {
      s << "no admissible design\n";
      continue;
    }
    s << "selected " << design_text(out.evaluations.at(st.selection.selected).design) << ", optimal set of "
      << st.selection.optimal_set.size() << "\n";
  }
  if (!out.selected) {
    s << "no admissible design\n";
    return s.str();
  }
  const Evaluation& sel = out.evaluations.at(*out.selected);
  s << "selected: " << design_text(sel.design) << "  A_w = " << sel.workspace.A_w << " ± " << sel.workspace.A_w_error
    << " m·rad, min f_J = ";
  s << json_number_text(sel.workspace.min_fJ);
  s << "\n";
  s << "optimal set (" << out.optimal_set.size() << "):";
  for (std::size_t id : out.optimal_set) s << " [" << design_text(out.evaluations.at(id).design) << "]";
  s << "\n";
  if (out.runner_up) {
    const Evaluation& ru = out.evaluations.at(*out.runner_up);
    s << "runner-up: " << design_text(ru.design) << "  A_w = " << ru.workspace.A_w;
    for (const FigureMargin& m : margins(r.study, sel, ru))
      if (m.figure == "A_w") {  // when A_w is a criterion
        s << " (selected ahead by ";
        s << json_number_text(m.difference);
        s << " m·rad)";
      }
    s << "\n";
  }
  if (r.reference) {
    const Evaluation& ref = out.evaluations.at(r.reference->id);
    s << r.study.reference_label << ": " << design_text(ref.design) << "  A_w = " << ref.workspace.A_w
      << ", in optimal set: " << (r.reference->in_optimal_set ? "yes" : "no")
      << ", selected: " << (r.reference->is_selected ? "yes" : "no") << "\n";
  }
  return s.str();
}

}  // namespace

std::string summary(const Results& r, std::optional<double> wall_s) {
  std::string s = verdict(r) + "\n\n" + lines(r, wall_s);
  const std::vector<ReasonCount> counts = reason_counts(r.study, r.outcome);
  if (!counts.empty()) {
    s += "why designs are out (designs per rule):\n";
    for (const ReasonCount& c : counts) s += "  " + std::to_string(c.designs) + " × " + c.rule + "\n";
  }
  return s;
}

}  // namespace springopt
