// cv::Mat -> QImage (deep copies, so the QImage owns its pixels).
#pragma once

#include <QImage>
#include <opencv2/core.hpp>

namespace lintel {

// 8-bit BGR -> RGB888, 8-bit grey -> Grayscale8; anything else gives a null image.
QImage ToQImage(const cv::Mat& mat);

}  // namespace lintel
