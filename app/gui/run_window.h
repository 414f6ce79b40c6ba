// Run mode: the closed loop as the chair runs it, watched live or stepped through from a
// recording. "Run" starts the headless runner itself (`lintel --no-gui loop --record`) on a
// synthetic scene with the simulated devices and follows its recording as it is written;
// "Open recording" loads a finished one. Either way the recorded inputs go through the
// same DoorwayLoop again here, so what is shown for each frame (state, tracked candidates,
// the verification and its range profile, the glove's pattern, the packets) is exactly
// what the runner decided.
#pragma once

#include <QProcess>
#include <QWidget>
#include <memory>
#include <optional>

#include "core/loop/doorway_loop.h"
#include "core/record/recording.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QTimer;

class QVBoxLayout;

namespace lintel {

class GloveGrid;
class RangePlot;

struct RunStep {
  int frame = 0;
  double t = 0;     // s since the session began
  QByteArray jpeg;  // the frame, compressed for display
  std::vector<loop::Track> tracks;
  loop::LoopState state = loop::LoopState::kSearch;
  int pan = 180;                        // protocol degrees, as reported
  std::vector<loop::LoopEvent> events;  // decided since the previous frame
  std::vector<loop::RecordedPacket> packets;
  std::vector<loop::RecordedSpeech> speech;  // what the runner said since the previous frame
  std::optional<loop::Announcement> announcement;
  std::optional<LaserFrame> laser;  // when a verification happened at this step
  std::optional<Verification> verification;
  cv::Rect2f verified_box;
};

class RunWindow : public QWidget {
  Q_OBJECT
 public:
  explicit RunWindow(QWidget* parent = nullptr);
  ~RunWindow() override;

  // Starts the runner on sim:SCENE for `seconds` (0: the whole path) and follows it.
  bool StartLive(const QString& scene, double seconds, QString* error);
  void StopLive();  // SIGTERM: the runner turns the laser off and exits
  void SetRunner(const QString& path) { runner_ = path; }  // default: this executable
  // With notify.speech on, a live run speaks as the chair would (`loop --speech` with these
  // voice settings) and the recording keeps what was said.
  void SetNotify(const NotifyParams& p) { notify_ = p; }
  QStringList LiveArguments(const QString& scene, double seconds) const;
  bool live() const { return child_ && child_->state() != QProcess::NotRunning; }
  int exit_code() const { return exit_code_; }
  // `follow`: the recording is still being written (read what is there, then what comes).
  bool OpenRecording(const QString& path, QString* error, bool follow = false);
  const std::vector<RunStep>& steps() const { return steps_; }
  void ShowStep(int index);
  int shown() const { return shown_; }
  int decisions() const;               // verify, announce, state, fault and skip events so far
  QStringList decision_lines() const;  // as listed for the shown step (with what was said)
  QString state_text() const;
  // The runner's summary of the last live run (duration, verifications, announcements, laser
  // duty; on sim: the doors found and false announcements); empty until it ends.
  QString summary_text() const;
  // The live run's recording, kept: a copy at `path` (written beside it, then renamed). The
  // temporary one goes when the window does.
  bool SaveRecording(const QString& path, QString* error);
  QString temp_dir() const { return temp_dir_; }

 signals:
  void stepsAdded(int count);
  void liveFinished(int exit_code);

 private:
  void ShowDecisions(int index);
  void ShowPackets(const RunStep& step);
  void ShowLastMeasured(int index);
  void BuildBar(QVBoxLayout* top);
  QWidget* BuildFramePane();
  QWidget* BuildDecisionsPane();
  void Poll();  // reads what the recording has gained
  void ShowSummary();
  void Process(const loop::StepInput& in);
  QImage Render(const RunStep& s) const;

  std::unique_ptr<QProcess> child_;
  QString runner_;
  bool following_ = false;
  int exit_code_ = -1;
  bool stopped_ = false;  // the user pressed Stop: the run did not run its course
  QString saved_to_;      // where Save recording as... last wrote this run's recording
  QString recording_path_, log_path_, summary_path_, temp_dir_;
  std::unique_ptr<loop::RecordingReader> reader_;
  std::unique_ptr<loop::DoorwayLoop> machine_;
  LoopParams loop_params_;  // the recording's, for track confidence
  double t0_ = 0;
  std::vector<RunStep> steps_;
  std::vector<loop::LoopEvent> pending_events_;
  std::vector<loop::RecordedPacket> pending_packets_;
  std::vector<loop::RecordedSpeech> pending_speech_;
  NotifyParams notify_;
  int shown_ = -1;
  QTimer* poll_ = nullptr;

  QComboBox* scene_ = nullptr;
  QPushButton* run_ = nullptr;
  QCheckBox* follow_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* frame_label_ = nullptr;
  QLabel* image_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* announce_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* save_ = nullptr;
  QListWidget* decisions_ = nullptr;
  QListWidget* packets_ = nullptr;
  RangePlot* range_ = nullptr;
  GloveGrid* glove_ = nullptr;
};

}  // namespace lintel
