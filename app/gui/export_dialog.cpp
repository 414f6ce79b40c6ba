#include "app/gui/export_dialog.h"

#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/colours.h"

namespace lintel {

ExportDialog::ExportDialog(const QString& command, const QString& folder, const QString& warning,
                           QWidget* parent)
    : QDialog(parent), command_(command), folder_(folder) {
  setWindowTitle("Run the same configuration headless");
  auto* v = new QVBoxLayout(this);
  // With a warning it does not reproduce the bench: the heading must not say it does.
  v->addWidget(new QLabel(warning.isEmpty() ? "This command reproduces what the bench shows:"
                                            : "This command runs the bench's configuration:",
                          this));
  if (!warning.isEmpty()) {
    auto* warn = new QLabel(warning, this);
    warn->setObjectName("export-warning");
    warn->setWordWrap(true);
    warn->setStyleSheet(ToneStyle(Tone::kError));
    v->addWidget(warn);
  }
  auto* line = new QLineEdit(command, this);
  line->setReadOnly(true);
  line->setMinimumWidth(640);
  v->addWidget(line);
  output_ = new QPlainTextEdit(this);
  output_->setObjectName("export-output");
  output_->setReadOnly(true);
  output_->setFont(QFont("monospace"));
  output_->setPlaceholderText("Run now runs it here, in " + folder + ", and shows what it says");
  output_->setMinimumHeight(160);
  v->addWidget(output_, 1);
  status_ = new QLabel(this);
  v->addWidget(status_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  auto* copy = buttons->addButton("Copy", QDialogButtonBox::ActionRole);
  run_button_ = buttons->addButton("Run now", QDialogButtonBox::ActionRole);
  run_button_->setObjectName("export-run");
  connect(copy, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(command_); });
  connect(run_button_, &QPushButton::clicked, this, [this] {
    if (running())
      run_.terminate();  // the runner finishes the frame in hand and keeps what it wrote
    else
      RunNow();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  v->addWidget(buttons);
  run_.setProcessChannelMode(QProcess::MergedChannels);
  connect(&run_, &QProcess::readyRead, this, [this] {
    output_->moveCursor(QTextCursor::End);
    output_->insertPlainText(QString::fromUtf8(run_.readAll()));
  });
  connect(&run_, &QProcess::finished, this, [this](int code) {
    run_button_->setText("Run now");
    status_->setText(QString("Exit %1%2")
                         .arg(code)
                         .arg(code == 0 ? "; results in " + folder_ + "/results.jsonl"
                                        : QString(" (see above)")));
    emit finished(code);
  });
}

ExportDialog::~ExportDialog() {
  if (running()) {
    run_.terminate();
    run_.waitForFinished(3000);
  }
}

void ExportDialog::RunNow() {
  output_->clear();
  status_->setText("Running...");
  run_button_->setText("Stop");
  run_.setWorkingDirectory(folder_);
  // Exactly the command shown, through a shell, as a user would paste it.
  run_.start("/bin/sh", {"-c", command_});
}

QString ExportDialog::output() const { return output_->toPlainText(); }

}  // namespace lintel
