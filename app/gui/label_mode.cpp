#include "app/gui/label_mode.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>
#include <filesystem>

#include "core/metrics/labelled_set.h"
#include "core/util/atomic_file.h"
#include "core/util/json_read.h"
#include "widgets/colours.h"
#include "widgets/image_view.h"

namespace lintel {
namespace {

// Distractor types of the corridor labels (video_labels.h); the first entry of the box-kind
// menu is "door".
const char* const kDistractorTypes[] = {"corridor_end",   "display_case",   "bulletin_board",
                                        "doorway_reveal", "painted_stripe", "cabinet_door",
                                        "fridge_door",    "handle",         "other"};

constexpr double kGrabPx = 6;  // screen px: how near an edge counts as grabbing it

class LabelCommand : public QUndoCommand {
 public:
  LabelCommand(LabelMode* mode, int frame, std::optional<VideoFrameLabels> before,
               std::optional<VideoFrameLabels> after, const QString& what)
      : QUndoCommand("label: " + what),
        mode_(mode),
        frame_(frame),
        before_(std::move(before)),
        after_(std::move(after)),
        generation_(mode->generation()) {}
  void redo() override { mode_->ApplyFrame(frame_, after_, generation_); }
  void undo() override { mode_->ApplyFrame(frame_, before_, generation_); }

 private:
  LabelMode* mode_;
  int frame_;
  std::optional<VideoFrameLabels> before_, after_;
  uint64_t generation_;
};

QString DoorText(const VideoDoorLabel& d) {
  QString t = "door";
  if (d.near) t += " near";
  if (!d.full) t += " partial";
  return t;
}

}  // namespace

LabelMode::LabelMode(std::vector<ImageView*> panes, QUndoStack* undo, QObject* parent)
    : QObject(parent), panes_(std::move(panes)), undo_(undo) {
  for (ImageView* p : panes_) p->installEventFilter(this);
}

void LabelMode::SetActive(bool on) {
  active_ = on;
  drag_ = Drag::kNone;
  for (ImageView* p : panes_) {
    if (on)
      p->setCursor(Qt::CrossCursor);
    else
      p->unsetCursor();
  }
  UpdatePanel();
  emit changed();
}

QString LabelMode::DefaultPath(const QString& spec) const {
  if (image_folder_) {
    // Where eval and the metrics look first: a "labels" folder beside the images one (or the
    // images' own folder when their .txt files are there already).
    const QString guess = QString::fromStdString(GuessLabelsDir(spec.toStdString()));
    if (guess != spec || !QDir(spec).entryList({"*.txt"}, QDir::Files).isEmpty()) return guess;
    return QFileInfo(spec).absoluteDir().filePath("labels");
  }
  if (spec.startsWith("sim:")) return "sim-" + spec.mid(4) + ".labels.jsonl";
  const QFileInfo info(spec);
  return info.path() + "/" + info.completeBaseName() + ".labels.jsonl";
}

void LabelMode::SetSource(const QString& spec, bool image_folder, const QString& labels) {
  ++generation_;  // edits of the old source on the undo stack no longer apply
  spec_ = spec;
  image_folder_ = image_folder;
  set_ = LabelSet();
  folder_frames_.clear();
  current_ = {};
  sel_kind_ = LabelHit::Kind::kNone;
  dirty_ = false;
  path_ = labels.isEmpty() ? DefaultPath(spec) : labels;
  if (!image_folder_ && QFileInfo(path_).isFile()) {
    QString error;
    if (!Open(path_, &error)) emit message(error);
  }
  UpdatePanel();
  emit changed();
}

bool LabelMode::Open(const QString& path, QString* error) {
  if (image_folder_) {
    if (!QFileInfo(path).isDir()) {
      *error = path + ": not a folder of YOLO label files";
      return false;
    }
    ++generation_;
    path_ = path;
    set_ = LabelSet();
    folder_frames_.clear();
    LoadFolderFrame();
  } else {
    std::string why;
    auto loaded = LabelSet::LoadJsonl(path.toStdString(), &why);
    if (!loaded) {
      *error = QString::fromStdString(why) + " (nothing was loaded)";
      return false;
    }
    ++generation_;
    path_ = path;
    set_ = std::move(*loaded);
  }
  dirty_ = false;
  current_ = set_.Get(frame_.frame);
  UpdatePanel();
  emit changed();
  return true;
}

bool LabelMode::OpenChosen(const QString& path, QString* error) {
  if (!Open(path, error)) return false;
  emit opened(path_);
  return true;
}

bool LabelMode::Save(QString* error) {
  std::string why;
  if (image_folder_) {
    std::error_code ec;
    std::filesystem::create_directories(path_.toStdString(), ec);
    for (const VideoFrameLabels& f : set_.Frames()) {
      const auto it = folder_frames_.find(f.frame);
      if (it == folder_frames_.end()) continue;  // never shown, so never edited
      const auto text = ToYoloText(f, it->second.second, &why);
      const std::string file = (std::filesystem::path(path_.toStdString()) /
                                std::filesystem::path(it->second.first).stem())
                                   .string() +
                               ".txt";
      if (!text || !WriteFileAtomically(file, *text, &why)) {
        *error = QString::fromStdString(why);
        return false;
      }
    }
  } else {
    const std::string file = path_.toStdString();
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec)) {
      if (confirm_overwrite && !confirm_overwrite(path_)) {
        *error = "Not saved: " + path_ + " was kept as it is";
        return false;
      }
      // The version replaced is kept beside it, so a save over good labels loses nothing.
      std::string previous;
      if (!ReadFileBounded(file, kMaxJsonFileBytes, &previous, &why) ||
          !WriteFileAtomically(file + ".bak", previous, &why)) {
        *error = "Not saved (the backup failed): " + QString::fromStdString(why);
        return false;
      }
    }
    if (!set_.SaveJsonl(file, &why)) {
      *error = QString::fromStdString(why);
      return false;
    }
  }
  dirty_ = false;
  UpdatePanel();
  emit saved(path_);
  return true;
}

