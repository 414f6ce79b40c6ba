// The bench's labelling mode: draw, move, resize and delete door and distractor boxes on the
// frame shown, in the Original and Doors panes; Ctrl+click a candidate to make it a label;
// copy the previous labelled frame; jump to the next labelled or sampled frame; every edit is
// one step on the bench's undo stack. Saved atomically as a video labels file (JSON lines,
// video_labels.h) or, for an image folder, as YOLO files beside the images. The boxes live in
// a Qt-free LabelSet (core/eval/label_edit.h) in source pixels.
#pragma once

#include <QObject>
#include <QPointF>
#include <QString>
#include <functional>
#include <map>
#include <optional>

#include "core/eval/label_edit.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QPainter;
class QPushButton;
class QSpinBox;
class QUndoStack;
class QWidget;

namespace lintel {

class ImageView;

// What the bench shows now, for the mode: the frame's number, its scale to the source image,
// the source image's size, its file name (folders) and the candidates in source pixels.
struct LabelFrame {
  int frame = -1;
  double to_source_x = 1, to_source_y = 1;
  cv::Size source_size;
  std::string name;
  std::vector<cv::Rect2f> candidates;
};

class LabelMode : public QObject {
  Q_OBJECT
 public:
  // Edits are pushed to `undo`; `panes` get the mouse while the mode is on.
  LabelMode(std::vector<ImageView*> panes, QUndoStack* undo, QObject* parent = nullptr);
  QWidget* MakePanel(QWidget* parent);  // the Labels dock's contents

  bool active() const { return active_; }
  void SetActive(bool on);

  // A new source: `spec` is a video, recording, sim:SCENE or an image folder. Labels are
  // loaded from `labels` when given (a .jsonl file, or a YOLO folder for images), else from
  // the default place beside the source when there is something there.
  void SetSource(const QString& spec, bool image_folder, const QString& labels = {});
  void SetFrame(const LabelFrame& frame);
  // Draws the current frame's labels in camera-frame coordinates (the panes' painter). With
  // `score`, as the Doors pane does: each candidate tagged TP (it matches a door label) or FP,
  // each near, fully visible door no candidate matched drawn thick as MISSED, and a legend.
  void Draw(QPainter& p, bool score = false) const;

  // Where Save writes: the labels file, or the YOLO folder for images.
  QString path() const { return path_; }
  void SetPath(const QString& path) { path_ = path; }
  bool Open(const QString& path, QString* error);
  // Open as the panel's Open... does: the file the user chose, announced with opened() so the
  // metrics panel scores the labels being edited (as it does after Save).
  bool OpenChosen(const QString& path, QString* error);
  // Saves; an existing labels file is first kept as FILE.bak (the version replaced). When
  // `confirm_overwrite` says no (it is asked before replacing a file), nothing is written and
  // *error says so.
  bool Save(QString* error);
  // Asked with the file's path before an existing labels file is replaced (the bench asks the
  // user when it is the metrics panel's reference labels). Unset: yes.
  std::function<bool(const QString& path)> confirm_overwrite;
  bool dirty() const { return dirty_; }

  const LabelSet& labels() const { return set_; }
  const VideoFrameLabels& current() const { return current_; }
  int selected_door() const { return sel_kind_ == LabelHit::Kind::kDoor ? sel_index_ : -1; }

  // The edits, as the mouse and keys make them (each one undo step).
  void ReplaceCurrent(const VideoFrameLabels& after, const QString& what);
  void DeleteSelected();
  void ToggleSelectedVisible();
  void ToggleSelectedNear();
  void CopyPrevious();  // the previous labelled frame's boxes onto this frame
  void MarkEmpty();     // this frame is labelled and has no door
  // The candidate under `source_point` (source px) becomes a door label; false if none.
  bool CandidateToLabel(cv::Point2f source_point);

  // Frames to jump to: the next / previous labelled one, the next multiple of the sample step.
  std::optional<int> NextLabelled() const { return set_.Next(frame_.frame); }
  std::optional<int> PreviousLabelled() const { return set_.Previous(frame_.frame); }
  int NextSampled() const;
  int sample_step() const;

  // Applied by the undo commands; not an edit of its own.
  void ApplyFrame(int frame, const std::optional<VideoFrameLabels>& labels, uint64_t generation);
  uint64_t generation() const { return generation_; }

 signals:
  void changed();  // redraw
  void jumpTo(int frame);
  void saved(const QString& path);
  void opened(const QString& path);  // by the user (OpenChosen), not by a source change
  void message(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void OpenDialog();
  void SaveAsDialog();
  bool HandleMouse(ImageView* pane, QEvent* event);
  void ToggleSelected(bool VideoDoorLabel::*flag, const QString& what);
  cv::Rect2f& SelectedBox(VideoFrameLabels& labels) const;  // the selected door's or distractor's
  cv::Point2f ToSource(QPointF frame_point) const;
  QRectF ToFrame(const cv::Rect2f& source_box) const;
  void LoadFolderFrame();  // YOLO labels of the shown image, once
  void UpdatePanel();
  QString DefaultPath(const QString& spec) const;

  std::vector<ImageView*> panes_;
  QUndoStack* undo_;
  bool active_ = false;
  bool image_folder_ = false;
  QString spec_, path_;
  LabelSet set_;
  std::map<int, std::pair<std::string, cv::Size>> folder_frames_;  // frame -> image name, size
  LabelFrame frame_;
  VideoFrameLabels current_;  // set_.Get(frame_), or the box being dragged
  bool dirty_ = false;
  uint64_t generation_ = 1;

  // The mouse: a box being drawn, or a box being moved or resized.
  enum class Drag { kNone, kDraw, kEdit } drag_ = Drag::kNone;
  cv::Point2f drag_start_;
  cv::Rect2f drag_box_;
  int drag_edges_ = 0;
  LabelHit::Kind sel_kind_ = LabelHit::Kind::kNone;
  int sel_index_ = -1;

  QWidget* panel_ = nullptr;
  QComboBox* new_kind_ = nullptr;
  QCheckBox* visible_ = nullptr;
  QCheckBox* near_ = nullptr;
  QSpinBox* step_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* file_ = nullptr;
};

}  // namespace lintel
