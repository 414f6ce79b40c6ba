// Speech on the bench: whether the chair speaks, in which language and voice, how fast and
// how loud (the notify.* parameters: the same values as the parameter panel's, changed with
// one undo step each), and a Say button that speaks a phrase from the table, or any text,
// through the machine's sound output exactly as the runner would.
#pragma once

#include <QWidget>
#include <memory>

#include "core/params/params.h"
#include "core/speech/speaker.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QTimer;

namespace lintel {

class SpeechPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SpeechPanel(QWidget* parent = nullptr);
  ~SpeechPanel() override;

  void SetParams(const NotifyParams& p);  // shows them (no signal)
  // Says the phrase box's text with the current voice; false with *error (no voice).
  bool Say(QString* error = nullptr);
  QLineEdit* phrase_box() { return text_; }
  QString status() const;
  // What the last Say played (its samples, for the tests and the status line).
  const speech::Clip* last_clip() const;

 signals:
  void paramChanged(const QString& key, double value);

 private:
  void Connect();
  void Poll();
  bool Build(QString* error);
  NotifyParams params_;
  QCheckBox* on_ = nullptr;
  QComboBox* language_ = nullptr;
  QComboBox* voice_ = nullptr;
  QSlider* rate_ = nullptr;
  QSlider* volume_ = nullptr;
  QLabel* rate_label_ = nullptr;
  QLabel* volume_label_ = nullptr;
  QComboBox* samples_ = nullptr;
  QLineEdit* text_ = nullptr;
  QPushButton* say_ = nullptr;
  QLabel* output_ = nullptr;
  QLabel* status_ = nullptr;
  QTimer* poll_ = nullptr;
  // The channel the Say button uses, made again when the voice settings change.
  std::unique_ptr<speech::SpeechThread> thread_;
  speech::MemoryOut* memory_ = nullptr;  // owned by the thread's channel
  bool stale_ = true;                    // the voice settings changed since it was made
};

}  // namespace lintel