void LabelMode::LoadFolderFrame() {
  if (!image_folder_ || frame_.frame < 0 || frame_.name.empty()) return;
  if (folder_frames_.count(frame_.frame)) return;
  folder_frames_[frame_.frame] = {frame_.name, frame_.source_size};
  const std::string file =
      (std::filesystem::path(path_.toStdString()) / std::filesystem::path(frame_.name).stem())
          .string() +
      ".txt";
  if (!std::filesystem::exists(file)) return;
  std::string why;
  const auto boxes = LoadYoloLabels(file, frame_.source_size, &why);
  if (!boxes) {
    emit message(QString::fromStdString(why));
    return;
  }
  set_.Set(FromYoloBoxes(frame_.frame, *boxes));
}

void LabelMode::SetFrame(const LabelFrame& frame) {
  const bool moved = frame.frame != frame_.frame;
  frame_ = frame;
  LoadFolderFrame();
  if (moved) {
    drag_ = Drag::kNone;
    sel_kind_ = LabelHit::Kind::kNone;
  }
  if (drag_ == Drag::kNone) current_ = set_.Get(frame_.frame);
  UpdatePanel();
  emit changed();
}

cv::Point2f LabelMode::ToSource(QPointF f) const {
  return {float(f.x() * frame_.to_source_x), float(f.y() * frame_.to_source_y)};
}

QRectF LabelMode::ToFrame(const cv::Rect2f& b) const {
  return QRectF(b.x / frame_.to_source_x, b.y / frame_.to_source_y, b.width / frame_.to_source_x,
                b.height / frame_.to_source_y);
}

void LabelMode::ReplaceCurrent(const VideoFrameLabels& after, const QString& what) {
  if (frame_.frame < 0) return;
  std::optional<VideoFrameLabels> before;
  if (set_.Has(frame_.frame)) before = set_.Get(frame_.frame);
  VideoFrameLabels a = after;
  a.frame = frame_.frame;
  for (VideoDoorLabel& d : a.doors) d.box = SnapToPixels(d.box);  // what the file will hold
  for (VideoDistractor& d : a.distractors) d.box = SnapToPixels(d.box);
  undo_->push(new LabelCommand(this, frame_.frame, before, a, what));
}

void LabelMode::ApplyFrame(int frame, const std::optional<VideoFrameLabels>& labels,
                           uint64_t generation) {
  if (generation != generation_) {
    emit message("That label edit belonged to another source or labels file; nothing changed");
    return;
  }
  if (labels)
    set_.Set(*labels);
  else
    set_.Erase(frame);
  dirty_ = true;
  if (frame == frame_.frame) {
    current_ = set_.Get(frame);
    const int count = sel_kind_ == LabelHit::Kind::kDoor ? int(current_.doors.size())
                                                         : int(current_.distractors.size());
    if (sel_index_ >= count) sel_kind_ = LabelHit::Kind::kNone;
  } else {
    emit jumpTo(frame);  // show the frame the undo changed
  }
  UpdatePanel();
  emit changed();
}

