#include "widgets/qt_image.h"

namespace lintel {

QImage ToQImage(const cv::Mat& m) {
  if (m.empty() || m.depth() != CV_8U) return {};
  if (m.channels() == 1)
    return QImage(m.data, m.cols, m.rows, static_cast<qsizetype>(m.step), QImage::Format_Grayscale8)
        .copy();
  if (m.channels() == 3)
    return QImage(m.data, m.cols, m.rows, static_cast<qsizetype>(m.step), QImage::Format_BGR888)
        .copy();
  return {};
}

}  // namespace lintel
