// The laser pairs in a loop or bench recording, found by the rules the PairTaker takes them
// by: a frame that started settle_ms after the laser was last reported on is a laser-off frame;
// the first frame that started settle_ms after the controller reported the laser on, within
// max_gap_s of the newest laser-off frame, is its laser-on partner (one pair per flash). So a
// walk recorded with the laser, or a target recorded in the bench's laser pairs mode, can be
// calibrated from later.
#pragma once

#include <string>
#include <vector>

#include "core/record/recording.h"
#include "core/rig/pair_taker.h"

namespace lintel::loop {

// The pairs up to the end or the first damage (*error then says where; the pairs before it
// are returned).
std::vector<LaserPair> RecordedPairs(RecordingReader& reader, double settle_ms, double max_gap_s,
                                     std::string* error);

}  // namespace lintel::loop
