#include "app/gui/run_window.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QSaveFile>
#include <QSlider>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/gui/screen_fit.h"
#include "core/config/config.h"
#include "core/devices/glove_patterns.h"
#include "core/params/param_table.h"
#include "core/sim/scene_json.h"
#include "core/util/json_read.h"
#include "widgets/colours.h"
#include "widgets/glove_grid.h"
#include "widgets/qt_image.h"
#include "widgets/range_plot.h"

namespace lintel {
namespace {

// One decision of the loop as a line of the Decisions list: time, kind and what it says.
QString DecisionText(const loop::LoopEvent& e, double t0) {
  QString text = QString("%1 s  %2  ").arg(e.time_s - t0, 0, 'f', 2).arg(e.Kind());
  if (const auto* v = e.As<loop::VerifyEvent>())
    text += QString(v->verified ? "VERIFIED " : "refused ") + QString::fromStdString(v->reason);
  else if (const auto* a = e.As<loop::AnnounceEvent>())
    text += QString::fromStdString(a->text);
  else if (const auto* st = e.As<loop::StateEvent>())
    text += QString("%1 -> %2: %3")
                .arg(loop::StateName(st->from), loop::StateName(st->to),
                     QString::fromStdString(st->text)) +
            (st->centre_pan ? QString(", centring: pan to %1 deg").arg(*st->centre_pan - 180)
                            : QString());
  else if (const auto* m = e.As<loop::AimedEvent>())
    text += QString("camera turned %1 deg in %2 ms: this frame is the laser-off frame")
                .arg(m->pan - 180)
                .arg(m->ms, 0, 'f', 0);
  else if (const auto* f = e.As<loop::FaultEvent>())
    text += QString::fromStdString(f->what);
  else if (const auto* k = e.As<loop::SkipEvent>())
    text += QString(loop::SkipWhyText(k->why)) +
            (k->duty ? QString(" (duty %1%; a pair may need up to loop.verify_timeout_ms "
                               "of the window)")
                           .arg(100 * *k->duty, 0, 'f', 0)
                     : QString());
  return text;
}

}  // namespace

RunWindow::RunWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
  setWindowTitle("Lintel run mode");
  setObjectName("run-window");
  auto* top = new QVBoxLayout(this);
  BuildBar(top);
  summary_ = new QLabel;
  summary_->setObjectName("run-summary");
  summary_->setWordWrap(true);
  summary_->hide();
  top->addWidget(summary_);

  auto* split = new QSplitter;
  split->addWidget(BuildFramePane());
  QWidget* right = BuildDecisionsPane();
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  right->setMinimumWidth(280);  // the decisions stay readable beside the image
  top->addWidget(split, 1);
  FitToScreen(this, {1280, 800});

  poll_ = new QTimer(this);
  poll_->setInterval(100);
  connect(poll_, &QTimer::timeout, this, &RunWindow::Poll);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (v != shown_) ShowStep(v);
  });
}

// Scene, Run, Open and Save recording, Follow, and the loop's state.
void RunWindow::BuildBar(QVBoxLayout* top) {
  auto* bar = new QHBoxLayout;
  scene_ = new QComboBox;
  for (const auto& n : sim::BuiltinSceneNames()) scene_->addItem(QString::fromStdString(n));
  run_ = new QPushButton("Run");
  run_->setObjectName("run-live");
  run_->setToolTip(
      "Runs `lintel --no-gui loop` on the scene with the simulated devices and follows it");
  auto* open = new QPushButton("Open recording...");
  save_ = new QPushButton("Save recording as...");
  save_->setToolTip(
      "Keep the last run's recording (it is temporary, removed when the window closes)");
  save_->setEnabled(false);
  follow_ = new QCheckBox("Follow");
  follow_->setChecked(true);
  bar->addWidget(new QLabel("Scene"));
  bar->addWidget(scene_);
  bar->addWidget(run_);
  bar->addWidget(open);
  bar->addWidget(save_);
  bar->addWidget(follow_);
  bar->addStretch();
  state_ = new QLabel;
  state_->setObjectName("run-state");
  state_->setStyleSheet("font-size: 16pt; font-weight: bold");
  {  // room for the longest state name in the style sheet's font, whatever is shown first
    QFont f = state_->font();
    f.setPointSize(16);
    f.setBold(true);
    state_->setMinimumWidth(QFontMetrics(f).horizontalAdvance("VERIFY") + 24);
    state_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bar->addWidget(state_);
  top->addLayout(bar);
  connect(run_, &QPushButton::clicked, this, [this] {
    if (live()) {
      StopLive();
      return;
    }
    QString error;
    if (!StartLive(scene_->currentText(), 0, &error)) announce_->setText(error);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, "Save the recording", "run.rec",
                                                   "Lintel recordings (*.rec)");
    QString error;
    if (!p.isEmpty() && !SaveRecording(p, &error)) announce_->setText(error);
  });
  connect(open, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, "Open a recording", {},
                                                   "Lintel recordings (*.rec);;All files (*)");
    QString error;
    if (!p.isEmpty() && !OpenRecording(p, &error)) announce_->setText(error);
  });
}

