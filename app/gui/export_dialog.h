// File > Export for headless: the command that reproduces the bench, to copy, or to run now
// (in the exported config's folder, where its results.jsonl lands) with its output shown.
#pragma once

#include <QDialog>
#include <QProcess>

class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace lintel {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  // `warning`: why the bench is not reproducible as it stands ("" none).
  ExportDialog(const QString& command, const QString& folder, const QString& warning,
               QWidget* parent = nullptr);
  ~ExportDialog() override;
  void RunNow();
  bool running() const { return run_.state() != QProcess::NotRunning; }
  QString output() const;

 signals:
  void finished(int exit_code);

 private:
  QString command_, folder_;
  QProcess run_;
  QPlainTextEdit* output_ = nullptr;
  QPushButton* run_button_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace lintel