void LabelMode::DeleteSelected() {
  if (sel_kind_ == LabelHit::Kind::kNone) return;
  VideoFrameLabels after = set_.Get(frame_.frame);
  if (sel_kind_ == LabelHit::Kind::kDoor && sel_index_ < int(after.doors.size()))
    after.doors.erase(after.doors.begin() + sel_index_);
  else if (sel_kind_ == LabelHit::Kind::kDistractor && sel_index_ < int(after.distractors.size()))
    after.distractors.erase(after.distractors.begin() + sel_index_);
  else
    return;
  sel_kind_ = LabelHit::Kind::kNone;
  ReplaceCurrent(after, "delete box");
}

void LabelMode::ToggleSelected(bool VideoDoorLabel::*flag, const QString& what) {
  if (sel_kind_ != LabelHit::Kind::kDoor) return;
  VideoFrameLabels after = set_.Get(frame_.frame);
  if (sel_index_ >= int(after.doors.size())) return;
  bool& value = after.doors[size_t(sel_index_)].*flag;
  value = !value;
  ReplaceCurrent(after, what);
}

void LabelMode::ToggleSelectedVisible() { ToggleSelected(&VideoDoorLabel::full, "visible"); }
void LabelMode::ToggleSelectedNear() { ToggleSelected(&VideoDoorLabel::near, "near"); }

cv::Rect2f& LabelMode::SelectedBox(VideoFrameLabels& labels) const {
  return sel_kind_ == LabelHit::Kind::kDoor ? labels.doors[size_t(sel_index_)].box
                                            : labels.distractors[size_t(sel_index_)].box;
}

void LabelMode::CopyPrevious() {
  const auto prev = set_.Previous(frame_.frame);
  if (!prev) {
    emit message("No labelled frame before this one to copy from");
    return;
  }
  VideoFrameLabels after = set_.Get(*prev);
  ReplaceCurrent(after, "copy frame " + QString::number(*prev));
}

void LabelMode::MarkEmpty() { ReplaceCurrent(VideoFrameLabels{}, "no door here"); }

bool LabelMode::CandidateToLabel(cv::Point2f p) {
  // The smallest candidate containing the point: the one the user aimed at.
  const cv::Rect2f* best = nullptr;
  for (const cv::Rect2f& c : frame_.candidates)
    if (c.contains(p) && (!best || c.area() < best->area())) best = &c;
  if (!best) return false;
  VideoFrameLabels after = set_.Get(frame_.frame);
  after.doors.push_back(ProposeDoor(ClipToImage(*best, frame_.source_size)));
  sel_kind_ = LabelHit::Kind::kDoor;
  sel_index_ = int(after.doors.size()) - 1;
  ReplaceCurrent(after, "candidate to label");
  return true;
}

int LabelMode::sample_step() const { return step_ ? step_->value() : 15; }

int LabelMode::NextSampled() const {
  const int n = sample_step();
  return (std::max(0, frame_.frame) / n + 1) * n;
}

bool LabelMode::eventFilter(QObject* watched, QEvent* event) {
  if (!active_) return false;
  auto* pane = qobject_cast<ImageView*>(watched);
  if (!pane) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove:
    case QEvent::MouseButtonRelease:
      return HandleMouse(pane, event);
    default:
      return false;
  }
}

namespace {
// The cursor over a label: cross on empty space, move inside a box, resize on an edge or corner.
Qt::CursorShape CursorFor(const LabelHit& hit) {
  const int ed = hit.edges;
  if (ed == (LabelHit::kLeft | LabelHit::kTop) || ed == (LabelHit::kRight | LabelHit::kBottom))
    return Qt::SizeFDiagCursor;
  if (ed == (LabelHit::kRight | LabelHit::kTop) || ed == (LabelHit::kLeft | LabelHit::kBottom))
    return Qt::SizeBDiagCursor;
  if (ed == LabelHit::kLeft || ed == LabelHit::kRight) return Qt::SizeHorCursor;
  if (ed == LabelHit::kTop || ed == LabelHit::kBottom) return Qt::SizeVerCursor;
  return hit.kind == LabelHit::Kind::kNone ? Qt::CrossCursor : Qt::SizeAllCursor;
}
}  // namespace