// The frame with the tracks, the legend, the frame slider and the range plot.
QWidget* RunWindow::BuildFramePane() {
  auto* left = new QWidget;
  auto* lv = new QVBoxLayout(left);
  lv->setContentsMargins(0, 0, 0, 0);
  image_ = new QLabel;
  image_->setMinimumSize(320, 240);
  image_->setAlignment(Qt::AlignCenter);
  lv->addWidget(image_, 1);
  auto swatch = [](Ink ink) {
    return "<span style='color:" + InkColour(ink).name() + "'>&#9632;</span>";
  };
  auto* legend = new QLabel(swatch(Ink::kVerified) + " verified &nbsp; " + swatch(Ink::kRefused) +
                            " refused &nbsp; " + swatch(Ink::kCandidate) +
                            " not verified yet &nbsp; dashed: not seen this frame &nbsp; "
                            "dotted: the box just measured &nbsp; #track, frames tracked, "
                            "confidence");
  legend->setObjectName("run-legend");
  legend->setWordWrap(true);
  lv->addWidget(legend);
  auto* step = new QHBoxLayout;
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("run-frame");
  frame_label_ = new QLabel;
  frame_label_->setMinimumWidth(
      frame_label_->fontMetrics().horizontalAdvance("frame 00000, 0000.00 s, pan +000 deg") + 8);
  step->addWidget(slider_, 1);
  step->addWidget(frame_label_);
  lv->addLayout(step);
  range_ = new RangePlot;
  range_->setMinimumHeight(160);
  lv->addWidget(range_);

  return left;
}

// The glove and the announcement, the decisions and the packets.
QWidget* RunWindow::BuildDecisionsPane() {
  auto* right = new QWidget;
  auto* rv = new QVBoxLayout(right);
  rv->setContentsMargins(0, 0, 0, 0);
  auto* glove_row = new QHBoxLayout;
  glove_ = new GloveGrid;
  glove_->setFixedSize(110, 110);
  announce_ = new QLabel("No doorway announced yet");
  announce_->setWordWrap(true);
  glove_row->addWidget(glove_);
  glove_row->addWidget(announce_, 1);
  rv->addLayout(glove_row);
  rv->addWidget(new QLabel("Decisions (up to this frame)"));
  decisions_ = new QListWidget;
  decisions_->setObjectName("run-decisions");
  // Whole lines, wrapped: a decision cut at the right edge says nothing.
  decisions_->setWordWrap(true);
  decisions_->setTextElideMode(Qt::ElideNone);
  decisions_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  rv->addWidget(decisions_, 2);
  rv->addWidget(new QLabel("Packets since the previous frame"));
  packets_ = new QListWidget;
  packets_->setObjectName("run-packets");
  QFont mono("monospace");
  mono.setStyleHint(QFont::Monospace);
  packets_->setFont(mono);
  rv->addWidget(packets_, 1);
  return right;
}

RunWindow::~RunWindow() {
  StopLive();
  if (child_) child_->waitForFinished(3000);
  reader_.reset();
  if (!temp_dir_.isEmpty()) QDir(temp_dir_).removeRecursively();  // kept only if saved as
}

QString RunWindow::summary_text() const { return summary_->text(); }

