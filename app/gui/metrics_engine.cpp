// Loads in one lane, evaluates in the other: a load always runs before the evaluation waiting
// behind it, so an evaluation sees the newest set.
#include "app/gui/metrics_engine.h"

#include "app/gui/ui_post.h"

namespace lintel {

namespace {
constexpr int kLoadLane = 0, kEvaluateLane = 1;
}  // namespace

MetricsEngine::MetricsEngine(QObject* parent) : QObject(parent) {}

MetricsEngine::~MetricsEngine() = default;

void MetricsEngine::Attach(Loader loader) {
  // A new set replaces whatever is loading or being evaluated. An exception while loading (a
  // damaged image) is shown in the panel; the engine waits for the next request.
  worker_.Post(kLoadLane,
               {[this, loader = std::move(loader)](const JobControl& c) { LoadNow(loader, c); },
                [this](int done, int total) {
                  PostToUi(this, [this, done, total] { emit progress(done, total, true); });
                },
                [this](const std::string& message) {
                  const QString why = QString::fromStdString(message);
                  PostToUi(this, [this, why] { emit loadFailed(why); });
                }},
               Preempt::kAny);
  std::optional<Run> last;
  {
    std::lock_guard lock(mu_);
    last = last_;
  }
  // The new set is evaluated for the same parameters, unless newer ones are already waiting.
  if (last && !worker_.Waiting(kEvaluateLane)) PostEvaluation(*last);
}

void MetricsEngine::SetParams(const DetectorParams& params, const EvalRules& rules) {
  {
    std::lock_guard lock(mu_);
    last_ = Run{params, rules};
  }
  PostEvaluation(Run{params, rules});
}

void MetricsEngine::PostEvaluation(const Run& run) {
  // A run for older parameters gives way; a load in progress does not (it is needed). An
  // exception while evaluating is shown in the panel and the previous result stays.
  worker_.Post(kEvaluateLane,
               {[this, run](const JobControl& c) { EvaluateNow(run, c); },
                [this](int done, int total) {
                  if (item_hook_) item_hook_(done, total);
                  PostToUi(this, [this, done, total] { emit progress(done, total, false); });
                },
                [this](const std::string& message) {
                  const QString why = QString::fromStdString(message);
                  PostToUi(this, [this, why] { emit failed(why); });
                }},
               Preempt::kSameLane);
}

std::shared_ptr<const LabelledSet> MetricsEngine::set() const {
  std::lock_guard lock(mu_);
  return set_;
}

bool MetricsEngine::busy() const { return worker_.Busy(); }

void MetricsEngine::LoadNow(const Loader& load, const JobControl& control) {
  WorkControl work;
  work.cancel = control.cancel_flag();
  work.progress = [&control](int done, int total) { control.Progress(done, total); };
  std::string error;
  std::optional<LabelledSet> loaded_set = load(work, &error);
  if (!loaded_set) {
    // A load cancelled by a newer set says nothing: the newer one reports.
    if (!worker_.Waiting(kLoadLane)) {
      const QString why = QString::fromStdString(error);
      PostToUi(this, [this, why] { emit loadFailed(why); });
    }
    return;
  }
  auto set = std::make_shared<const LabelledSet>(std::move(*loaded_set));
  {
    std::lock_guard lock(mu_);
    set_ = set;
  }
  QStringList problems;
  for (const std::string& p : set->problems) problems << QString::fromStdString(p);
  const QString description = QString::fromStdString(set->Description());
  PostToUi(this, [this, description, problems] { emit loaded(description, problems); });
}

void MetricsEngine::EvaluateNow(const Run& run, const JobControl& control) {
  const std::shared_ptr<const LabelledSet> set = this->set();
  if (!set) return;  // nothing attached yet: Attach evaluates these parameters once loaded
  ++started_;
  WorkControl work;
  work.cancel = control.cancel_flag();
  work.progress = [&control](int done, int total) { control.Progress(done, total); };
  auto metrics = std::make_shared<const MetricsResult>(MetricsResult{
      EvaluateSet(*set, run.first, run.second, nullptr, work), run.first, run.second});
  if (!metrics->metrics.complete) {
    ++cancelled_;
    return;
  }
  ++finished_;
  PostToUi(this, [this, metrics] { emit finished(metrics); });
}

}  // namespace lintel
