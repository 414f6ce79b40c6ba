#include "app/gui/glove_editor.h"

#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "app/gui/port_picker.h"
#include "core/devices/glove_patterns.h"
#include "widgets/colours.h"
#include "widgets/glove_grid.h"

namespace lintel {

namespace {

constexpr char kBuiltinPrefix[] = "built-in: ";

// A frame as a small icon for the timeline.
QIcon FrameIcon(const protocol::GloveFrame& f) {
  QPixmap pm(36, 36);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  for (int t = 0; t < protocol::kTactors; ++t) {
    const int v = f.intensity[size_t(t)];
    p.setBrush(v ? InkColour(Ink::kTactor, 80 + v * 175 / 255) : InkColour(Ink::kNeutral));
    p.setPen(Qt::NoPen);
    p.drawEllipse(QRectF(2 + (t % 3) * 11.3, 2 + (t / 3) * 11.3, 9.5, 9.5));
  }
  return QIcon(pm);
}

}  // namespace

GloveEditor::GloveEditor(DeviceHub* hub, QWidget* parent)
    : QWidget(parent), hub_(hub), builtin_(devices::BuiltinPatterns()) {
  auto* top = new QVBoxLayout(this);
  auto* link = new QGroupBox("Tactile glove");
  auto* ll = new QVBoxLayout(link);
  picker_ = new PortPicker(hub, false);
  ll->addWidget(picker_);
  top->addWidget(link);

  auto* body = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  list_ = new QListWidget;
  list_->setObjectName("glove-patterns");
  left->addWidget(new QLabel("Patterns"));
  left->addWidget(list_, 1);
  auto* list_buttons = new QHBoxLayout;
  auto* dup = new QPushButton("Duplicate");
  dup->setToolTip("Copy the selected pattern into your own patterns, to edit it");
  auto* del = new QPushButton("Delete");
  list_buttons->addWidget(dup);
  list_buttons->addWidget(del);
  left->addLayout(list_buttons);
  body->addLayout(left, 2);

  body->addWidget(BuildFrameEditor(), 3);
  edit_widgets_.push_back(del);
  body->addWidget(BuildPreview(), 2);
  top->addLayout(body, 1);
  timeline_ = new QListWidget;
  timeline_->setObjectName("glove-timeline");
  timeline_->setFlow(QListView::LeftToRight);
  timeline_->setViewMode(QListView::IconMode);
  timeline_->setIconSize({36, 36});
  timeline_->setFixedHeight(82);
  timeline_->setMovement(QListView::Static);
  top->addWidget(new QLabel("Timeline"));
  top->addWidget(timeline_);
  info_ = new QLabel;
  top->addWidget(info_);

  preview_timer_ = new QTimer(this);
  preview_timer_->setSingleShot(true);
  connect(preview_timer_, &QTimer::timeout, this, &GloveEditor::PreviewStep);
  connect(list_, &QListWidget::currentTextChanged, this, [this](const QString& name) {
    if (!name.isEmpty())
      Select(name.startsWith(kBuiltinPrefix) ? name.mid(int(sizeof(kBuiltinPrefix)) - 1) : name);
  });
  connect(timeline_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row != frame_) SetFrame(row);
  });
  connect(dup, &QPushButton::clicked, this, &GloveEditor::Duplicate);
  connect(del, &QPushButton::clicked, this, [this] {
    if (!editable()) return;
    user_.erase(selected_name().toStdString());
    emit patternsChanged(user_);
    RebuildList();
    Select(QString::fromStdString(builtin_.front().name));
  });
  connect(hub_, &DeviceHub::ticked, this, [this] {
    const auto ack = hub_->glove().last_ack_frames();
    const auto err = hub_->glove().last_ack_error();
    if (err)
      send_status_->setText(QString("The glove refused the pattern (error %1)").arg(*err));
    else if (ack && !send_status_->text().startsWith("Sent; the glove accepted"))
      send_status_->setText(QString("Sent; the glove accepted %1 frames").arg(*ack));
  });
  RebuildList();
  Select(QString::fromStdString(builtin_.front().name));
}