bool RunWindow::SaveRecording(const QString& path, QString* error) {
  if (recording_path_.isEmpty() || !QFile::exists(recording_path_)) {
    *error = "no finished recording to save (run first)";
    return false;
  }
  // QSaveFile writes a temporary of its own beside `path` and renames it over `path` only when
  // every byte is written: a reader sees the old file or the new one, never a part.
  QFile in(recording_path_);
  QSaveFile out(path);
  if (!in.open(QIODevice::ReadOnly) || !out.open(QIODevice::WriteOnly)) {
    *error = "cannot write " + path + ": " + out.errorString();
    return false;
  }
  while (!in.atEnd()) {
    const QByteArray chunk = in.read(1 << 20);
    if (chunk.isEmpty() || out.write(chunk) != chunk.size()) {
      out.cancelWriting();
      *error = "cannot write " + path + ": " + out.errorString();
      return false;
    }
  }
  if (!out.commit()) {
    *error = "cannot write " + path + ": " + out.errorString();
    return false;
  }
  announce_->setText("Recording saved to " + path);
  saved_to_ = path;
  if (!summary_->isHidden()) ShowSummary();  // it no longer says the recording is temporary
  return true;
}

bool RunWindow::StartLive(const QString& scene, double seconds, QString* error) {
  StopLive();
  if (scene_->findText(scene) >= 0)
    scene_->setCurrentText(scene);  // the scene running is the one shown
  const QString dir = QDir::temp().filePath(QString("lintel-run-%1-%2")
                                                .arg(QCoreApplication::applicationPid())
                                                .arg(quintptr(this), 0, 16));
  QDir().mkpath(dir);
  temp_dir_ = dir;
  recording_path_ = dir + "/live.rec";
  log_path_ = dir + "/live.jsonl";
  summary_path_ = dir + "/summary.json";
  QFile::remove(summary_path_);
  summary_->hide();
  save_->setEnabled(false);
  QFile::remove(recording_path_);
  const QStringList args = LiveArguments(scene, seconds);
  child_ = std::make_unique<QProcess>();
  child_->setProcessChannelMode(QProcess::ForwardedErrorChannel);
  connect(child_.get(), &QProcess::finished, this, [this](int code) {
    exit_code_ = code;
    run_->setText("Run");
    Poll();
    ShowSummary();
    save_->setEnabled(QFile::exists(recording_path_));
    emit liveFinished(code);
  });
  child_->start(runner_.isEmpty() ? QCoreApplication::applicationFilePath() : runner_, args);
  if (!child_->waitForStarted(5000)) {
    *error = "cannot start the runner: " + child_->errorString();
    return false;
  }
  exit_code_ = -1;
  stopped_ = false;
  saved_to_.clear();
  reader_.reset();
  machine_.reset();
  steps_.clear();
  shown_ = -1;
  run_->setText("Stop");
  poll_->start();
  return true;
}

void RunWindow::ShowSummary() {
  QFile f(summary_path_);
  if (!f.open(QIODevice::ReadOnly)) {
    summary_->setText(QString("The run ended (exit %1) without a summary").arg(exit_code_));
    summary_->show();
    return;
  }
  std::string why;
  const auto parsed = ParseJsonStrict(f.readAll().toStdString(), &why);
  if (!parsed || !parsed->is_object()) return;
  const nlohmann::json& j = *parsed;
  QString text =
      QString(
          "<b>%9</b>: %1 s, %2 frames, %3 verifications (%4 verified), %5 announcements; "
          "laser duty at most %6% (limit %7%)%8")
          .arg(j.value("seconds", 0.0), 0, 'f', 1)
          .arg(j.value("frames", 0))
          .arg(j.value("verifications", 0))
          .arg(j.value("verified", 0))
          .arg(j.value("announcements", 0))
          .arg(100 * j["laser"].value("duty_max", 0.0), 0, 'f', 0)
          .arg(100 * j["laser"].value("duty_limit", 0.0), 0, 'f', 0)
          .arg(j.value("faults", 0) ? QString(", %1 faults").arg(j.value("faults", 0)) : QString())
          .arg(stopped_ ? "Run stopped" : "Run finished");
  if (j.contains("score")) {
    const auto& s = j["score"];
    text += QString(
                "; doorways passed within 3 m %1, announced %2; announcements of traps %3, of "
                "nothing %4")
                .arg(s.value("doors_passed", 0))
                .arg(s.value("doors_announced", 0))
                .arg(s.value("trap_announcements", 0))
                .arg(s.value("false_announcements", 0));
  }
  if (j.contains("speech")) {
    const auto& sp = j["speech"];
    text += QString(
                "; spoke %1 phrases (%2 cut, %3 dropped unsaid), first sample %4 ms after the "
                "decision (median)")
                .arg(sp.value("phrases", 0))
                .arg(sp.value("cut", 0))
                .arg(sp.value("dropped", 0))
                .arg(sp["latency_ms"].value("median", 0.0), 0, 'f', 1);
  }
  summary_->setText(text +
                    (saved_to_.isEmpty()
                         ? QString(". The recording is temporary: Save recording as... keeps it.")
                         : ". The recording is saved to " + saved_to_ + "."));
  summary_->show();
}

