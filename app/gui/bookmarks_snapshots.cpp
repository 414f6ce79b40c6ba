// Bookmarks (a regression file for `lintel --no-gui check`) and snapshots of all panes.
#include <QBuffer>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QListWidget>
#include <QPainter>
#include <nlohmann/json.hpp>

#include "app/gui/main_window.h"
#include "core/detect/result_json.h"
#include "core/util/atomic_file.h"
#include "core/util/utf8.h"

#ifndef LINTEL_VERSION
#define LINTEL_VERSION "0.0.0"
#endif

namespace lintel {

void MainWindow::AddBookmark(const QString& note, BookmarkKind kind) {
  Bookmark b;
  b.frame = transport_.frame;
  b.note = note.toStdString();
  b.kind = kind;
  if (requests_.shown() && requests_.shown()->frame == transport_.frame &&
      requests_.shown()->read.status == FrameRead::Status::kFrame)
    b.detections = DoorBoxesInSource(requests_.shown()->result, {});
  bookmarks_.push_back(b);
  bookmark_list_->addItem(QString("frame %1  %2  (%3, %4 detections)")
                              .arg(b.frame)
                              .arg(note.isEmpty() ? "(no note)" : note)
                              .arg(ToString(kind))
                              .arg(b.detections.size()));
}

bool MainWindow::ExportBookmarks(const QString& path, QString* error) {
  if (opened_.source.isEmpty()) {
    *error = "No source is open, so the bookmarks have no frames to refer to";
    return false;
  }
  BookmarkFile f;
  f.source = (opened_.source.startsWith("sim:") ? opened_.source
                                                : QFileInfo(opened_.source).absoluteFilePath())
                 .toStdString();
  f.frame_fit = options_.frame_fit;
  f.sim = options_.sim;
  f.sim.sim_link.clear();
  f.bookmarks = bookmarks_;
  std::string e;
  if (!WriteFileAtomically(path.toStdString(), BookmarksToJson(f), &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  return true;
}

bool MainWindow::SaveSnapshot(const QString& png_path, QString* error) {
  if (!requests_.shown() || requests_.shown()->read.status != FrameRead::Status::kFrame) {
    *error = "Nothing to snapshot: no frame is shown";
    return false;
  }
  const QImage first = RenderPane(0);
  QImage sheet(first.width() * 2, first.height() * 2, QImage::Format_RGB888);
  QPainter p(&sheet);
  for (int i = 0; i < 4; ++i)
    p.drawImage((i % 2) * first.width(), (i / 2) * first.height(), i ? RenderPane(i) : first);
  p.end();
  // PNG and sidecar each through the atomic writer: neither is ever partial, and an old one is
  // replaced only by a complete new one.
  QByteArray png;
  {
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (!sheet.save(&buffer, "PNG")) {
      *error = png_path + ": cannot encode the image";
      return false;
    }
  }
  nlohmann::json side = {
      {"program", "lintel"},
      {"version", LINTEL_VERSION},
      {"time", QDateTime::currentDateTime().toString(Qt::ISODate).toStdString()},
      {"source", opened_.source.toStdString()},
      {"frame", requests_.shown()->frame},
      {"frame_fit", ToString(options_.frame_fit)},
      {"panes", {"Original", "Edges", "Lines", "Doors"}},
      {"config", nlohmann::json::parse(ConfigToJson(doc_.config))},
      {"result", FrameResultJson(requests_.shown()->result, opened_.source.toStdString(),
                                 requests_.shown()->frame, "", {})}};
  std::string e;
  const QString json_path =
      QFileInfo(png_path).path() + "/" + QFileInfo(png_path).completeBaseName() + ".json";
  if (!WriteFileAtomically(json_path.toStdString(), JsonText(side, 2) + "\n", &e) ||
      !WriteFileAtomically(png_path.toStdString(), {png.constData(), size_t(png.size())}, &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  return true;
}

}  // namespace lintel