// The selected frame: its tactors, duration and repeats, Add and Remove.
QGroupBox* GloveEditor::BuildFrameEditor() {
  auto* edit = new QGroupBox("Frame");
  auto* eg = new QGridLayout(edit);
  grid_ = new GloveGrid;
  grid_->setObjectName("glove-edit-grid");
  grid_->SetEditable(true);
  eg->addWidget(grid_, 0, 0, 1, 4);
  duration_ = new QSpinBox;
  duration_->setObjectName("glove-duration");
  duration_->setRange(1, protocol::kMaxFrameMs);
  duration_->setSuffix(" ms");
  repeats_ = new QSpinBox;
  repeats_->setObjectName("glove-repeats");
  repeats_->setRange(1, 255);
  repeats_->setSuffix(" x");
  eg->addWidget(new QLabel("Duration"), 1, 0);
  eg->addWidget(duration_, 1, 1);
  eg->addWidget(new QLabel("Repeats"), 1, 2);
  eg->addWidget(repeats_, 1, 3);
  auto* add = new QPushButton("Add frame");
  auto* remove = new QPushButton("Remove frame");
  eg->addWidget(add, 2, 0, 1, 2);
  eg->addWidget(remove, 2, 2, 1, 2);
  auto* hint = new QLabel(
      "Click a tactor to select it, click again for full/off; "
      "wheel, +/- or 0-9 set its intensity.");
  hint->setWordWrap(true);
  eg->addWidget(hint, 3, 0, 1, 4);
  edit_widgets_ = {grid_, duration_, repeats_, add, remove};

  connect(grid_, &GloveGrid::edited, this, &GloveEditor::SetTactor);
  connect(duration_, &QSpinBox::valueChanged, this, &GloveEditor::SetDuration);
  connect(repeats_, &QSpinBox::valueChanged, this, &GloveEditor::SetRepeats);
  connect(add, &QPushButton::clicked, this, &GloveEditor::AddFrame);
  connect(remove, &QPushButton::clicked, this, &GloveEditor::RemoveFrame);
  return edit;
}

// The pattern played in preview, sent to the glove, or the glove stopped.
QGroupBox* GloveEditor::BuildPreview() {
  auto* right = new QGroupBox("Preview and send");
  auto* rg = new QVBoxLayout(right);
  preview_ = new GloveGrid;
  preview_->setObjectName("glove-preview");
  rg->addWidget(preview_, 1);
  play_ = new QPushButton("Preview");
  play_->setCheckable(true);
  auto* send = new QPushButton("Send to glove");
  send->setObjectName("glove-send");
  auto* stop = new QPushButton("Stop glove");
  rg->addWidget(play_);
  rg->addWidget(send);
  rg->addWidget(stop);
  send_status_ = new QLabel;
  send_status_->setWordWrap(true);
  rg->addWidget(send_status_);

  connect(play_, &QPushButton::toggled, this,
          [this](bool on) { on ? StartPreview() : StopPreview(); });
  connect(send, &QPushButton::clicked, this, [this] {
    QString error;
    if (!Send(&error)) send_status_->setText(error);
  });
  connect(stop, &QPushButton::clicked, this, [this] { hub_->glove().Stop(hub_->now_s()); });
  return right;
}

void GloveEditor::SetUserPatterns(const devices::GlovePatterns& patterns) {
  user_ = patterns;
  const QString keep = selected_name();
  RebuildList();
  if (!Select(keep)) Select(QString::fromStdString(builtin_.front().name));
}

void GloveEditor::RebuildList() {
  const QSignalBlocker b(list_);
  list_->clear();
  for (const auto& [name, p] : user_) list_->addItem(QString::fromStdString(name));
  for (const auto& n : builtin_) {
    auto* item = new QListWidgetItem(kBuiltinPrefix + QString::fromStdString(n.name));
    // Read-only, not disabled: normal text, italic, and the tooltip says how to edit it.
    item->setToolTip(QString::fromStdString(n.description) +
                     "\n(built-in, read-only: Duplicate it to edit)");
    QFont f = item->font();
    f.setItalic(true);
    item->setFont(f);
    list_->addItem(item);
  }
}

QString GloveEditor::selected_name() const {
  const auto* item = list_->currentItem();
  if (!item) return {};
  const QString t = item->text();
  return t.startsWith(kBuiltinPrefix) ? t.mid(int(sizeof(kBuiltinPrefix)) - 1) : t;
}

bool GloveEditor::editable() const { return user_.count(selected_name().toStdString()) > 0; }

bool GloveEditor::Select(const QString& name) {
  const std::string n = name.toStdString();
  QString label;
  if (auto it = user_.find(n); it != user_.end()) {
    pattern_ = it->second;
    label = name;
  } else {
    auto b =
        std::find_if(builtin_.begin(), builtin_.end(), [&](const auto& x) { return x.name == n; });
    if (b == builtin_.end()) return false;
    pattern_ = b->pattern;
    label = kBuiltinPrefix + name;
  }
  const auto found = list_->findItems(label, Qt::MatchExactly);
  if (!found.isEmpty() && list_->currentItem() != found.front()) {
    const QSignalBlocker b(list_);
    list_->setCurrentItem(found.front());
  }
  frame_ = 0;
  StopPreview();
  ShowPattern();
  return true;
}

