#include "app/gui/packet_console.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

#include "app/gui/controller_panel.h"
#include "core/util/atomic_file.h"
#include "widgets/colours.h"

namespace lintel {

QVariant PacketLogModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || size_t(index.row()) >= rows_.size()) return {};
  const ConsoleRow& r = rows_[size_t(index.row())];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case 0:
        return QString::number(r.time_s, 'f', 3);
      case 1:
        return r.link;
      case 2:
        return r.sent ? QString("sent →") : QString("← received");
      case 3:
        return r.hex;
      case 4:
        return r.meaning;
    }
  }
  if (role == Qt::ForegroundRole && r.problem) return ToneColour(Tone::kError);
  if (role == Qt::FontRole && index.column() == 3) {
    QFont f("monospace");
    f.setStyleHint(QFont::Monospace);
    return f;
  }
  return {};
}

QVariant PacketLogModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  static const char* names[] = {"time (s)", "link", "direction", "bytes", "meaning"};
  return names[section];
}

void PacketLogModel::Append(std::vector<ConsoleRow> rows) {
  if (rows.empty()) return;
  // Drop the oldest first so the console keeps the last kMaxRows.
  const size_t total = rows_.size() + rows.size();
  if (total > kMaxRows) {
    const size_t drop = std::min(rows_.size(), total - kMaxRows);
    beginRemoveRows({}, 0, int(drop) - 1);
    rows_.erase(rows_.begin(), rows_.begin() + long(drop));
    endRemoveRows();
  }
  if (rows.size() > kMaxRows) rows.erase(rows.begin(), rows.end() - long(kMaxRows));
  beginInsertRows({}, int(rows_.size()), int(rows_.size() + rows.size()) - 1);
  for (auto& r : rows) rows_.push_back(std::move(r));
  endInsertRows();
}

void PacketLogModel::Clear() {
  beginResetModel();
  rows_.clear();
  endResetModel();
}

PacketConsole::PacketConsole(DeviceHub* hub, QWidget* parent)
    : QWidget(parent),
      hub_(hub),
      model_(new PacketLogModel(this)),
      proxy_(new QSortFilterProxyModel(this)) {
  proxy_->setSourceModel(model_);
  proxy_->setFilterKeyColumn(-1);  // any column
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  auto* top = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  filter_ = new QLineEdit;
  filter_->setObjectName("packet-filter");
  filter_->setPlaceholderText("Filter: text in any column, e.g. Laser, 81 01, glove, sent, noise");
  filter_->setClearButtonEnabled(true);
  pause_ = new QCheckBox("Pause");
  pause_->setObjectName("packet-pause");
  auto* clear = new QPushButton("Clear");
  auto* save = new QPushButton("Save...");
  status_ = new QLabel;
  bar->addWidget(filter_, 1);
  bar->addWidget(pause_);
  bar->addWidget(clear);
  bar->addWidget(save);
  top->addLayout(bar);
  view_ = new QTableView;
  view_->setObjectName("packet-log");
  view_->setModel(proxy_);
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(20);
  view_->horizontalHeader()->setStretchLastSection(true);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setColumnWidth(0, 80);
  view_->setColumnWidth(1, 80);
  view_->setColumnWidth(2, 90);
  view_->setColumnWidth(3, 110);
  top->addWidget(view_, 1);
  top->addWidget(status_);
  connect(filter_, &QLineEdit::textChanged, this, &PacketConsole::SetFilter);
  connect(pause_, &QCheckBox::toggled, this, &PacketConsole::SetPaused);
  connect(clear, &QPushButton::clicked, model_, &PacketLogModel::Clear);
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save the packet log", "packets.tsv",
                                                      "Tab-separated (*.tsv);;Text (*.txt)");
    QString error;
    if (!path.isEmpty() && !Save(path, &error)) status_->setText(error);
  });
}

void PacketConsole::SetPaused(bool paused) {
  if (pause_->isChecked() != paused) pause_->setChecked(paused);
  if (!paused) missed_while_paused_ = 0;
}

void PacketConsole::SetFilter(const QString& text) {
  if (filter_->text() != text) filter_->setText(text);
  proxy_->setFilterFixedString(text);
}

void PacketConsole::Collect() {
  std::vector<ConsoleRow> rows;
  auto take = [&](const std::deque<devices::PacketLogEntry>& log, uint64_t serial, uint64_t* seen,
                  const QString& link) {
    const uint64_t fresh = std::min<uint64_t>(serial - *seen, log.size());
    *seen = serial;
    for (size_t i = log.size() - fresh; i < log.size(); ++i) {
      const auto& e = log[i];
      ConsoleRow r;
      r.time_s = e.time_s;
      r.link = link;
      r.sent = e.sent;
      r.problem = e.problem;
      r.hex = e.problem && e.garbage_bytes ? QString("(%1 bytes)").arg(e.garbage_bytes)
              : e.problem && e.packet.type && !e.packet.payload
                  ? QString("81 %1 ..").arg(e.packet.type, 2, 16, QChar('0')).toUpper()
                  : HexBytes(e.packet);
      r.meaning = QString::fromStdString(e.text);
      rows.push_back(std::move(r));
    }
  };
  take(hub_->controller().log(), hub_->controller().log_serial(), &seen_ctl_, "controller");
  take(hub_->glove().log(), hub_->glove().log_serial(), &seen_glv_, "glove");
  std::stable_sort(rows.begin(), rows.end(),
                   [](const ConsoleRow& a, const ConsoleRow& b) { return a.time_s < b.time_s; });
  if (pause_->isChecked()) {
    missed_while_paused_ += rows.size();
  } else {
    model_->Append(std::move(rows));
    view_->scrollToBottom();
  }
  // The console keeps the newest kMaxRows (about 80 s of the controller at 250 packets/s);
  // say so, so a user who scrolls back for an older packet knows why it is gone.
  status_->setText(QString("%1 rows (the newest %4 are kept; Save... writes them), %2 shown%3")
                       .arg(model_->rowCount())
                       .arg(proxy_->rowCount())
                       .arg(pause_->isChecked()
                                ? QString(", paused: %1 not shown").arg(missed_while_paused_)
                                : QString())
                       .arg(qulonglong(PacketLogModel::kMaxRows)));
}

bool PacketConsole::Save(const QString& path, QString* error) const {
  std::string text = "time_s\tlink\tdirection\tbytes\tmeaning\n";
  for (int i = 0; i < proxy_->rowCount(); ++i) {
    const ConsoleRow& r = model_->rows()[size_t(proxy_->mapToSource(proxy_->index(i, 0)).row())];
    text += QString("%1\t%2\t%3\t%4\t%5\n")
                .arg(r.time_s, 0, 'f', 3)
                .arg(r.link, r.sent ? "sent" : "received", r.hex, r.meaning)
                .toStdString();
  }
  std::string e;
  if (!WriteFileAtomically(path.toStdString(), text, &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  return true;
}

}  // namespace lintel
