// The metrics panel's background work: holds the attached labelled set and evaluates it for
// the latest parameters, on a BackgroundWorker with two lanes (loading a set, then evaluating
// it). A parameter change while a run is going cancels that run and starts one for the new
// parameters, so only the latest settings are ever finished; a load in progress is not
// cancelled by a parameter change (it is needed), only by a newer set.
#pragma once

#include <QObject>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "core/metrics/set_metrics.h"
#include "core/util/background_worker.h"

namespace lintel {

// A finished evaluation and the parameters it was made with.
struct MetricsResult {
  SetMetrics metrics;
  DetectorParams params;
  EvalRules rules;
};

class MetricsEngine : public QObject {
  Q_OBJECT
 public:
  using Loader = std::function<std::optional<LabelledSet>(const WorkControl&, std::string*)>;

  explicit MetricsEngine(QObject* parent = nullptr);
  ~MetricsEngine() override;

  // Loads a set in the background (replacing the attached one once loaded).
  void Attach(Loader loader);
  // Evaluates the attached set for `params` (now, or once the set is loaded).
  void SetParams(const DetectorParams& params, const EvalRules& rules = {});

  std::shared_ptr<const LabelledSet> set() const;
  bool busy() const;
  // Runs counted for tests: started, cancelled part way, finished.
  int runs_started() const { return started_; }
  int runs_cancelled() const { return cancelled_; }
  int runs_finished() const { return finished_; }
  // Called on the worker thread after each item of an evaluation (tests use it to change the
  // parameters while a run is certainly in progress).
  void SetItemHookForTest(std::function<void(int done, int total)> hook) {
    item_hook_ = std::move(hook);
  }

 signals:
  void loaded(QString description, QStringList problems);
  void loadFailed(QString error);
  void progress(int done, int total, bool loading);
  void finished(std::shared_ptr<const lintel::MetricsResult> result);
  void failed(QString error);  // an evaluation threw; the previous result stays

 private:
  using Run = std::pair<DetectorParams, EvalRules>;
  // The worker's two jobs.
  void LoadNow(const Loader& load, const JobControl& control);
  void EvaluateNow(const Run& run, const JobControl& control);
  void PostEvaluation(const Run& run);

  mutable std::mutex mu_;    // guards set_ and last_
  std::optional<Run> last_;  // the parameters asked for last (evaluated again for a new set)
  std::shared_ptr<const LabelledSet> set_;
  std::atomic<int> started_{0}, cancelled_{0}, finished_{0};
  std::function<void(int, int)> item_hook_;
  BackgroundWorker worker_{"metrics", 2};  // last: joined before the rest goes
};

}  // namespace lintel
