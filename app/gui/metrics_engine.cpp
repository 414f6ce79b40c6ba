// One worker thread: loads, then evaluates whatever parameters are newest.
#include "app/gui/metrics_engine.h"

#include <QMetaObject>

#include "core/util/guarded.h"

namespace lintel {

MetricsEngine::MetricsEngine(QObject* parent) : QObject(parent) {
  thread_ = std::thread([this] { Loop(); });
}

MetricsEngine::~MetricsEngine() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
    cancel_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void MetricsEngine::Attach(Loader loader) {
  {
    std::lock_guard lock(mu_);
    pending_load_ = std::move(loader);
    if (working_) cancel_ = true;
    if (!pending_ && last_) pending_ = last_;  // evaluate the new set for the same params
  }
  cv_.notify_all();
}

void MetricsEngine::SetParams(const DetectorParams& params, const EvalRules& rules) {
  {
    std::lock_guard lock(mu_);
    pending_ = std::make_pair(params, rules);
    last_ = pending_;
    // A run for older parameters gives way; a load in progress does not (it is needed).
    if (working_ && !loading_) cancel_ = true;
  }
  cv_.notify_all();
}

std::shared_ptr<const LabelledSet> MetricsEngine::set() const {
  std::lock_guard lock(mu_);
  return set_;
}

bool MetricsEngine::busy() const {
  std::lock_guard lock(mu_);
  return working_ || pending_load_ || (pending_ && set_);
}

void MetricsEngine::Loop() {
  for (;;) {
    std::optional<Loader> load;
    std::optional<std::pair<DetectorParams, EvalRules>> run;
    std::shared_ptr<const LabelledSet> set;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [&] { return stop_ || pending_load_ || (pending_ && set_); });
      if (stop_) return;
      if (pending_load_) {
        load = std::move(pending_load_);
        pending_load_.reset();
      } else {
        run = std::move(pending_);
        pending_.reset();
        set = set_;
      }
      working_ = true;
      loading_ = load.has_value();
      cancel_ = false;
    }
    // An exception while loading or evaluating (a damaged image, a stage that throws) is shown
    // in the panel; the engine waits for the next request.
    RunGuarded(
        "metrics", [&] { Process(load, run, set); },
        [&](const std::string& message) {
          std::lock_guard lock(mu_);
          working_ = loading_ = false;
          const QString why = QString::fromStdString(message);
          if (load)
            QMetaObject::invokeMethod(
                this, [this, why] { emit loadFailed(why); }, Qt::QueuedConnection);
          else
            QMetaObject::invokeMethod(
                this, [this, why] { emit failed(why); }, Qt::QueuedConnection);
        });
  }
}

void MetricsEngine::Process(std::optional<Loader>& load,
                            const std::optional<std::pair<DetectorParams, EvalRules>>& run,
                            const std::shared_ptr<const LabelledSet>& set) {
  FaultPoint("metrics");
  if (load) {
    WorkControl control;
    control.cancel = &cancel_;
    control.progress = [this](int done, int total) {
      QMetaObject::invokeMethod(
          this, [this, done, total] { emit progress(done, total, true); }, Qt::QueuedConnection);
    };
    std::string error;
    std::optional<LabelledSet> loaded_set = (*load)(control, &error);
    std::lock_guard lock(mu_);
    working_ = loading_ = false;
    if (loaded_set) {
      set_ = std::make_shared<const LabelledSet>(std::move(*loaded_set));
      QStringList problems;
      for (const std::string& p : set_->problems) problems << QString::fromStdString(p);
      const QString description = QString::fromStdString(set_->Description());
      QMetaObject::invokeMethod(
          this, [this, description, problems] { emit loaded(description, problems); },
          Qt::QueuedConnection);
    } else if (!pending_load_) {
      const QString why = QString::fromStdString(error);
      QMetaObject::invokeMethod(
          this, [this, why] { emit loadFailed(why); }, Qt::QueuedConnection);
    }
    return;
  }
  ++started_;
  WorkControl control;
  control.cancel = &cancel_;
  control.progress = [this](int done, int total) {
    if (item_hook_) item_hook_(done, total);
    QMetaObject::invokeMethod(
        this, [this, done, total] { emit progress(done, total, false); }, Qt::QueuedConnection);
  };
  auto metrics = std::make_shared<const MetricsResult>(MetricsResult{
      EvaluateSet(*set, run->first, run->second, nullptr, control), run->first, run->second});
  std::lock_guard lock(mu_);
  working_ = false;
  if (!metrics->metrics.complete) {
    ++cancelled_;
    return;
  }
  ++finished_;
  QMetaObject::invokeMethod(
      this, [this, metrics] { emit finished(metrics); }, Qt::QueuedConnection);
}

}  // namespace lintel
