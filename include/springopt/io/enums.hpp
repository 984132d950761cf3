// The enum tables (springopt/enum_names.hpp) read from a JSON object's key.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

#include "springopt/enum_names.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/manufacturing.hpp"
#include "springopt/search.hpp"
#include "springopt/selection.hpp"
#include "springopt/spring.hpp"
#include "springopt/tolerance.hpp"

namespace springopt::io {

/// Reads the required o[key] as a name of `table`: an InputError "must be one of ..." for
/// any other name (and JsonObject::string's for a missing key or a non-string).
template <class E, std::size_t N>
E read_enum(const JsonObject& o, const char* key, const EnumTable<E, N>& table) {
  const std::optional<E> v = value_of(table, o.string(key));
  if (!v) o.fail(key, "must be one of " + quoted_names(table));
  return *v;
}

/// As read_enum, with `fallback` when the key is absent.
template <class E, std::size_t N>
E read_enum(const JsonObject& o, const char* key, const EnumTable<E, N>& table, E fallback) {
  return o.has(key) ? read_enum(o, key, table) : fallback;
}

}  // namespace springopt::io
