// An Evaluation's JSON form (docs/RESULTS-FORMAT.md, "designs"): to_json and
// evaluation_from_json, a symmetric pair (tests/test_io_roundtrip.cpp), and the figures of one
// pose for the `pose` command.
#pragma once

#include <nlohmann/json.hpp>

#include "springopt/evaluate.hpp"

namespace springopt {

/// {"design", "spring", "A_w", "A_w_error", "A_xy", "A_xy_error", "min_fJ",
///  "min_fJ_pose": {"y", "theta"}, "poses_evaluated", "feasible_samples", "extremes", "timing_s",
///  "figures": {name: value}, "figure_errors": {name: error, for figures that have one}}.
/// Numbers that are undefined (empty workspace) are written as null.
nlohmann::json to_json(const Evaluation& e);

/// The figures of one pose: x, l, T, Kp, K, f, KJ, fJ, feasible, reason, …
nlohmann::json pose_to_json(const PoseMechanics& pm, Reason reason);
/// Reads an Evaluation back from its JSON form (as written in "designs").
Evaluation evaluation_from_json(const nlohmann::json& j);

}  // namespace springopt
