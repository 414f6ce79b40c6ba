// Where the laser stripe lies on a flat calibration target: the median sub-pixel row over the
// target's columns (marked by the user, or the widest flat run the stripe shows), per laser
// pair and over several pairs.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/laser/stripe.h"

namespace lintel {

struct ColumnSpan {
  int first = 0, last = -1;  // inclusive, image columns
  int width() const { return last - first + 1; }
  bool operator==(const ColumnSpan&) const = default;
};

struct TargetRow {
  double row = 0;     // median stripe row over the span (px); valid when error is empty
  int columns = 0;    // columns of the span where the stripe was found
  ColumnSpan span;    // the columns measured
  std::string error;  // why there is no row
};

// Fewer columns with a stripe than this and the row is refused (a target too small or dark).
inline constexpr int kMinTargetColumns = 20;

// The widest run of columns where the stripe is found and flat (neighbouring rows within
// max_step_px: a plane square to the camera draws a level line), trimmed by a tenth at each
// end (the corners bend it). nullopt when no run reaches kMinTargetColumns.
std::optional<ColumnSpan> WidestFlatRun(const StripeProfile& stripe, double max_step_px = 1.0);

// The median row over `span` (or the widest flat run when none is given).
TargetRow MeasureTargetRow(const StripeProfile& stripe, std::optional<ColumnSpan> span);

// The median of several pairs' rows (each must be valid); NaN for none.
double MedianRow(const std::vector<TargetRow>& rows);

}  // namespace lintel

namespace lintel {

// Several pairs' rows as one sample: the median of the valid rows, when more than half of the
// pairs gave one (a person walking past spoils a pair, not the sample).
struct CombinedRow {
  double row = 0;
  int columns = 0;  // the fewest columns a valid pair measured
  int valid = 0;    // pairs that gave a row
  std::string error;
};
CombinedRow CombinePairRows(const std::vector<TargetRow>& rows);

}  // namespace lintel
