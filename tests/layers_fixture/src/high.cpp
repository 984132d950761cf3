// study: includes physics, which is allowed
#include "springopt/low.hpp"
