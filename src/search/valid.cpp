// The validity rules of the search's run options (RunOptions, search.hpp), the ranges the
// command line enforces. Each strategy's settings have their rules in the strategy's own
// file (enumerate.cpp, staged.cpp, nlopt.cpp, nsga2.cpp); run_search refuses invalid
// settings through the table of strategies (strategies.cpp).
#include <string>

#include "../valid_rules.hpp"
#include "springopt/search.hpp"

namespace springopt {
using valid_detail::Rules;

bool RunOptions::valid(std::string* why) const {
  Rules c(why);
  c.in("threads", threads, 0, 1024).in("shard_count", shard_count, 1, 1e6).that(
      shard_index >= 0 && shard_index < shard_count, "shard_index", shard_index, "must be in [0, shard_count)");
  return c.ok();
}

}  // namespace springopt