QStringList RunWindow::decision_lines() const {
  QStringList lines;
  for (int i = 0; i < decisions_->count(); ++i) lines << decisions_->item(i)->text();
  return lines;
}

QStringList RunWindow::LiveArguments(const QString& scene, double seconds) const {
  QStringList args = {"--no-gui",  "loop",          "--source", "sim:" + scene,
                      "--record",  recording_path_, "--log",    log_path_,
                      "--summary", summary_path_,   "--quiet"};
  if (seconds > 0) args << "--duration" << QString::number(seconds);
  if (notify_.speech) {
    args << "--speech";
    // The bench's voice settings, as the chair would use them from the exported config.
    DetectorParams p;
    p.notify = notify_;
    for (const ParamSpec& spec : ParamTable()) {
      if (spec.Group() != "notify") continue;
      args << "--set"
           << QString::fromStdString(std::string(spec.key) + "=" + spec.Format(spec.get(p)));
    }
  }
  return args;
}

void RunWindow::StopLive() {
  if (!live()) return;
  stopped_ = true;
  child_->terminate();  // SIGTERM: the loop ends with the laser off
}

bool RunWindow::OpenRecording(const QString& path, QString* error, bool follow) {
  std::string e;
  auto reader = loop::RecordingReader::Open(path.toStdString(), &e);
  if (!reader) {
    *error = QString::fromStdString(e);
    return false;
  }
  const ConfigLoad load = ParseConfig(reader->header().config_json, path.toStdString(), Config{});
  if (!load.config || !load.config->calibration) {
    *error = path + ": the recording's config cannot be read";
    return false;
  }
  reader_ = std::move(reader);
  reader_->SetFollow(follow);
  following_ = follow;
  machine_ =
      std::make_unique<loop::DoorwayLoop>(load.config->detector, load.config->calibration->model);
  loop_params_ = load.config->detector.loop;
  t0_ = reader_->header().t0;
  steps_.clear();
  shown_ = -1;
  Poll();
  return true;
}

int RunWindow::decisions() const {
  int n = 0;
  for (const auto& s : steps_) n += int(s.events.size());
  return n;
}

QString RunWindow::state_text() const { return state_->text(); }

void RunWindow::Poll() {
  if (!reader_) {
    // The live recording appears once the runner has written its header, under a temporary
    // name of its own (live.rec.XXXXXX.partial) until the run ends.
    if (recording_path_.isEmpty()) return;
    QString p = recording_path_;
    if (!QFile::exists(p)) {
      const QFileInfo info(recording_path_);
      const QStringList partial =
          info.dir().entryList({info.fileName() + ".*.partial"}, QDir::Files, QDir::Time);
      if (partial.isEmpty()) return;
      p = info.dir().filePath(partial.first());
    }
    QString error;
    if (!OpenRecording(p, &error, true)) return;  // header not written yet: next poll
  }
  const size_t before = steps_.size();
  std::string error;
  // Live: bounded per poll, so the window stays responsive; a finished recording at once.
  for (int i = 0; !following_ || i < 4000; ++i) {
    auto r = reader_->Next(&error);
    if (!r) break;
    if (auto* p = std::get_if<loop::RecordedPacket>(&*r))
      pending_packets_.push_back(*p);
    else if (auto* sp = std::get_if<loop::RecordedSpeech>(&*r))
      pending_speech_.push_back(*sp);
    else
      Process(std::get<loop::StepInput>(*r));
  }
  if (!error.empty()) announce_->setText(QString::fromStdString(error));
  if (!live() && poll_->isActive() && steps_.size() == before && exit_code_ >= 0) poll_->stop();
  if (steps_.size() == before) return;
  slider_->setRange(0, int(steps_.size()) - 1);
  emit stepsAdded(int(steps_.size() - before));
  if (follow_->isChecked() || shown_ < 0) {
    slider_->setValue(int(steps_.size()) - 1);
    ShowStep(int(steps_.size()) - 1);
  }
}

