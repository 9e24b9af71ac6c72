// A log's tables (matches/match/log_tables.h) as Python: {"header": dict, "summary": dict or None,
// "robots", "ball", "events": {column: numpy array}} where a category column is a pair (codes,
// names) for pandas.Categorical.from_codes and an event field a list. The arrays own the parsed
// vectors (no copy); mslsim/tables.py makes the DataFrames.
#pragma once

#include <pybind11/pybind11.h>

#include "matches/match/log_tables.h"

namespace mslsim::python {

pybind11::dict log_columns(LogTables&& tables);

}  // namespace mslsim::python
