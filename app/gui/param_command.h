// One undoable parameter change. The change is already applied when the command is pushed
// (live while dragging), so the first redo() only records it.
#pragma once

#include <QUndoCommand>
#include <functional>

namespace lintel {

class ParamCommand : public QUndoCommand {
 public:
  ParamCommand(QString key, double old_value, double new_value,
               std::function<void(const QString&, double)> apply)
      : key_(std::move(key)), old_(old_value), new_(new_value), apply_(std::move(apply)) {
    setText(key_ + " = " + QString::number(new_value));
  }
  void undo() override { apply_(key_, old_); }
  void redo() override {
    if (first_) {
      first_ = false;
      return;
    }
    apply_(key_, new_);
  }

 private:
  QString key_;
  double old_, new_;
  std::function<void(const QString&, double)> apply_;
  bool first_ = true;
};

// A whole parameter set at once (preset, reset all, config file).
template <typename Params>
class ParamsCommand : public QUndoCommand {
 public:
  ParamsCommand(const QString& text, Params old_params, Params new_params,
                std::function<void(const Params&)> apply)
      : old_(old_params), new_(new_params), apply_(std::move(apply)) {
    setText(text);
  }
  void undo() override { apply_(old_); }
  void redo() override { apply_(new_); }

 private:
  Params old_, new_;
  std::function<void(const Params&)> apply_;
};

}  // namespace lintel
