// What each pane draws, and the pixel inspector.
#include <QAction>
#include <QComboBox>
#include <QHash>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QStaticText>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "app/gui/label_mode.h"
#include "app/gui/main_window.h"
#include "core/detect/result_json.h"
#include "core/detect/vanishing_point.h"
#include "widgets/colours.h"
#include "widgets/image_view.h"
#include "widgets/qt_image.h"
#include "widgets/range_plot.h"
#include "widgets/view_sync.h"

namespace lintel {
namespace {

void DrawSegments(QPainter& p, const Segments& segments, double k, double width, size_t* colour) {
  // Batched by colour: one pen and one drawLines() for each of the eight, not a pen per
  // segment (a few hundred segments are drawn on every slider step).
  std::array<QVector<QLineF>, 8> by_colour;
  for (const Segment& s : segments)
    by_colour[(*colour)++ % 8].append(
        QLineF(QPointF(s.a.x * k, s.a.y * k), QPointF(s.b.x * k, s.b.y * k)));
  for (size_t c = 0; c < by_colour.size(); ++c) {
    if (by_colour[c].isEmpty()) continue;
    QPen pen(SegmentColour(c), width);
    pen.setCosmetic(true);
    p.setPen(pen);
    p.drawLines(by_colour[c]);
  }
}

// A label drawn on every repaint, laid out once: QStaticText keeps the shaped glyphs, where
// drawText() would shape the string again each time.
void DrawLabel(QPainter& p, QPointF baseline_left, const QString& text) {
  static QHash<QString, QStaticText> cache;
  if (cache.size() > 512) cache.clear();  // labels change with the frame; keep it bounded
  auto it = cache.find(text);
  if (it == cache.end()) {
    it = cache.insert(text, QStaticText(text));
    it->setTextFormat(Qt::PlainText);
  }
  // drawStaticText places the top left; drawText placed the baseline.
  p.drawStaticText(baseline_left - QPointF(0, p.fontMetrics().ascent()), *it);
}

void DrawCandidates(QPainter& p, const FrameResult& r, const std::vector<Verification>& verdicts) {
  const double k = r.working_to_frame;
  for (size_t i = 0; i < r.doors.size(); ++i) {
    const DoorCandidate& d = r.doors[i];
    const Verification* v = i < verdicts.size() ? &verdicts[i] : nullptr;
    QPainterPath path;
    const float bottom = std::max(d.left_jamb.a.y, d.right_jamb.a.y);
    path.moveTo(d.left_jamb.a.x * k, bottom * k);
    path.lineTo(d.left_jamb.b.x * k, d.left_jamb.b.y * k);
    path.lineTo(d.right_jamb.b.x * k, d.right_jamb.b.y * k);
    path.lineTo(d.right_jamb.a.x * k, bottom * k);
    path.closeSubpath();
    // Green once the laser verified it, red when it refused, yellow while camera-only.
    p.fillPath(path,
               v ? (v->verified ? InkColour(Ink::kVerified, 90) : InkColour(Ink::kRefused, 60))
                 : InkColour(Ink::kRefused, 80));
    QPen pen(InkColour(v ? (v->verified ? Ink::kVerified : Ink::kRefused) : Ink::kCandidate), 2.0);
    pen.setCosmetic(true);
    p.setPen(pen);
    for (const Segment* s : {&d.left_jamb, &d.right_jamb, &d.lintel})
      p.drawLine(QPointF(s->a.x * k, s->a.y * k), QPointF(s->b.x * k, s->b.y * k));
    QString label = QString::number(d.score, 'f', 2);
    if (v)
      label += v->verified ? QString("  verified %1 m").arg(v->width_m, 0, 'f', 2) : "  refused";
    DrawLabel(p, QPointF(d.bbox.x * k, d.bbox.y * k - 3), label);
  }
}

void DrawTruth(QPainter& p, const sim::FrameTruth& t) {
  for (const sim::ObjectTruth& o : t.objects) {
    if (!o.Seen()) continue;
    const QColor c = InkColour(o.kind == sim::ObjectKind::kTrap       ? Ink::kNeutral
                               : o.kind == sim::ObjectKind::kJunction ? Ink::kOpening
                                                                      : Ink::kDoorLabel);
    QPen pen(c, 1.0, Qt::DashLine);
    pen.setCosmetic(true);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(o.bbox.x, o.bbox.y, o.bbox.width, o.bbox.height));
    DrawLabel(p, QPointF(o.bbox.x + 2, o.bbox.y + o.bbox.height - 3),
              QString::fromStdString(o.label));
  }
}

// The stripe as extracted from the laser-on frame: a polyline through each run of found
// columns (broken where a column was not found), one path instead of an ellipse per column.
void DrawStripe(QPainter& p, const StripeProfile& st) {
  QPen pen(InkColour(Ink::kStripe), 2.0);
  pen.setCosmetic(true);
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  QPolygonF run;
  auto flush = [&] {
    if (run.size() == 1) run.append(run.front() + QPointF(1, 0));  // a lone column: a dash
    if (!run.isEmpty()) p.drawPolyline(run);
    run.clear();
  };
  for (size_t x = 0; x < st.row.size(); ++x) {
    if (st.status[x] != StripeStatus::kFound) {
      flush();
      continue;
    }
    const QPointF q(double(x) + 0.5, st.row[x] + 0.5);
    if (!run.isEmpty() && std::abs(run.back().y() - q.y()) > 2) flush();  // a step in range
    run.append(q);
  }
  flush();
}

// The Edges pane: vertical in cyan, horizontal in magenta (mode 0), or one of them in grey.
cv::Mat EdgesImage(const FrameResult& r, int mode) {
  cv::Mat edges;
  if (mode == 0) {
    cv::Mat h = r.horizontal_edges.empty() ? cv::Mat::zeros(r.vertical_edges.size(), CV_8U)
                                           : r.horizontal_edges;
    cv::merge(std::vector<cv::Mat>{cv::max(r.vertical_edges, h), r.vertical_edges, h}, edges);
  } else {
    edges = mode == 1 ? r.vertical_edges : r.horizontal_edges;
    if (edges.empty()) edges = cv::Mat::zeros(r.vertical_edges.size(), CV_8U);
  }
  return edges;
}

// The Lines pane's overlay: the lintel search region, raw and merged segments, and the
// corridor's vanishing point as the loop finds it (it follows the camera's turns).
void DrawLinesOverlay(QPainter& p, const FrameResult& fr, double k, bool raw, bool merged,
                      bool region, const std::optional<VanishingPoint>& vp) {
  if (region && fr.horizontal_rows > 0) {
    p.fillRect(QRectF(0, 0, fr.working.cols * k, fr.horizontal_rows * k),
               InkColour(Ink::kSearchRegion, 35));
  }
  size_t colour = 0;
  if (raw) {
    DrawSegments(p, fr.raw_vertical, k, 1.0, &colour);
    DrawSegments(p, fr.raw_horizontal, k, 1.0, &colour);
  }
  if (!merged) return;
  DrawSegments(p, fr.merged_vertical, k, 2.5, &colour);
  DrawSegments(p, fr.merged_horizontal, k, 2.5, &colour);
  if (vp) {
    const QPointF c(vp->point.x * k, vp->point.y * k);
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, 7, 7);
    p.drawLine(c - QPointF(12, 0), c + QPointF(12, 0));
    p.drawLine(c - QPointF(0, 12), c + QPointF(0, 12));
  }
}

}  // namespace

