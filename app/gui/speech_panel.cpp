#include "app/gui/speech_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>

#include "core/rig/frame_grabber.h"
#include "widgets/colours.h"

namespace lintel {

namespace {
QSlider* Slider(int lo, int hi, int step, QWidget* parent) {
  auto* s = new QSlider(Qt::Horizontal, parent);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setPageStep(step * 5);
  return s;
}
}  // namespace

// Each control's change as the notify.* parameter it is (one undo step each, in the window),
// the values shown beside the sliders, and Say.
void SpeechPanel::Connect() {
  connect(on_, &QCheckBox::toggled, this,
          [this](bool on) { emit paramChanged("notify.speech", on ? 1 : 0); });
  connect(language_, &QComboBox::activated, this,
          [this](int i) { emit paramChanged("notify.language", i); });
  connect(voice_, &QComboBox::activated, this,
          [this](int i) { emit paramChanged("notify.voice", i); });
  connect(rate_, &QSlider::sliderReleased, this,
          [this] { emit paramChanged("notify.rate_wpm", rate_->value()); });
  connect(rate_, &QSlider::valueChanged, this,
          [this](int v) { rate_label_->setText(QString("%1 wpm").arg(v)); });
  connect(volume_, &QSlider::sliderReleased, this,
          [this] { emit paramChanged("notify.volume", volume_->value()); });
  connect(volume_, &QSlider::valueChanged, this,
          [this](int v) { volume_label_->setText(QString::number(v)); });
  connect(samples_, &QComboBox::activated, this,
          [this](int) { text_->setText(samples_->currentText()); });
  connect(say_, &QPushButton::clicked, this, [this] { Say(); });
  connect(text_, &QLineEdit::returnPressed, this, [this] { Say(); });
}

SpeechPanel::SpeechPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* note = new QLabel(
      "The chair says each verified doorway and every safety message aloud (espeak-ng), beside "
      "the glove or instead of it. These are the notify.* parameters: export them with the "
      "config, or run the chair with <tt>lintel --no-gui loop --speech</tt>.",
      this);
  note->setWordWrap(true);
  layout->addWidget(note);
  auto* form = new QFormLayout;
  on_ = new QCheckBox("Speak announcements and safety messages", this);
  on_->setObjectName("speech-on");
  form->addRow(on_);
  language_ = new QComboBox(this);
  language_->addItems({"English (en)", "German (de)"});
  form->addRow("Language", language_);
  voice_ = new QComboBox(this);
  voice_->addItems({"default", "female", "male", "whisper"});
  form->addRow("Voice", voice_);
  rate_ = Slider(80, 450, 5, this);
  rate_label_ = new QLabel(this);
  auto* rate_row = new QHBoxLayout;
  rate_row->addWidget(rate_, 1);
  rate_row->addWidget(rate_label_);
  form->addRow("Rate", rate_row);
  volume_ = Slider(0, 200, 5, this);
  volume_label_ = new QLabel(this);
  // One width for both value labels, so the two sliders line up.
  const int value_width = rate_label_->fontMetrics().horizontalAdvance("450 wpm");
  rate_label_->setMinimumWidth(value_width);
  volume_label_->setMinimumWidth(value_width);
  auto* volume_row = new QHBoxLayout;
  volume_row->addWidget(volume_, 1);
  volume_row->addWidget(volume_label_);
  form->addRow("Volume", volume_row);
  layout->addLayout(form);

  samples_ = new QComboBox(this);
  samples_->setObjectName("speech-samples");
  text_ = new QLineEdit(this);
  text_->setObjectName("speech-text");
  say_ = new QPushButton("Say", this);
  say_->setObjectName("speech-say");
  auto* say_row = new QHBoxLayout;
  say_row->addWidget(text_, 1);
  say_row->addWidget(say_);
  layout->addWidget(new QLabel("Phrases from the table (or type any text):", this));
  layout->addWidget(samples_);
  layout->addLayout(say_row);
  output_ = new QLabel("Sound output: opened on the first Say", this);
  output_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setObjectName("speech-status");
  status_->setWordWrap(true);
  layout->addWidget(output_);
  layout->addWidget(status_);
  layout->addStretch(1);

  Connect();
  poll_ = new QTimer(this);
  poll_->setInterval(50);
  connect(poll_, &QTimer::timeout, this, &SpeechPanel::Poll);
  SetParams(NotifyParams{});
}

SpeechPanel::~SpeechPanel() = default;

