#include "app/gui/port_picker.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QToolButton>

#include "widgets/colours.h"

namespace lintel {

PortPicker::PortPicker(DeviceHub* hub, bool controller, QWidget* parent)
    : QWidget(parent), hub_(hub), controller_(controller) {
  const QString what = controller ? "controller" : "glove";
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  port_ = new QComboBox;
  port_->setEditable(true);  // a path typed by hand: /dev/ttyS0, a simulator's pty
  port_->setObjectName("port:" + what);
  port_->setMinimumContentsLength(28);
  port_->setToolTip(
      "Ports by USB VID:PID and serial number; the choice is remembered by them, "
      "so the device is found again under any /dev name. Type a path for other ports.");
  auto* refresh = new QToolButton;
  refresh->setText("Refresh");
  baud_ = new QComboBox;
  baud_->setObjectName("baud:" + what);
  for (int b : devices::kBaudRates) baud_->addItem(QString::number(b), b);
  baud_->setCurrentText("115200");
  connect_ = new QPushButton("Connect");
  connect_->setObjectName("connect:" + what);
  status_ = new QLabel;
  status_->setObjectName("status:" + what);
  status_->setWordWrap(true);
  grid->addWidget(new QLabel("Port"), 0, 0);
  grid->addWidget(port_, 0, 1);
  grid->addWidget(refresh, 0, 2);
  grid->addWidget(new QLabel("Baud"), 0, 3);
  grid->addWidget(baud_, 0, 4);
  grid->addWidget(connect_, 0, 5);
  grid->addWidget(status_, 1, 0, 1, 6);
  grid->setColumnStretch(1, 1);
  connect(refresh, &QToolButton::clicked, this, &PortPicker::Refresh);
  connect(connect_, &QPushButton::clicked, this, [this] {
    const auto& link = controller_ ? hub_->controller_link() : hub_->glove_link();
    if (link.status == LinkStatus::kOff)
      emit connectRequested(choice());
    else
      emit disconnectRequested();
  });
  connect(hub_, &DeviceHub::statusChanged, this, &PortPicker::UpdateStatus);
  Refresh();
  UpdateStatus();
}

void PortPicker::Refresh() {
  const QString keep = port_->currentData().toString().isEmpty() ? port_->currentText()
                                                                 : port_->currentData().toString();
  port_->clear();
  for (const PortEntry& e : ListPorts(hub_->extra_ports())) port_->addItem(e.Label(), e.Identity());
  if (!keep.isEmpty()) SetChoice({keep.toStdString(), baud_->currentData().toInt()});
}

void PortPicker::SetChoice(const devices::PortChoice& c) {
  const QString id = QString::fromStdString(c.port);
  int i = port_->findData(id);
  if (i < 0) {
    port_->addItem(id + "  (not present now)", id);
    i = port_->count() - 1;
  }
  port_->setCurrentIndex(i);
  const int b = baud_->findData(c.baud);
  if (b >= 0) baud_->setCurrentIndex(b);
}

devices::PortChoice PortPicker::choice() const {
  // The item's identity when one is selected, the typed text otherwise.
  QString id = port_->currentData().toString();
  if (id.isEmpty() || port_->currentText() != port_->itemText(port_->currentIndex()))
    id = port_->currentText().trimmed();
  return {id.toStdString(), baud_->currentData().toInt()};
}

void PortPicker::UpdateStatus() {
  const auto& link = controller_ ? hub_->controller_link() : hub_->glove_link();
  QString text = LinkStatusName(link.status);
  if (link.status == LinkStatus::kConnected) text += " on " + link.path;
  if (link.reconnects) text += QString(" (reconnected %1x)").arg(link.reconnects);
  if (!link.message.isEmpty()) text += ": " + link.message;
  status_->setText(text);
  status_->setStyleSheet(link.status == LinkStatus::kConnected ? ToneStyle(Tone::kOk)
                         : link.status == LinkStatus::kOff     ? QString()
                                                               : ToneStyle(Tone::kError));
  connect_->setText(link.status == LinkStatus::kOff ? "Connect" : "Disconnect");
  port_->setEnabled(link.status == LinkStatus::kOff);
  baud_->setEnabled(link.status == LinkStatus::kOff);
}

}  // namespace lintel
