// What a tuning run tells its user: a short Markdown report and a plot of the search.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "core/tune/tuner.h"

namespace lintel::tune {

// Objective per fold (base, base with a tuned threshold, tuned; training and held out), the
// parameters that changed and how the search was run.
std::string ReportMarkdown(const TuneResult& result, const DetectorParams& base,
                           const std::string& set_description, const TuneOptions& options);

// Objective of every evaluation (dots) and the best so far (line), one colour per search,
// with each fold's held-out scores marked at its end. 8-bit BGR.
cv::Mat PlotSearch(const TuneResult& result, cv::Size size = {960, 540});

}  // namespace lintel::tune
