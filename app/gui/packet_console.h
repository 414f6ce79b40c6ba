// Every packet sent and received on the controller and glove links, timestamped and
// decoded (hex and meaning), with a filter, pause and save. Line noise and bad packets are
// rows too, marked as problems.
#pragma once

#include <QAbstractTableModel>
#include <QWidget>
#include <deque>

#include "app/devices/device_hub.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace lintel {

struct ConsoleRow {
  double time_s = 0;
  QString link;  // "controller" or "glove"
  bool sent = false;
  QString hex, meaning;
  bool problem = false;
};

class PacketLogModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  static constexpr size_t kMaxRows = 20000;
  using QAbstractTableModel::QAbstractTableModel;
  int rowCount(const QModelIndex& = {}) const override { return int(rows_.size()); }
  int columnCount(const QModelIndex& = {}) const override { return 5; }
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  void Append(std::vector<ConsoleRow> rows);
  void Clear();
  const std::deque<ConsoleRow>& rows() const { return rows_; }

 private:
  std::deque<ConsoleRow> rows_;
};

class PacketConsole : public QWidget {
  Q_OBJECT
 public:
  explicit PacketConsole(DeviceHub* hub, QWidget* parent = nullptr);
  void Collect();  // takes what the links logged since the last call
  bool Save(const QString& path, QString* error) const;  // what the filter shows, atomically
  PacketLogModel* model() { return model_; }
  QSortFilterProxyModel* filtered() { return proxy_; }
  void SetPaused(bool paused);
  void SetFilter(const QString& text);

 private:
  DeviceHub* hub_;
  PacketLogModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* view_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QCheckBox* pause_ = nullptr;
  QLabel* status_ = nullptr;
  uint64_t seen_ctl_ = 0, seen_glv_ = 0;
  size_t missed_while_paused_ = 0;
};

}  // namespace lintel
