// Every value type's JSON pair of the io layer in one include (for the edges that write or
// read whole files: results, compact rows, expectations, the CLI, the tests, python/).
#pragma once

#include "springopt/io/catalogue.hpp"
#include "springopt/io/datasheet.hpp"
#include "springopt/io/enums.hpp"
#include "springopt/io/evaluation.hpp"
#include "springopt/io/expect.hpp"
#include "springopt/io/json_util.hpp"
#include "springopt/io/load.hpp"
#include "springopt/io/manufacturing.hpp"
#include "springopt/io/problem.hpp"
#include "springopt/io/selection.hpp"
#include "springopt/io/study.hpp"
#include "springopt/io/tolerance.hpp"
#include "springopt/io/vendor.hpp"
