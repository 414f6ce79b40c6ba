// The red STOPPED banner of a latched emergency stop, with its Reset button (shown by the bench
// and by the devices window, which covers the bench's).
#pragma once

#include <QString>

class QPushButton;
class QWidget;

namespace lintel {

// A hidden banner named `name` saying `text`; its Reset button (named `reset_name`, never
// taking keyboard focus) is returned in *reset.
QWidget* MakeStopBanner(const QString& name, const QString& reset_name, const QString& text,
                        QPushButton** reset, QWidget* parent = nullptr);

}  // namespace lintel