void SpeechPanel::SetParams(const NotifyParams& p) {
  const bool voice_changed = p.language != params_.language || p.voice != params_.voice ||
                             p.rate_wpm != params_.rate_wpm || p.volume != params_.volume ||
                             p.pitch != params_.pitch;
  params_ = p;
  const QSignalBlocker b1(on_), b2(language_), b3(voice_), b4(rate_), b5(volume_);
  on_->setChecked(p.speech);
  language_->setCurrentIndex(int(p.language));
  voice_->setCurrentIndex(int(p.voice));
  rate_->setValue(p.rate_wpm);
  rate_label_->setText(QString("%1 wpm").arg(p.rate_wpm));
  volume_->setValue(p.volume);
  volume_label_->setText(QString::number(p.volume));
  // The table's phrases in the chosen language: a doorway at each side and every safety
  // message, as the chair would say them.
  const speech::PhraseTable& t = speech::BuiltInPhrases(p.language);
  const QString kept = text_->text();
  samples_->clear();
  samples_->addItem(QString::fromStdString(speech::DoorwayPhrase(t, {2.4, 30, 0.9})));
  samples_->addItem(QString::fromStdString(speech::DoorwayPhrase(t, {1.2, -40, 0.7})));
  samples_->addItem(QString::fromStdString(speech::DoorwayPhrase(t, {4.2, 0, 1.5})));
  for (auto m : {speech::SafetyMessage::kLaserFault, speech::SafetyMessage::kCameraStalled,
                 speech::SafetyMessage::kControllerLost, speech::SafetyMessage::kEmergencyStop,
                 speech::SafetyMessage::kNoLongerConfirmed})
    samples_->addItem(QString::fromStdString(speech::SafetyPhrase(t, m)));
  text_->setText(kept.isEmpty() || voice_changed ? samples_->itemText(0) : kept);
  stale_ = stale_ || voice_changed;
}

bool SpeechPanel::Build(QString* error) {
  // A channel with this voice: the sound output (if there is one) and memory. Made on the
  // first Say, so a bench that never speaks opens no sound device.
  thread_.reset();
  memory_ = nullptr;
  stale_ = false;
  std::string e;
  auto voice = speech::OpenEspeak(&e);
  if (!voice) {
    output_->setText(ToneHtml(Tone::kError, QString::fromStdString(e)));
    if (error) *error = QString::fromStdString(e);
    return false;
  }
  const speech::PhraseTable& t = speech::BuiltInPhrases(params_.language);
  std::vector<std::unique_ptr<speech::AudioOut>> outs;
  speech::ChannelOptions o = speech::ChannelOptionsFor(params_, t);
  std::string sound_error;
  if (auto sound = speech::OpenSoundOutput("default", &sound_error)) {
    outs.push_back(std::move(sound));
    o.lead_s = 0.1;
    output_->setText(ToneHtml(Tone::kOk, "Sound output: ALSA default"));
  } else {
    output_->setText(
        ToneHtml(Tone::kWarning, QString::fromStdString(sound_error) +
                                     ": phrases are made but not heard (the runner's --speech-wav "
                                     "DIR keeps them as files)"));
  }
  auto memory = std::make_unique<speech::MemoryOut>();
  memory_ = memory.get();
  outs.push_back(std::move(memory));
  thread_ = std::make_unique<speech::SpeechThread>(
      std::make_unique<speech::SpeechChannel>(o, std::move(voice), std::move(outs),
                                              loop::MonotonicS),
      loop::MonotonicS);
  return true;
}

bool SpeechPanel::Say(QString* error) {
  if ((!thread_ || stale_) && !Build(error)) return false;
  thread_->SayNow(text_->text().toStdString());
  status_->setText("saying...");
  poll_->start();
  return true;
}

void SpeechPanel::Poll() {
  if (!thread_) return;
  for (const speech::SpeechReport& r : thread_->TakeReports()) {
    if (r.kind == speech::SpeechReport::Kind::kBegun)
      status_->setText(QString("Saying \"%1\": %2 s of speech, the first sample %3 ms after the "
                               "click")
                           .arg(QString::fromStdString(r.text))
                           .arg(r.audio_s, 0, 'f', 2)
                           .arg(r.latency_ms, 0, 'f', 1));
    if (r.kind == speech::SpeechReport::Kind::kFinished) {
      status_->setText(status_->text().replace("Saying", "Said"));
      poll_->stop();
    }
    if (r.kind == speech::SpeechReport::Kind::kDropped)
      status_->setText(ToneHtml(Tone::kError, QString::fromStdString(r.why)));
  }
  if (!thread_->error().empty())
    status_->setText(ToneHtml(Tone::kError, QString::fromStdString(thread_->error())));
}

QString SpeechPanel::status() const { return status_->text(); }

const speech::Clip* SpeechPanel::last_clip() const {
  // Read only once the thread is idle (the tests wait for the Said status).
  return memory_ && !memory_->clips().empty() ? &memory_->clips().back() : nullptr;
}

}  // namespace lintel
