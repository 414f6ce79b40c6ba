// The tuning bench: four stage panes sharing zoom and pan, the generated parameter panel
// with undo, sources with exact frame stepping, bookmarks, snapshots, timing and the
// configuration the headless runner reads.
#pragma once

#include <QDockWidget>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QUndoGroup>
#include <QUndoStack>
#include <memory>
#include <optional>

#include "app/gui/frame_requests.h"
#include "app/gui/main_window_state.h"
#include "app/gui/pipeline_worker.h"
#include "core/config/config.h"
#include "core/eval/bookmarks.h"

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QMenu;
class QSlider;
class QSpinBox;
class QTableWidget;
class QTimer;
class QToolButton;

namespace lintel::loop {
class RecordingWriter;
}

class QHBoxLayout;

namespace lintel {

class CalibrationPage;
class LabelMode;
class MetricsPanel;
class TuneDialog;
class DevicesWindow;
class RunWindow;
class ImageView;
class ParamPanel;
class RangePlot;
class RigPairs;
class ViewSync;

// "system", "light" or "dark".
void ApplyTheme(const QString& theme);

struct MainWindowOptions {
  bool restore_settings = true;  // last layout, source, frame and parameters
  FrameFit frame_fit = FrameFit::kFit;
  SourceOptions sim;
  // The lintel binary the exported command names (absolute, so it runs as copied from a build
  // tree); empty: this program's own path.
  QString binary;
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(const MainWindowOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Sources: a video, image, folder or sim:SCENE. Failure shows in the window.
  void OpenSource(const QString& spec);
  QString source() const { return opened_.source; }
  void GoToFrame(int frame);
  void Step(int delta) { GoToFrame(transport_.frame + delta); }
  int frame() const { return transport_.frame; }
  int frame_count() const { return transport_.frame_count; }
  void SetPlaying(bool playing);
  bool playing() const { return transport_.playing; }

  // Parameters and configuration.
  const DetectorParams& params() const { return doc_.config.detector; }
  void SetParam(const QString& key, double value);  // one undo step, like a field edit
  bool LoadConfig(const QString& path, QString* error);
  bool SaveConfig(const QString& path, QString* error);
  // Writes the config and returns the command line that reproduces the GUI's results.
  bool ExportForHeadless(const QString& config_path, QString* command, QString* error);
  QUndoStack* undo_stack() { return &undo_; }
  ParamPanel* param_panel() { return panel_; }
  CalibrationPage* calibration_page() { return calibration_page_; }
  DevicesWindow* devices_window() { return devices_window_; }
  RunWindow* run_window();  // made on first use
  MetricsPanel* metrics_panel() { return metrics_; }
  // The labelling mode (Edit > Label mode, L) and its own undo history, active while it is on.
  LabelMode* label_mode() { return label_mode_; }
  QUndoStack* label_undo_stack() { return &label_undo_; }
  void SetLabelMode(bool on);
  // Record (File > Record, the transport's Record button): every new frame shown, with the
  // devices' state (laser as reported, pan), to a loop recording (.rec) that opens as a source.
  bool StartRecording(const QString& path, QString* error);
  bool StopRecording(QString* error);
  bool recording() const { return recording_.writer != nullptr; }
  int recorded_frames() const { return recording_.frames; }
  // View > Layout: "tune" (parameters and timing), "metrics" (the metrics panel beside the
  // parameters), "devices" (the device panels and the range pane), "run" (run mode).
  void ApplyLayout(const QString& name);
  // Below 1280 px wide, Timing and Bookmarks become tabs of the bottom row (first start and
  // every layout), so the panes keep their room on a laptop screen.
  void FitDocksToWidth();
  // Laser pairs (Devices > Laser pairs, Ctrl+Shift+P): with the controller connected and a
  // camera source (v4l2:, or sim: linked to the simulated devices), laser-off/laser-on pairs
  // taken the loop's way and shown live: the stripe on Original, the range dock, verdicts on
  // the candidates. The stripe and verify sliders act on the last pair at once; it stays shown
  // after the mode ends (laser off) until the frame changes. Ends on a device fault and on Esc.
  bool SetLaserPairs(bool on, QString* error = nullptr);
  bool laser_pairs() const;
  RigPairs* rig_pairs() { return rig_pairs_; }
  std::shared_ptr<const loop::LaserPair> last_pair() const { return rig_.last_pair; }
  QString pairs_status() const;
  // Attaches a labelled set to the metrics panel: an images folder (labels beside it in
  // "labels", or `labels_dir`) or sim:SCENE. Shows the panel.
  // spec: an images folder, sim:SCENE, or a video with labels_dir naming its labels file
  // (frames first..last of it).
  void AttachMetrics(const QString& spec, const QString& labels_dir = {}, int max_frames = -1,
                     int first = 0, int last = -1);
  TuneDialog* OpenTuneDialog();  // nullptr when no set is attached
  // Loads a preset by name (built-in or saved), as one undo step.
  void LoadPreset(const QString& name);
  std::optional<DetectorParams> PresetParams(const QString& name);  // nullopt (said) if unreadable
  const Config& config() const { return doc_.config; }

  // Bookmarks and snapshots.
  void AddBookmark(const QString& note, BookmarkKind kind);
  const std::vector<Bookmark>& bookmarks() const { return bookmarks_; }
  bool ExportBookmarks(const QString& path, QString* error);
  bool SaveSnapshot(const QString& png_path, QString* error);

  // What is on screen.
  const WorkResult* shown() const { return requests_.shown().get(); }
  QString error_text() const;
  bool stop_banner_shown() const;
  bool idle() const;  // nothing requested that is not yet shown
  double last_latency_ms() const { return requests_.last_latency_ms(); }
  std::vector<ImageView*> panes() const { return panes_; }

 signals:
  void resultShown(quint64 serial);
  void repainted(quint64 serial, double latency_ms);  // every pane painted that result
  void sourceOpened(bool ok);

 protected:
  void closeEvent(QCloseEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void ShowRangeForSource(const QString& spec);  // main_window_layout.cpp
  void BuildMenus();                             // main_window_menus.cpp
  void BuildFileMenu();
  void ExportForHeadlessDialog();
  void BuildEditMenu();
  void BuildViewMenu();
  void BuildDevicesMenu();
  void BuildMetricsMenu();
  void BuildHelpMenu();
  void AddTransportKeys();  // main_window_transport.cpp
  void BuildPanes();
  void BuildTransport(QWidget* parent);
  void BuildTimeline(QWidget* row, QHBoxLayout* layout);
  void ToggleRecording();
  void BuildDocks();  // one factory per dock, each adding its dock and returning it
  QDockWidget* BuildParametersDock();
  QDockWidget* BuildMetricsDock();
  QDockWidget* BuildLabelsDock();
  QDockWidget* BuildCalibrationDock();
  QDockWidget* BuildRangeDock();
  QDockWidget* BuildTimingDock();
  QDockWidget* BuildBookmarksDock();
  void BuildDevices();
  void BuildRig();
  // The rig's camera: the v4l2: source (released by the worker), or the sim: scene linked to
  // the simulated devices; with target_m, the synthetic calibration target at that distance.
  std::unique_ptr<FrameSource> RigCamera(std::optional<double> target_m, QString* error);
  void ReturnCamera();  // the worker opens a released camera again
  void Request();
  void ApplyParams(const DetectorParams& params);  // no undo step
  void OnOpened(const OpenResult& r);
  void OnResult(std::shared_ptr<WorkResult> r);
  void UpdatePanes();
  void UpdateTransport();
  void UpdateTitle();
  void UpdateTiming();
  void ScheduleTiming();  // UpdateTiming within 200 ms, once however many results arrive
  void ShowError(const QString& message);
  void ClearError();
  void Inspect(QPointF frame_point);
  void OnPainted(quint64 serial);
  void PlayTick();
  void RememberRecent(const QString& spec);
  void RebuildRecentMenu();
  void RefreshPresets();
  QString PresetDir() const;
  bool MaybeSave();
  QImage RenderPane(int index) const;
  void SaveSettings();
  void RestoreSettings();
  void ShowShortcuts();
  void AddBookmarkDialog();  // asks for the note and kind, then AddBookmark

  // What the window holds besides widgets and actions (main_window_state.h, frame_requests.h).
  MainWindowOptions options_;
  EditedConfig doc_;
  FrameRequests requests_;
  TransportState transport_;
  OpenedSource opened_;
  BenchRecording recording_;
  RigSession rig_;
  ParamEdit edit_;
  QUndoStack undo_;
  std::unique_ptr<PipelineWorker> worker_;
  std::vector<Bookmark> bookmarks_;

  ViewSync* sync_ = nullptr;
  std::vector<ImageView*> panes_;
  ParamPanel* panel_ = nullptr;
  QLabel* banner_ = nullptr;
  QWidget* stop_banner_ = nullptr;  // STOPPED after an emergency stop, until Reset
  QLabel* inspector_ = nullptr;
  QLabel* frame_label_ = nullptr;
  QSlider* timeline_ = nullptr;
  QSpinBox* goto_ = nullptr;
  QComboBox* speed_ = nullptr;
  QComboBox* edges_mode_ = nullptr;
  QCheckBox* loop_ = nullptr;
  QToolButton* play_button_ = nullptr;
  QTimer* play_timer_ = nullptr;
  QTimer* timing_timer_ = nullptr;  // ScheduleTiming
  QTableWidget* timing_ = nullptr;
  QListWidget* bookmark_list_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* show_raw_ = nullptr;
  QAction* show_merged_ = nullptr;
  QAction* show_region_ = nullptr;
  QAction* show_doors_ = nullptr;
  QAction* show_truth_ = nullptr;
  QAction* use_laser_ = nullptr;
  RangePlot* range_ = nullptr;
  CalibrationPage* calibration_page_ = nullptr;
  DevicesWindow* devices_window_ = nullptr;
  RunWindow* run_window_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  QUndoStack label_undo_;
  QUndoGroup undo_group_;  // Edit > Undo acts on the labels while labelling, else on the parameters
  LabelMode* label_mode_ = nullptr;
  QAction* label_action_ = nullptr;
  QToolButton* record_button_ = nullptr;
  void RecordShown();
  void RecordPair(const loop::LaserPair& pair);  // both frames, with the laser as reported
  TuneDialog* tune_dialog_ = nullptr;
  RigPairs* rig_pairs_ = nullptr;
  QAction* pairs_action_ = nullptr;
  QLabel* pairs_status_ = nullptr;
};

}  // namespace lintel