void GloveEditor::ShowPattern() {
  const bool can_edit = editable();
  for (QWidget* w : edit_widgets_) w->setEnabled(can_edit);
  grid_->SetEditable(can_edit);
  {
    const QSignalBlocker b(timeline_);
    timeline_->clear();
    for (size_t i = 0; i < pattern_.frames.size(); ++i) {
      auto* item = new QListWidgetItem(FrameIcon(pattern_.frames[i]),
                                       QString("%1 ms").arg(pattern_.frames[i].duration_ms));
      timeline_->addItem(item);
    }
    timeline_->setCurrentRow(frame_);
  }
  if (!pattern_.frames.empty()) {
    const auto& f = pattern_.frames[size_t(frame_)];
    grid_->SetIntensities(f.intensity);
    const QSignalBlocker b1(duration_), b2(repeats_);
    duration_->setValue(f.duration_ms);
    repeats_->setValue(pattern_.repeats);
  }
  if (!previewing())
    preview_->SetIntensities(pattern_.frames.empty() ? std::array<uint8_t, 9>{}
                                                     : pattern_.frames[0].intensity);
  const auto problem = protocol::PatternProblem(pattern_);
  info_->setText(
      QString("%1 frames, %2 repeats, %3 ms in all%4%5")
          .arg(pattern_.frames.size())
          .arg(pattern_.repeats)
          .arg(pattern_.TotalMs())
          .arg(can_edit ? "" : "   (built-in: Duplicate it to edit)")
          .arg(problem ? "   cannot be sent: " + QString::fromStdString(*problem) : QString()));
}

void GloveEditor::Store() {
  const std::string name = selected_name().toStdString();
  if (!user_.count(name)) return;
  user_[name] = pattern_;
  emit patternsChanged(user_);
}

QString GloveEditor::Duplicate() {
  QString base = selected_name();
  if (base.isEmpty()) base = "pattern";
  QString name = base + " (mine)";
  for (int i = 2; user_.count(name.toStdString()); ++i)
    name = QString("%1 (mine %2)").arg(base).arg(i);
  user_[name.toStdString()] = pattern_;
  emit patternsChanged(user_);
  RebuildList();
  Select(name);
  return name;
}

void GloveEditor::SetFrame(int index) {
  if (pattern_.frames.empty()) return;
  frame_ = std::clamp(index, 0, int(pattern_.frames.size()) - 1);
  ShowPattern();
}

void GloveEditor::SetTactor(int tactor, int intensity) {
  if (!editable() || pattern_.frames.empty()) return;
  pattern_.frames[size_t(frame_)].intensity[size_t(tactor)] =
      uint8_t(std::clamp(intensity, 0, 255));
  Store();
  ShowPattern();
}

void GloveEditor::AddFrame() {
  if (!editable() || int(pattern_.frames.size()) >= protocol::kMaxGloveFrames) return;
  protocol::GloveFrame f =
      pattern_.frames.empty() ? protocol::GloveFrame{} : pattern_.frames[size_t(frame_)];
  pattern_.frames.insert(pattern_.frames.begin() + frame_ + (pattern_.frames.empty() ? 0 : 1), f);
  frame_ = std::min(frame_ + 1, int(pattern_.frames.size()) - 1);
  Store();
  ShowPattern();
}

void GloveEditor::RemoveFrame() {
  if (!editable() || pattern_.frames.size() <= 1) return;
  pattern_.frames.erase(pattern_.frames.begin() + frame_);
  frame_ = std::min(frame_, int(pattern_.frames.size()) - 1);
  Store();
  ShowPattern();
}

void GloveEditor::SetDuration(int ms) {
  if (!editable() || pattern_.frames.empty()) return;
  pattern_.frames[size_t(frame_)].duration_ms = std::clamp(ms, 1, protocol::kMaxFrameMs);
  Store();
  ShowPattern();
}

void GloveEditor::SetRepeats(int repeats) {
  if (!editable()) return;
  pattern_.repeats = std::clamp(repeats, 1, 255);
  Store();
  ShowPattern();
}

bool GloveEditor::Send(QString* error) {
  std::string e;
  if (!hub_->glove().Play(pattern_, hub_->now_s(), &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  send_status_->setText(QString("Sent '%1' (%2 packets); waiting for the glove's answer")
                            .arg(selected_name())
                            .arg(protocol::EncodePattern(pattern_).size()));
  return true;
}

void GloveEditor::StartPreview() {
  if (pattern_.frames.empty()) return;
  preview_frame_ = 0;
  preview_repeat_ = 0;
  preview_->SetIntensities(pattern_.frames[0].intensity);
  preview_timer_->start(pattern_.frames[0].duration_ms);
  if (!play_->isChecked()) {
    const QSignalBlocker b(play_);
    play_->setChecked(true);
  }
}

void GloveEditor::StopPreview() {
  preview_timer_->stop();
  const QSignalBlocker b(play_);
  play_->setChecked(false);
}

bool GloveEditor::previewing() const { return preview_timer_->isActive(); }

std::array<uint8_t, protocol::kTactors> GloveEditor::preview_intensities() const {
  return preview_->intensities();
}

void GloveEditor::PreviewStep() {
  // As the glove plays it: every frame for its duration, the whole pattern `repeats` times.
  if (++preview_frame_ >= int(pattern_.frames.size())) {
    preview_frame_ = 0;
    if (++preview_repeat_ >= pattern_.repeats) {
      preview_->SetIntensities({});
      StopPreview();
      return;
    }
  }
  const auto& f = pattern_.frames[size_t(preview_frame_)];
  preview_->SetIntensities(f.intensity);
  preview_timer_->start(f.duration_ms);
}

}  // namespace lintel