void MainWindow::UpdatePanes() {
  if (!requests_.shown() || requests_.shown()->read.status != FrameRead::Status::kFrame) return;
  const WorkResult& w = *requests_.shown();
  const FrameResult& r = w.result;
  const double k = r.working_to_frame;
  sync_->SetFrameSize(QSizeF(w.camera.image.cols, w.camera.image.rows));
  for (ImageView* p : panes_) p->SetSerial(w.serial);
  const bool truth = show_truth_->isChecked() && w.truth.has_value();
  auto result = requests_.shown();  // overlays keep the result alive
  LabelFrame lf;
  lf.frame = w.frame;
  lf.to_source_x = w.camera.to_source_x;
  lf.to_source_y = w.camera.to_source_y;
  lf.source_size = cv::Size(int(std::lround(w.camera.image.cols * w.camera.to_source_x)),
                            int(std::lround(w.camera.image.rows * w.camera.to_source_y)));
  lf.name = w.read.name;
  lf.candidates = DoorBoxesInSource(r, {w.camera.to_source_x, w.camera.to_source_y});
  label_mode_->SetFrame(lf);
  const LabelMode* labels = label_mode_;  // draws its current state, edits included
  // Original.
  panes_[0]->SetImage(ToQImage(w.camera.image));
  panes_[0]->SetOverlay([result, truth, labels](QPainter& p) {
    if (truth) DrawTruth(p, *result->truth);
    labels->Draw(p);
    if (result->laser) DrawStripe(p, result->laser->stripe);
  });
  panes_[1]->SetImage(ToQImage(EdgesImage(r, edges_mode_->currentIndex())), k);
  panes_[1]->SetOverlay({});
  // Lines: segments over the dimmed edges, the lintel search region as a band.
  cv::Mat dim = r.vertical_edges.clone();
  if (!r.horizontal_edges.empty()) cv::max(dim, r.horizontal_edges, dim);
  dim = dim / 3;
  panes_[2]->SetImage(ToQImage(dim), k);
  const bool raw = show_raw_->isChecked(), merged = show_merged_->isChecked(),
             region = show_region_->isChecked();
  // Found once per result, not on every repaint of the pane.
  const auto vp = merged ? FindVanishingPoint(r.merged_horizontal, r.working.size()) : std::nullopt;
  panes_[2]->SetOverlay([result, k, raw, merged, region, vp](QPainter& p) {
    DrawLinesOverlay(p, result->result, k, raw, merged, region, vp);
  });
  // Doors: candidates over the original.
  panes_[3]->SetImage(ToQImage(w.camera.image));
  const bool doors = show_doors_->isChecked();
  panes_[3]->SetOverlay([result, doors, truth, labels](QPainter& p) {
    if (truth) DrawTruth(p, *result->truth);
    if (doors) DrawCandidates(p, result->result, result->verifications);
    labels->Draw(p, doors);
  });
  int verified = 0;
  for (const Verification& v : w.verifications) verified += v.verified;
  panes_[3]->SetMessage(
      QString("%1 candidate%2").arg(r.doors.size()).arg(r.doors.size() == 1 ? "" : "s") +
      (w.laser ? QString(", %1 verified").arg(verified) : QString()));
  // Range pane.
  if (w.laser) {
    std::vector<RangeCandidate> spans;
    const auto boxes = DoorBoxesInSource(r, {});
    for (size_t i = 0; i < boxes.size() && i < w.verifications.size(); ++i)
      spans.push_back({boxes[i].x, boxes[i].x + boxes[i].width, w.verifications[i]});
    range_->SetData(w.laser, spans, w.camera.image.cols);
  } else {
    range_->SetMessage(opened_.source.startsWith("sim:")
                           ? "laser verification is off (View)"
                           : "no laser on this frame: Devices > Laser pairs (Ctrl+Shift+P) takes "
                             "laser pairs from the camera and controller");
  }
}

