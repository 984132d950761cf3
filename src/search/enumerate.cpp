// Enumeration (docs/SEARCH.md, "Enumerate"): every design of the space, this shard's share,
// screened first when RunOptions::screen asks.
#include "internal.hpp"
#include "springopt/design_space.hpp"

namespace springopt::search_detail {

std::vector<std::size_t> run_enumerate(const SearchSpec& s, Archive& a) {
  const RunOptions& o = a.options();
  const DesignSpace space = DesignSpace::of(s);
  std::vector<Design> all;  // this shard's share: index % shard_count == shard_index
  for (std::size_t i = static_cast<std::size_t>(o.shard_index); i < space.size(); i += static_cast<std::size_t>(o.shard_count))
    all.push_back(space.design(i));
  const std::vector<std::size_t> candidates = o.screen ? a.add_screened(s, all) : a.add(all);
  a.outcome().stages.push_back({"all", candidates, {}});
  a.outcome().stop = StopRecord{StopReason::exhausted, std::string(o.shard_count > 1 ? "every design of this shard of the space"
                                                                                        : "every design of the space") +
                                                           " (" + std::to_string(all.size()) + ") was evaluated"};
  return candidates;
}

}  // namespace springopt::search_detail

// The settings' rules (search.hpp; docs/SEARCH.md), checked by run_search through the table of
// strategies (strategies.cpp).
bool springopt::EnumerateSettings::valid(std::string*) const { return true; }
