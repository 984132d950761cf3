#include "springopt/text.hpp"

#include <sstream>

namespace springopt {

std::string g6(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace springopt
