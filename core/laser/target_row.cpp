#include "core/laser/target_row.h"

#include <algorithm>
#include <cmath>

namespace lintel {

namespace {
double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(mid), v.end());
  if (v.size() % 2) return v[mid];
  const double upper = v[mid];
  return (*std::max_element(v.begin(), v.begin() + long(mid)) + upper) / 2;
}
}  // namespace

std::optional<ColumnSpan> WidestFlatRun(const StripeProfile& stripe, double max_step_px) {
  const int n = int(stripe.row.size());
  ColumnSpan best, run;
  bool in_run = false;
  for (int x = 0; x <= n; ++x) {
    const bool found = x < n && stripe.status[size_t(x)] == StripeStatus::kFound;
    const bool continues =
        found && in_run &&
        std::abs(stripe.row[size_t(x)] - stripe.row[size_t(x - 1)]) <= max_step_px;
    if (continues) {
      run.last = x;
      continue;
    }
    if (in_run && run.width() > best.width()) best = run;
    in_run = found;
    run = {x, x};
  }
  if (best.width() < kMinTargetColumns) return std::nullopt;
  const int trim = best.width() / 10;
  return ColumnSpan{best.first + trim, best.last - trim};
}

TargetRow MeasureTargetRow(const StripeProfile& stripe, std::optional<ColumnSpan> span) {
  TargetRow out;
  const int n = int(stripe.row.size());
  if (!span) span = WidestFlatRun(stripe);
  if (!span) {
    out.error = "no flat laser stripe of " + std::to_string(kMinTargetColumns) +
                " columns or more: is the target lit by the laser and square to the camera?";
    return out;
  }
  out.span = {std::clamp(span->first, 0, n - 1), std::clamp(span->last, 0, n - 1)};
  std::vector<double> rows;
  for (int x = out.span.first; x <= out.span.last; ++x)
    if (stripe.status[size_t(x)] == StripeStatus::kFound) rows.push_back(stripe.row[size_t(x)]);
  out.columns = int(rows.size());
  if (out.columns < kMinTargetColumns) {
    out.error = "the laser stripe was found in " + std::to_string(out.columns) + " of columns " +
                std::to_string(out.span.first) + "-" + std::to_string(out.span.last) +
                " (at least " + std::to_string(kMinTargetColumns) + " needed)";
    return out;
  }
  out.row = Median(rows);
  return out;
}

double MedianRow(const std::vector<TargetRow>& rows) {
  std::vector<double> v;
  for (const TargetRow& r : rows) v.push_back(r.row);
  return Median(v);
}

}  // namespace lintel

namespace lintel {

CombinedRow CombinePairRows(const std::vector<TargetRow>& rows) {
  CombinedRow out;
  std::vector<TargetRow> valid;
  std::string first_error;
  for (const TargetRow& r : rows) {
    if (r.error.empty())
      valid.push_back(r);
    else if (first_error.empty())
      first_error = r.error;
  }
  out.valid = int(valid.size());
  if (rows.empty() || 2 * out.valid <= int(rows.size())) {
    out.error = std::to_string(out.valid) + " of " + std::to_string(rows.size()) +
                " laser pairs gave a row" + (first_error.empty() ? "" : ": " + first_error);
    return out;
  }
  out.row = MedianRow(valid);
  out.columns = valid.front().columns;
  for (const TargetRow& r : valid) out.columns = std::min(out.columns, r.columns);
  return out;
}

}  // namespace lintel
