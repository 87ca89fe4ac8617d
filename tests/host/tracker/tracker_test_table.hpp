// The table the portable tracker tests (tracker_test.cpp) run on, provided per build:
//   host (tracker_host_test.cpp): a reduced Table I model (31 x 31 grid, speeds 0, 4, 8,
//     12 m/s) solved and packed by host_tools at first use;
//   firmware (tests/firmware/unit/tracker_table1.cpp): the committed Table I in flash.
#pragma once

#include <cstdint>
#include <span>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/table/policy_table.hpp"

namespace mdptrack::test {

/// A loaded table: its model, its view, and the blob the view points into.
struct TrackerTestTable {
  model::ModelParams params;
  table::TableView view;
  std::span<const std::uint8_t> blob;
};

/// The table for this build (loaded once, never null).
const TrackerTestTable& Shared();

}  // namespace mdptrack::test
