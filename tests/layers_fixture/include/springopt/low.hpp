// physics: includes a header of the study layer above it (the deliberate violation)
#pragma once
#include "springopt/high.hpp"
