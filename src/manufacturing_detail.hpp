// What the files of the maker's checks share (src/manufacturing*.cpp, src/wire_stress.cpp,
// src/workspace_loads.cpp): the {fmt} text of the checks' basis lines, unit helpers, and the
// wire-stress search's internals that the workspace extremes use. Private to the library.
#pragma once

#include <fmt/printf.h>

#include <string>

#include "springopt/manufacturing.hpp"

namespace springopt::manufacturing_detail {

constexpr double kPi = 3.14159265358979323846;

// printf-style text of the checks' `basis` lines, type-checked and of any length ({fmt}).
template <class... Args>
std::string format(const char* f, const Args&... args) {
  return fmt::sprintf(f, args...);
}

inline double mm(double m) { return m * 1e3; }
inline double mpa(double pa) { return pa * 1e-6; }

/// The fast search of max_wire_stress: skips coils whose bound cannot beat `floor_g` (|M|²
/// of a maximum already known); returns coil = −1 when no coil can.
WireStress max_wire_stress_above(const Spring& s, Pose pose, Vec2 end, const SpringForce& f, double floor_g,
                                 WireStressScratch& scratch);
/// The wire stress at coil `coil`, angle `alpha` (internal_moments at that point).
WireStress wire_stress_at(const Spring& s, Pose pose, Vec2 end, const SpringForce& f, int coil, double alpha);

}  // namespace springopt::manufacturing_detail