bool LabelMode::HandleMouse(ImageView* pane, QEvent* event) {
  auto* e = static_cast<QMouseEvent*>(event);
  const cv::Point2f p = ToSource(pane->ToFrame(e->position()));
  const cv::Point2f q = ToSource(pane->ToFrame(e->position() + QPointF(kGrabPx, 0)));
  const float tolerance = std::max(1.f, std::abs(q.x - p.x));
  if (event->type() == QEvent::MouseButtonPress) {
    if (e->button() != Qt::LeftButton || frame_.frame < 0) return false;  // right or middle: pan
    pane->setFocus(Qt::MouseFocusReason);
    if (e->modifiers() & Qt::ControlModifier) {
      if (!CandidateToLabel(p)) emit message("No candidate under the mouse to turn into a label");
      return true;
    }
    const LabelHit hit = HitLabel(current_, p, tolerance);
    sel_kind_ = hit.kind;
    sel_index_ = hit.index;
    drag_start_ = p;
    if (hit.kind == LabelHit::Kind::kNone) {
      drag_ = Drag::kDraw;
      drag_box_ = BoxFromCorners(p, p, frame_.source_size);
    } else {
      drag_ = Drag::kEdit;
      drag_edges_ = hit.edges;
      drag_box_ = SelectedBox(current_);
    }
    UpdatePanel();
    emit changed();
    return true;
  }
  if (event->type() == QEvent::MouseMove) {
    if (drag_ == Drag::kNone) {
      pane->setCursor(CursorFor(HitLabel(current_, p, tolerance)));
      return false;  // the inspector still follows the mouse
    }
    current_ = set_.Get(frame_.frame);
    if (drag_ == Drag::kDraw) {
      drag_box_ = BoxFromCorners(drag_start_, p, frame_.source_size);
    } else {
      cv::Rect2f& box = SelectedBox(current_);
      drag_box_ = ClipToImage(DragBox(box, drag_edges_, p - drag_start_), frame_.source_size);
      box = drag_box_;
    }
    emit changed();
    return false;
  }
  // Release.
  if (e->button() != Qt::LeftButton || drag_ == Drag::kNone) return false;
  const Drag was = drag_;
  drag_ = Drag::kNone;
  VideoFrameLabels after = set_.Get(frame_.frame);
  if (was == Drag::kDraw) {
    const float min_side = 3 * tolerance / float(kGrabPx);  // a click, not a box
    if (drag_box_.width < min_side || drag_box_.height < min_side) {
      current_ = after;
      emit changed();
      return true;
    }
    const int kind = new_kind_ ? new_kind_->currentIndex() : 0;
    if (kind == 0) {
      after.doors.push_back(ProposeDoor(drag_box_));
      sel_kind_ = LabelHit::Kind::kDoor;
      sel_index_ = int(after.doors.size()) - 1;
    } else {
      after.distractors.push_back({drag_box_, kDistractorTypes[kind - 1]});
      sel_kind_ = LabelHit::Kind::kDistractor;
      sel_index_ = int(after.distractors.size()) - 1;
    }
    ReplaceCurrent(after, kind == 0 ? "new door" : "new distractor");
    return true;
  }
  cv::Rect2f& box = SelectedBox(after);
  if (box == drag_box_) return true;  // a click that selected
  box = drag_box_;
  ReplaceCurrent(after, drag_edges_ ? "resize box" : "move box");
  return true;
}