void MainWindow::Inspect(QPointF f) {
  if (!requests_.shown() || requests_.shown()->read.status != FrameRead::Status::kFrame) return;
  const WorkResult& w = *requests_.shown();
  const int x = int(std::floor(f.x())), y = int(std::floor(f.y()));
  const cv::Mat& img = w.camera.image;
  if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) {
    inspector_->setText(QString("x %1 y %2 (outside the frame)").arg(x).arg(y));
    return;
  }
  const cv::Vec3b bgr = img.at<cv::Vec3b>(y, x);
  const FrameResult& r = w.result;
  const int wx = int(x / r.working_to_frame), wy = int(y / r.working_to_frame);
  QString text =
      QString("x %1 y %2 | RGB %3 %4 %5").arg(x).arg(y).arg(bgr[2]).arg(bgr[1]).arg(bgr[0]);
  if (wx < r.working.cols && wy < r.working.rows) {
    text += QString(" | working (%1, %2) grey %3 | vertical edge %4")
                .arg(wx)
                .arg(wy)
                .arg(r.working.at<uchar>(wy, wx))
                .arg(r.vertical_edges.at<uchar>(wy, wx));
    if (!r.horizontal_edges.empty())
      text += QString(" | horizontal edge %1").arg(r.horizontal_edges.at<uchar>(wy, wx));
  }
  text += QString(" | zoom %1%").arg(int(std::lround(sync_->zoom() * 100)));
  inspector_->setText(text);
}

// The pane's content at frame resolution, whatever the zoom on screen.
QImage MainWindow::RenderPane(int index) const {
  return panes_[size_t(index)]->Render(sync_->frame_size());
}

}  // namespace lintel
