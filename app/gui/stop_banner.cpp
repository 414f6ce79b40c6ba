// The STOPPED banner.
#include "app/gui/stop_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "widgets/colours.h"

namespace lintel {

QWidget* MakeStopBanner(const QString& name, const QString& reset_name, const QString& text,
                        QPushButton** reset, QWidget* parent) {
  auto* banner = new QWidget(parent);
  banner->setObjectName(name);
  banner->setStyleSheet("#" + name + " { background: " + ToneColour(Tone::kStop).name() +
                        "; border-radius: 3px; } QLabel { color: white; }");
  auto* h = new QHBoxLayout(banner);
  h->setContentsMargins(8, 4, 8, 4);
  auto* label = new QLabel(text, banner);
  label->setWordWrap(true);
  h->addWidget(label, 1);
  *reset = new QPushButton("Reset", banner);
  (*reset)->setObjectName(reset_name);
  (*reset)->setFocusPolicy(Qt::NoFocus);  // a deliberate click, never a stray Space or Enter
  h->addWidget(*reset);
  banner->hide();
  return banner;
}

}  // namespace lintel
