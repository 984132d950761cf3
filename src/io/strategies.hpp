// The strategies as the files see them (private to src/io/): per method, the key of its
// settings in /search, the parser of those settings, and the writer and reader of its record
// in a results file (docs/RESULTS-FORMAT.md). One row per method, beside the library's table
// of strategies (src/search/strategies.cpp).
#pragma once

#include <nlohmann/json.hpp>

#include "springopt/io/json_util.hpp"
#include "springopt/problem.hpp"
#include "springopt/search.hpp"

namespace springopt::io {

struct StrategyIo {
  Method method;
  const char* key;  ///< its settings' key in /search ("" none): only this method may have it
  /// Reads the settings from /search (`so`; the key is absent for defaults) into s->strategy.
  void (*parse)(const JsonObject& so, const Problem& p, SearchSpec* s);
  /// Writes its record into the results document (nothing for a strategy without one).
  void (*write)(const SearchSpec& s, const SearchOutcome& out, nlohmann::json* doc);
  /// Reads its record back from a results document.
  void (*read)(const nlohmann::json& doc, SearchOutcome* out);
};

/// The row of method m.
const StrategyIo& strategy_io(Method m);
/// Every row, in Method order.
const std::vector<StrategyIo>& strategy_ios();

/// The stop record (search.hpp) as the results file writes it: {"reason", "detail"}.
nlohmann::json stop_json(const StopRecord& s);
/// Reads "search"/"stop" of a results document, if present.
std::optional<StopRecord> stop_from_json(const nlohmann::json& search);

}  // namespace springopt::io
