// Markdown report and search plot (drawn with OpenCV, so the headless runner needs no Qt).
#include "core/tune/tune_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/params/param_table.h"

namespace lintel::tune {
namespace {

std::string F3(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", v);
  return b;
}

const cv::Scalar kColours[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                               {34, 189, 188},  {207, 190, 23}};

// When the search kept nothing: what it tried, how far it went, and what held it back.
std::string WhyNothingChanged(const TuneResult& r) {
  std::ostringstream out;
  out << "\n## Why nothing changed\n\n";
  if (r.cancelled) return out.str() + "The search was cancelled.\n";
  std::string keys;
  for (size_t i = 0; i < r.keys.size(); ++i) keys += (i ? ", " : "") + r.keys[i];
  double reach = 0, lo = 1, hi = 0, base = 0;
  int refused = 0, evaluated = 0, better = 0;
  const int final_search = r.history.empty() ? 0 : r.history.back().search;
  for (const Evaluation& e : r.history) {
    if (e.search == final_search && e.index == 0) base = e.objective;
  }
  for (const Evaluation& e : r.history) {
    if (e.refused) {
      ++refused;
      continue;
    }
    ++evaluated;
    reach = std::max(reach, e.reach);
    lo = std::min(lo, e.objective);
    hi = std::max(hi, e.objective);
    if (e.search == final_search && e.objective > base + 1e-9) ++better;
  }
  out << "Tried: " << r.keys.size() << " parameters (" << keys << "), " << evaluated
      << " configurations evaluated, moving them up to " << std::lround(100 * reach)
      << "% of their ranges from the base";
  if (refused)
    out << "; " << refused << " more crossed a limit between parameters and were refused";
  if (!r.switches.empty()) {
    std::string names;
    for (size_t i = 0; i < r.switches.size(); ++i) names += (i ? ", " : "") + r.switches[i];
    out << "; the cue switches (" << names << ") each flipped";
  }
  out << ".\n\n";
  if (hi - lo < 0.005) {
    out << "- The objective was flat: every configuration tried scored F1 " << F3(lo) << " to "
        << F3(hi) << ". These parameters do not decide what these labels show; label frames "
        << "where the detector is wrong, or search other parameters (--tune-keys).\n";
  } else if (better == 0) {
    out << "- No configuration beat the base on the items searched (best " << F3(hi) << ", base "
        << F3(base) << "): the base is where these labels put it.\n";
  } else {
    out << "- " << better << " configurations beat the base on the items searched (up to " << F3(hi)
        << " against " << F3(base) << "), and none held on every quarter of them "
        << "(a quarter held back): the gains were in some pictures and losses in others.\n";
  }
  if (r.doors < 40)
    out << "- Only " << r.doors << " doors are labelled: a quarter of them is about "
        << (r.doors + 3) / 4 << ", too few to tell a change from chance. Label more frames "
        << "(40 doors or more).\n";
  return out.str();
}

}  // namespace

std::string ReportMarkdown(const TuneResult& r, const DetectorParams& base,
                           const std::string& set_description, const TuneOptions& o) {
  std::ostringstream out;
  out << "# Tuning report\n\n"
      << "Set: " << set_description << ".  \n"
      << "Objective: F1 of detections matched at IoU >= " << F3(o.rules.min_iou)
      << (o.tune_threshold ? ", at the best score threshold on the items searched; held-out "
                             "items are scored at the threshold each config carries (score.min)"
                           : ", at the config's score threshold (score.min, not searched)")
      << (r.model_threshold_searched
              ? "; the trained scorer's own threshold is searched with it (the tuned "
                "door_model carries the one chosen)"
              : "")
      << ". A search keeps a change only if it helps a quarter of its items held back from "
         "it and loses on none of its four quarters.  \n"
      << "Search: CMA-ES over " << r.keys.size() << " parameters (the table's ranges), "
      << o.evaluations << " evaluations per search, seed " << o.seed << ", " << r.history.size()
      << " evaluations in " << F3(r.seconds) << " s"
      << (r.cancelled ? " (cancelled: the result is the base)" : "") << ".\n\n";
  if (!r.folds.empty()) {
    out << "## Cross-validation (" << r.folds.size() << " folds)\n\n"
        << "| fold | train / test items | train: base | train: tuned | test: base | "
        << (o.tune_threshold ? "test: base + threshold | " : "")
        << "test: tuned | test recall | test precision |\n"
        << (o.tune_threshold ? "|---|---|---|---|---|---|---|---|---|\n"
                             : "|---|---|---|---|---|---|---|---|\n");
    for (const FoldResult& f : r.folds) {
      out << "| " << f.fold + 1 << " | " << f.train_items << " / " << f.test_items << " | "
          << F3(f.base_train) << " | " << F3(f.tuned_train) << " | " << F3(f.base_test) << " | "
          << (o.tune_threshold ? F3(f.base_threshold_test) + " | " : "") << F3(f.tuned_test)
          << " | " << F3(f.tuned_test_metrics.Recall()) << " | "
          << F3(f.tuned_test_metrics.Precision()) << " |\n";
    }
    double thr = 0;
    for (const FoldResult& f : r.folds) thr += f.base_threshold_test;
    thr /= static_cast<double>(r.folds.size());
    out << "| mean | | | | " << F3(r.MeanBaseTest()) << " | "
        << (o.tune_threshold ? F3(thr) + " | " : "") << F3(r.MeanTunedTest()) << " | | |\n\n";
  }
  out << "## Final search on all items\n\n"
      << "Objective " << F3(r.base_all) << " (base) -> " << F3(r.tuned_all)
      << " (tuned; on the items it was tuned on, so optimistic: the held-out scores above "
         "are the honest ones).\n\n"
      << "## Parameters changed\n\n| key | base | tuned |\n|---|---|---|\n";
  int changed = 0;
  for (const ParamSpec& s : ParamTable()) {
    const double a = s.get(base), b = s.get(r.tuned);
    if (a == b) continue;
    ++changed;
    out << "| " << s.key << " | " << s.Format(a) << " | " << s.Format(b) << " |\n";
  }
  if (!changed) {
    out << "| (none) | | |\n";
    out << WhyNothingChanged(r);
  }
  return out.str();
}

cv::Mat PlotSearch(const TuneResult& r, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 200, top = 40, bottom = 50;
  const cv::Rect plot(left, top, size.width - left - right, size.height - top - bottom);
  int searches = 0, longest = 1;
  double lo = 1, hi = 0;
  for (const Evaluation& e : r.history) {
    searches = std::max(searches, e.search + 1);
    longest = std::max(longest, e.index + 1);
    lo = std::min(lo, e.objective);
    hi = std::max(hi, e.objective);
  }
  for (const FoldResult& f : r.folds) {
    lo = std::min({lo, f.base_test, f.tuned_test});
    hi = std::max({hi, f.base_test, f.tuned_test});
  }
  if (hi <= lo) hi = lo + 0.05;
  const double pad = (hi - lo) * 0.08;
  lo = std::max(0.0, lo - pad);
  hi = std::min(1.0, hi + pad);
  auto at = [&](double x, double y) {
    return cv::Point(plot.x + static_cast<int>(x / std::max(1, longest - 1) * plot.width),
                     plot.y + plot.height - static_cast<int>((y - lo) / (hi - lo) * plot.height));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar grey(200, 200, 200), ink(40, 40, 40);
  for (int i = 0; i <= 5; ++i) {
    const double y = lo + (hi - lo) * i / 5;
    cv::line(img, at(0, y), at(longest - 1, y), grey, 1);
    cv::putText(img, F3(y), at(0, y) + cv::Point(-60, 5), font, 0.45, ink, 1, cv::LINE_AA);
  }
  for (int i = 0; i <= 4; ++i) {
    const int x = (longest - 1) * i / 4;
    cv::putText(img, std::to_string(x), at(x, lo) + cv::Point(-8, 20), font, 0.45, ink, 1,
                cv::LINE_AA);
  }
  cv::rectangle(img, plot, ink, 1);
  cv::putText(img, "Search: objective (F1) per evaluation; line: best so far", {left, 25}, font,
              0.6, ink, 1, cv::LINE_AA);
  cv::putText(img, "evaluation", {plot.x + plot.width / 2 - 40, size.height - 12}, font, 0.5, ink,
              1, cv::LINE_AA);
  for (int s = 0; s < searches; ++s) {
    const cv::Scalar c = kColours[s % 10];
    double best = -1;
    cv::Point last(-1, -1);
    for (const Evaluation& e : r.history) {
      if (e.search != s) continue;
      cv::circle(img, at(e.index, e.objective), 2, c * 0.5 + cv::Scalar(127, 127, 127), -1,
                 cv::LINE_AA);
      best = std::max(best, e.objective);
      const cv::Point p = at(e.index, best);
      if (last.x >= 0) cv::line(img, last, p, c, 2, cv::LINE_AA);
      last = p;
    }
    const bool final_search = s == searches - 1 && s == static_cast<int>(r.folds.size());
    const std::string name = final_search ? "all items" : "fold " + std::to_string(s + 1);
    const cv::Point key(plot.x + plot.width + 12, plot.y + 18 + 40 * s);
    cv::line(img, key, key + cv::Point(24, 0), c, 2, cv::LINE_AA);
    cv::putText(img, name, key + cv::Point(30, 5), font, 0.45, ink, 1, cv::LINE_AA);
    if (s < static_cast<int>(r.folds.size())) {
      const FoldResult& f = r.folds[static_cast<size_t>(s)];
      // Held out: base as a hollow square, tuned as a filled one, at the right edge.
      const cv::Point pb = at(longest - 1, f.base_test) + cv::Point(-10 - 8 * s, 0);
      const cv::Point pt = at(longest - 1, f.tuned_test) + cv::Point(-10 - 8 * s, 0);
      cv::rectangle(img, pb - cv::Point(3, 3), pb + cv::Point(3, 3), c, 1);
      cv::rectangle(img, pt - cv::Point(3, 3), pt + cv::Point(3, 3), c, -1);
      cv::putText(img, "test " + F3(f.base_test) + " -> " + F3(f.tuned_test),
                  key + cv::Point(30, 22), font, 0.4, ink, 1, cv::LINE_AA);
    }
  }
  cv::putText(img, "squares at the right: held-out F1 per fold (hollow base, filled tuned)",
              {plot.x + 8, plot.y + plot.height - 10}, font, 0.42, ink, 1, cv::LINE_AA);
  return img;
}

}  // namespace lintel::tune