void RunWindow::Process(const loop::StepInput& in) {
  const loop::StepOutput out = machine_->Step(in);
  for (const auto& e : out.events) pending_events_.push_back(e);
  bool verified_here = false;
  cv::Rect2f box;
  for (const auto& e : out.events)
    if (const auto* v = e.As<loop::VerifyEvent>();
        v && v->end == loop::VerifyEnd::kMeasured && !v->with_track) {  // the one aimed at
      verified_here = true;
      box = v->box;
    }
  if (!in.frame) {
    if (!steps_.empty() && out.announcement) steps_.back().announcement = out.announcement;
    return;
  }
  RunStep s;
  s.frame = in.frame->index;
  s.t = in.now_s - t0_;
  std::vector<uchar> jpeg;
  cv::imencode(".jpg", in.frame->image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 85});
  s.jpeg = QByteArray(reinterpret_cast<const char*>(jpeg.data()), qsizetype(jpeg.size()));
  s.tracks = machine_->tracks();
  s.state = machine_->state();
  s.pan = in.devices.pan;
  s.events = std::move(pending_events_);
  s.packets = std::move(pending_packets_);
  s.speech = std::move(pending_speech_);
  pending_speech_.clear();
  pending_events_.clear();
  pending_packets_.clear();
  s.announcement = out.announcement;
  if (verified_here) {
    s.laser = machine_->last_laser();
    s.verification = machine_->last_verification();
    s.verified_box = box;
  }
  steps_.push_back(std::move(s));
}

QImage RunWindow::Render(const RunStep& s) const {
  QImage img = QImage::fromData(s.jpeg, "JPG").convertToFormat(QImage::Format_RGB32);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  QFont f = p.font();
  f.setPointSize(11);
  f.setBold(true);
  p.setFont(f);
  std::vector<QRectF> labels;  // placed so far: a label that would cover one moves down
  for (const auto& t : s.tracks) {
    const QColor c = InkColour(t.verified   ? Ink::kVerified
                               : t.failures ? Ink::kRefused
                                            : Ink::kCandidate);
    p.setPen(QPen(c, t.missed ? 1 : 3, t.missed ? Qt::DashLine : Qt::SolidLine));
    p.drawRect(QRectF(t.box.x, t.box.y, t.box.width, t.box.height));
    // Identity, frames tracked and confidence (smoothed score x persistence), on a dark plate.
    const QString text = QString("#%1 %2f %3")
                             .arg(t.id)
                             .arg(t.hits)
                             .arg(loop::Confidence(t, loop_params_), 0, 'f', 2);
    QRectF r = p.fontMetrics().boundingRect(text).toRectF().adjusted(-3, -1, 3, 1);
    r.moveTopLeft(QPointF(t.box.x, t.box.y));
    for (bool moved = true; moved;) {
      moved = false;
      for (const QRectF& o : labels)
        if (r.intersects(o)) {
          r.moveTop(o.bottom() + 1);
          moved = true;
        }
    }
    labels.push_back(r);
    p.fillRect(r, InkColour(Ink::kShade, 170));
    p.setPen(c);
    p.drawText(r, Qt::AlignCenter, text);
  }
  if (s.verification) {
    p.setPen(
        QPen(InkColour(s.verification->verified ? Ink::kVerified : Ink::kRefused), 2, Qt::DotLine));
    p.drawRect(QRectF(s.verified_box.x - 4, s.verified_box.y - 4, s.verified_box.width + 8,
                      s.verified_box.height + 8));
  }
  return img;
}

void RunWindow::ShowStep(int index) {
  if (index < 0 || index >= int(steps_.size())) return;
  shown_ = index;
  const RunStep& s = steps_[size_t(index)];
  image_->setPixmap(QPixmap::fromImage(Render(s)).scaled(image_->size(), Qt::KeepAspectRatio,
                                                         Qt::SmoothTransformation));
  // The pan unit's bearing (+ left): centring turns the camera to a doorway at the side.
  frame_label_->setText(QString("frame %1, %2 s, pan %3%4 deg")
                            .arg(s.frame)
                            .arg(s.t, 0, 'f', 2)
                            .arg(s.pan > 180 ? "+" : "")
                            .arg(s.pan - 180));
  const Tone tones[] = {Tone::kInfo, Tone::kWarning, Tone::kError};  // search, verify, safe
  state_->setText(QString(loop::StateName(s.state)).toUpper());
  state_->setStyleSheet("font-size: 16pt; font-weight: bold; " + ToneStyle(tones[int(s.state)]));
  ShowDecisions(index);
  ShowPackets(s);
  ShowLastMeasured(index);
}

