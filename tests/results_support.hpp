// The results document of an outcome and the merge of in-memory parts, for tests that
// build outcomes by hand (the CLI goes through run_study and load_results).
#pragma once

#include <string>
#include <vector>

#include "springopt/io/results.hpp"

namespace springopt::testing {

inline nlohmann::json results_json(const Problem& p, const SearchSpec& s, const SearchOutcome& out,
                                   const std::optional<ReferenceReport>& ref, const RunOptions& o) {
  return to_json(make_results(p, s, out, ref, o));
}

inline nlohmann::json merge_results(const std::vector<nlohmann::json>& parts, const std::vector<std::string>& files) {
  std::vector<Results> rs;
  ResultsReadOptions o;
  o.recreate_problem = false;
  for (std::size_t i = 0; i < parts.size(); ++i) rs.push_back(results_from_json(parts[i], files[i], o));
  return to_json(merge(std::move(rs)));
}

}  // namespace springopt::testing
