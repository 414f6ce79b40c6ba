// The parameter panel, generated from the one parameter table: a group per stage, and per
// parameter a slider with a numeric field (or a checkbox / list), its unit, a tooltip with
// its help, thesis and default values, a reset button and a marker when it differs from the
// default. It edits nothing itself: it reports changes, live while a slider is dragged and
// once committed (one slider drag is one commit, for undo).
#pragma once

#include <QHash>
#include <QWidget>

#include "core/params/params.h"

class QCheckBox;
class QComboBox;
class QLineEdit;
class QLabel;

namespace lintel {

struct ParamSpec;

class ParamPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParamPanel(QWidget* parent = nullptr);
  // Shows `params` without emitting anything.
  void SetParams(const DetectorParams& params);
  // Names in the preset list after the built-in ones.
  void SetUserPresets(const QStringList& names);
  QComboBox* preset_box() const { return presets_; }
  // Shows `name` as the current preset (without asking for it to be loaded).
  void SelectPreset(const QString& name);
  // Rows shown by the search box and the "changed only" filter.
  void Filter();
  int visible_rows() const;

 signals:
  void liveChange(const QString& key, double value);  // apply now, no undo step
  void committed(const QString& key, double old_value, double new_value);  // one undo step
  void resetAllRequested();
  void presetRequested(const QString& name);
  void savePresetRequested();

 private:
  struct Row;
  void Build();
  void Emit(Row& row, double value, bool final);
  void Show(Row& row, double value);
  QHash<QString, Row*> rows_;
  QComboBox* presets_ = nullptr;
  QLineEdit* search_ = nullptr;
  QCheckBox* changed_only_ = nullptr;
  DetectorParams shown_;
};

}  // namespace lintel