// The decisions up to frame `index`, newest last, with what was said among them.
void RunWindow::ShowDecisions(int index) {
  // The decisions up to this frame, newest last.
  decisions_->clear();
  int shown = 0;
  for (int i = index; i >= 0 && shown < 60; --i)
    for (auto it = steps_[size_t(i)].events.rbegin();
         it != steps_[size_t(i)].events.rend() && shown < 60; ++it, ++shown) {
      const auto& e = *it;
      const QString text = DecisionText(e, t0_);
      auto* item = new QListWidgetItem(text);
      item->setToolTip(text);
      if (e.As<loop::AnnounceEvent>()) item->setForeground(ToneColour(Tone::kOk));
      if (e.As<loop::FaultEvent>()) item->setForeground(ToneColour(Tone::kError));
      decisions_->insertItem(0, item);
    }
  // What was said, beside the decisions: the runner's own words and times.
  for (int i = index, shown_speech = 0; i >= 0 && shown_speech < 20; --i)
    for (auto it = steps_[size_t(i)].speech.rbegin();
         it != steps_[size_t(i)].speech.rend() && shown_speech < 20; ++it) {
      if (it->what == "finished") continue;
      ++shown_speech;
      const QString text =
          QString("%1 s  speech  %2 \"%3\"%4")
              .arg(it->time_s - t0_, 0, 'f', 2)
              .arg(it->what == "begun" ? "said"
                   : it->what == "cut" ? "cut"
                                       : "not said")
              .arg(QString::fromStdString(it->text),
                   it->why.empty() ? QString() : " (" + QString::fromStdString(it->why) + ")");
      auto* item = new QListWidgetItem(text);
      item->setToolTip(text);
      item->setForeground(ToneColour(it->what == "begun" ? Tone::kOk : Tone::kWarning));
      // Among the decisions in time order.
      int row = 0;
      while (row < decisions_->count() &&
             decisions_->item(row)->text().section(' ', 0, 0).toDouble() <= it->time_s - t0_)
        ++row;
      decisions_->insertItem(row, item);
    }
  decisions_->scrollToBottom();
}

// The packets since the previous frame.
void RunWindow::ShowPackets(const RunStep& s) {
  packets_->clear();
  for (const auto& p : s.packets) {
    char hex[16];
    const auto b = protocol::Encode(p.packet);
    std::snprintf(hex, sizeof hex, "%02X %02X %02X %02X", b[0], b[1], b[2], b[3]);
    packets_->addItem(QString("%1 %2 %3 %4  %5")
                          .arg(p.time_s - t0_, 7, 'f', 3)
                          .arg(QString::fromStdString(p.link), -10)
                          .arg(p.sent ? "->" : "<-")
                          .arg(p.problem ? QString("(problem)  ") : QString(hex))
                          .arg(QString::fromStdString(p.text)));
  }
}

// The last verification (on the range plot) and announcement (on the glove) up to `index`.
void RunWindow::ShowLastMeasured(int index) {
  // The last verification and announcement up to this frame.
  for (int i = index; i >= 0; --i) {
    const RunStep& v = steps_[size_t(i)];
    if (!v.laser) continue;
    range_->SetData(v.laser,
                    {{v.verified_box.x, v.verified_box.x + v.verified_box.width, *v.verification}},
                    640);
    break;
  }
  for (int i = index; i >= 0; --i) {
    const auto& a = steps_[size_t(i)].announcement;
    if (!a) continue;
    const auto pattern = devices::DoorwayAnnouncement(a->direction, a->distance_m);
    glove_->SetIntensities(pattern.frames.front().intensity);
    announce_->setText(
        QString("Glove at %1 s: %2 (%3)")
            .arg(a->time_s - t0_, 0, 'f', 2)
            .arg(QString::fromStdString(a->Text()), QString::fromStdString(a->distance_class)));
    break;
  }
}

}  // namespace lintel
