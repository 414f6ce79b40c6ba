// Segment merging by collinearity, used by the `default` preset in place of the thesis's
// neighbour rules (which compare only one end and so join lines of different slope).
#pragma once

#include "core/detect/types.h"

namespace lintel {

// Joins near-vertical segments that lie on one line: x within `hgap` px where they meet and
// a vertical gap (or overlap) no larger than `vgap` px. a = bottom, b = top on output.
Segments MergeVerticalCollinear(const Segments& segments, double hgap, double vgap);

// Joins segments of similar direction whose end points lie within `vgap` px of the other's
// line and whose gap along the line is at most `hgap` px. a = left, b = right on output.
Segments MergeHorizontalCollinear(const Segments& segments, double hgap, double vgap);

}  // namespace lintel
