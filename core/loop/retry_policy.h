// When the loop measures a candidate again, and what a refusal says about it. Pure functions
// over a track's notes and a verification, for the loop and its tests.
//
// A refusal doubles the wait before the next try (from the second on: the first may be the
// view's fault, and the retry is centred), so the laser's duty cycle goes to doorways. A weak
// measurement does not: far off (beyond loop.far_m) the stripe is faint and a door spans few
// columns, and a dark leaf returns too little light at any distance within announcing range.
// Such a candidate is measured again once the chair has come loop.retry_nearer of the
// distance nearer, where the stripe is brighter.
#pragma once

#include <optional>
#include <vector>

#include "core/laser/verify.h"
#include "core/loop/tracker.h"
#include "core/params/params.h"

namespace lintel::loop {

// A refusal that says little about the candidate (see above).
bool WeakRefusal(const Verification& v, const LoopParams& p);
// The two sides were on facing walls: the candidate spanned the corridor itself (the jambs
// of two doors on opposite walls, or the corridor's far part between them).
bool SpansCorridor(const Verification& v);
// Notes a refusal in the track: its failure count and whether it was weak.
void NoteRefusal(Track* track, const Verification& v, const LoopParams& p);
// Seconds after track.last_try_s before it is worth another measurement.
double RetryWait(const Track& track, const LoopParams& p);

// Share of `box`'s columns that lie inside `span`'s (0 when they do not overlap).
float ColumnsInside(const cv::Rect2f& box, const cv::Rect2f& span);
// The box of `boxes` whose centre column is nearest `box`'s, over at least half the rows of
// the shorter, and no farther than box's width (40 px at least); none if there is none.
std::optional<cv::Rect2f> NearestOverSameRows(const cv::Rect2f& box,
                                              const std::vector<cv::Rect2f>& boxes);

}  // namespace lintel::loop