void LabelMode::Draw(QPainter& p, bool score) const {
  if (frame_.frame < 0 || (!active_ && !set_.Has(frame_.frame))) return;
  // The same tally as eval and the metrics panel (video_labels.h), on this frame; only the
  // Doors pane, which shows the candidates, needs it.
  VideoFrameScore tally;
  std::vector<bool> missed(current_.doors.size(), false);
  if (score) {
    tally = ScoreVideoFrame(frame_.candidates, current_, 0.3, 0.1);
    for (const int m : tally.missed) missed[size_t(m)] = true;
  }
  QFont font = p.font();
  font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.85));
  p.setFont(font);
  p.setBrush(Qt::NoBrush);
  auto box = [&](const QRectF& r, const QColor& c, Qt::PenStyle style, bool selected,
                 const QString& text) {
    QPen pen(c, selected ? 3.0 : 1.5, style);
    pen.setCosmetic(true);
    p.setPen(pen);
    p.drawRect(r);
    const QRectF tr = p.fontMetrics().boundingRect(text).adjusted(-2, -1, 2, 1);
    const QRectF at(r.left(), r.bottom() - tr.height(), tr.width(), tr.height());
    p.fillRect(at, InkColour(Ink::kShade, 150));
    p.setPen(c);
    p.drawText(at, Qt::AlignCenter, text);
  };
  // Labels are dashed, like the synthetic ground truth, but in their own colours: sky blue for
  // a door that counts (near and fully visible), grey-blue for one that does not, orange for a
  // distractor.
  for (size_t i = 0; i < current_.doors.size(); ++i) {
    const VideoDoorLabel& d = current_.doors[i];
    if (score && missed[i] && drag_ == Drag::kNone) {
      box(ToFrame(d.box), InkColour(Ink::kMissed), Qt::DashLine, true, "MISSED " + DoorText(d));
      continue;
    }
    box(ToFrame(d.box), InkColour(d.Required() ? Ink::kDoorLabel : Ink::kOptionalLabel),
        Qt::DashLine, sel_kind_ == LabelHit::Kind::kDoor && int(i) == sel_index_, DoorText(d));
  }
  if (score) {
    // TP / FP beside each candidate's top right corner (its own colour stays the laser's verdict).
    for (size_t k = 0; k < frame_.candidates.size(); ++k) {
      const QRectF r = ToFrame(frame_.candidates[k]);
      const bool tp = tally.detection_door[k] >= 0;
      const QString tag = tp ? "TP" : "FP";
      const QRectF tr = p.fontMetrics().boundingRect(tag).adjusted(-2, -1, 2, 1);
      const QRectF at(r.right() - tr.width(), r.top(), tr.width(), tr.height());
      p.fillRect(at, InkColour(tp ? Ink::kVerified : Ink::kRefused, 200));
      p.setPen(Qt::white);
      p.drawText(at, Qt::AlignCenter, tag);
    }
    // The legend, bottom left of the frame.
    const QStringList lines = {"dashed blue: door label (grey-blue: need not be found)",
                               "dashed magenta: MISSED door", "dash-dot orange: distractor",
                               "TP / FP: candidate matches a door or not"};
    const double lh = p.fontMetrics().height();
    double w = 0;
    for (const QString& l : lines) w = std::max(w, double(p.fontMetrics().horizontalAdvance(l)));
    const double bottom = frame_.source_size.height / frame_.to_source_y - 4;
    const double n = double(lines.size());
    const QRectF legend(4, bottom - lh * n - 4, w + 8, lh * n + 4);
    p.fillRect(legend, InkColour(Ink::kShade, 160));
    p.setPen(Qt::white);
    for (int i = 0; i < lines.size(); ++i)
      p.drawText(QPointF(legend.left() + 4, legend.top() + 2 + lh * (i + 0.8)), lines[i]);
  }
  for (size_t i = 0; i < current_.distractors.size(); ++i) {
    const VideoDistractor& d = current_.distractors[i];
    box(ToFrame(d.box), InkColour(Ink::kDistractor), Qt::DashDotLine,
        sel_kind_ == LabelHit::Kind::kDistractor && int(i) == sel_index_,
        QString::fromStdString(d.type));
  }
  if (drag_ == Drag::kDraw) box(ToFrame(drag_box_), Qt::white, Qt::DashLine, true, "new");
}

void LabelMode::UpdatePanel() {
  if (!panel_) return;
  const bool door = sel_kind_ == LabelHit::Kind::kDoor && sel_index_ < int(current_.doors.size());
  visible_->setEnabled(door);
  near_->setEnabled(door);
  {
    const QSignalBlocker a(visible_), b(near_);
    visible_->setChecked(door && current_.doors[size_t(sel_index_)].full);
    near_->setChecked(door && current_.doors[size_t(sel_index_)].near);
  }
  int doors = 0;
  for (const VideoFrameLabels& f : set_.Frames()) doors += int(f.doors.size());
  const QString here = set_.Has(frame_.frame) ? QString("frame %1: %2 door(s), %3 distractor(s)")
                                                    .arg(frame_.frame)
                                                    .arg(current_.doors.size())
                                                    .arg(current_.distractors.size())
                                              : QString("frame %1: not labelled").arg(frame_.frame);
  status_->setText(here + QString("\n%1 frame(s) labelled, %2 door(s)%3")
                              .arg(set_.size())
                              .arg(doors)
                              .arg(dirty_ ? ", not saved" : ""));
  file_->setText(path_.isEmpty() ? "(no labels file)" : path_);
  file_->setToolTip(path_);
}

namespace {
constexpr const char* kPanelHelp =
    "Label mode (L): drag on empty space for a new box; drag a box to move it, its edge or "
    "corner "
    "to resize; Ctrl+click a candidate to make it a label; right-drag pans. Del deletes, V "
    "toggles "
    "fully visible, N near, C copies the previous labelled frame, E marks \"no door here\"; "
    "[ and ] go to the previous / next labelled frame, . to the next sampled one.";
}  // namespace

// Open...: a YOLO folder (images) or a video labels file, chosen in a dialog.
void LabelMode::OpenDialog() {
  const QString path = image_folder_
                           ? QFileDialog::getExistingDirectory(panel_, "YOLO label folder", path_)
                           : QFileDialog::getOpenFileName(panel_, "Video labels", path_,
                                                          "Video labels (*.jsonl);;All files (*)");
  QString error;
  if (!path.isEmpty() && !OpenChosen(path, &error)) emit message(error);
}

// Save as...: the labels saved where the dialog says, which becomes their place.
void LabelMode::SaveAsDialog() {
  const QString path =
      image_folder_ ? QFileDialog::getExistingDirectory(panel_, "Save YOLO labels into", path_)
                    : QFileDialog::getSaveFileName(panel_, "Save video labels", path_,
                                                   "Video labels (*.jsonl)");
  if (path.isEmpty()) return;
  path_ = path;
  QString error;
  if (!Save(&error)) emit message(error);
}

QWidget* LabelMode::MakePanel(QWidget* parent) {
  panel_ = new QWidget(parent);
  panel_->setObjectName("label-panel");
  auto* v = new QVBoxLayout(panel_);
  auto* help = new QLabel(kPanelHelp, panel_);
  help->setWordWrap(true);
  v->addWidget(help);
  file_ = new QLabel(panel_);
  file_->setObjectName("label-file");
  file_->setWordWrap(true);
  file_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  v->addWidget(file_);
  auto* files = new QHBoxLayout();
  auto button = [&](QLayout* l, const QString& text, const QString& name, auto fn) {
    auto* b = new QPushButton(text, panel_);
    b->setObjectName(name);
    b->setFocusPolicy(Qt::NoFocus);  // keys stay with the panes and the transport
    connect(b, &QPushButton::clicked, this, fn);
    l->addWidget(b);
    return b;
  };
  button(files, "Open...", "label-open", [this] { OpenDialog(); });
  button(files, "Save", "label-save", [this] {
    QString error;
    if (!Save(&error))
      emit message(error);
    else
      emit message("Labels saved to " + path_);
  });
  button(files, "Save as...", "label-save-as", [this] { SaveAsDialog(); });
  v->addLayout(files);
  auto* form = new QFormLayout();
  new_kind_ = new QComboBox(panel_);
  new_kind_->setObjectName("label-new-kind");
  new_kind_->addItem("door");
  for (const char* t : kDistractorTypes) new_kind_->addItem(QString("distractor: ") + t);
  form->addRow("New boxes are", new_kind_);
  visible_ = new QCheckBox("fully visible (V)", panel_);
  near_ = new QCheckBox(
      QString("near (N): at least %1 px tall is proposed").arg(int(kNearMinHeightPx)), panel_);
  connect(visible_, &QCheckBox::clicked, this, [this] { ToggleSelectedVisible(); });
  connect(near_, &QCheckBox::clicked, this, [this] { ToggleSelectedNear(); });
  form->addRow("Selected door", visible_);
  form->addRow("", near_);
  v->addLayout(form);
  auto* edits = new QHBoxLayout();
  button(edits, "Delete", "label-delete", [this] { DeleteSelected(); });
  button(edits, "Copy previous", "label-copy", [this] { CopyPrevious(); });
  button(edits, "No door here", "label-empty", [this] { MarkEmpty(); });
  v->addLayout(edits);
  auto* nav = new QHBoxLayout();
  button(nav, "< Labelled", "label-prev", [this] {
    if (auto f = PreviousLabelled()) emit jumpTo(*f);
  });
  button(nav, "Labelled >", "label-next", [this] {
    if (auto f = NextLabelled()) emit jumpTo(*f);
  });
  button(nav, "Sampled >", "label-sampled", [this] { emit jumpTo(NextSampled()); });
  step_ = new QSpinBox(panel_);
  step_->setObjectName("label-step");
  step_->setRange(1, 10000);
  step_->setValue(15);
  step_->setPrefix("every ");
  step_->setSuffix(" frames");
  nav->addWidget(step_);
  v->addLayout(nav);
  status_ = new QLabel(panel_);
  status_->setObjectName("label-status");
  v->addWidget(status_);
  v->addStretch(1);
  UpdatePanel();
  return panel_;
}

}  // namespace lintel
