#include "app/devices/serial_ports.h"

#include <QFileInfo>
#include <QSerialPortInfo>

namespace lintel {

QString PortEntry::Identity() const {
  if (!vid || !pid) return path;
  QString id = QString("usb:%1:%2").arg(*vid, 4, 16, QChar('0')).arg(*pid, 4, 16, QChar('0'));
  if (!serial.isEmpty()) id += ":" + serial;
  return id;
}

QString PortEntry::Label() const {
  QString s = path;
  if (vid && pid) s += QString("  %1:%2").arg(*vid, 4, 16, QChar('0')).arg(*pid, 4, 16, QChar('0'));
  if (!serial.isEmpty()) s += "  SN " + serial;
  const QString what = (manufacturer + " " + description).trimmed();
  if (!what.isEmpty()) s += "  " + what;
  return s;
}

std::vector<PortEntry> ListPorts(const std::vector<QString>& extra) {
  std::vector<PortEntry> out;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    PortEntry e;
    e.path = info.systemLocation();
    if (info.hasVendorIdentifier()) e.vid = info.vendorIdentifier();
    if (info.hasProductIdentifier()) e.pid = info.productIdentifier();
    e.serial = info.serialNumber();
    e.description = info.description();
    e.manufacturer = info.manufacturer();
    out.push_back(e);
  }
  for (const QString& p : extra) {
    if (!QFileInfo::exists(p)) continue;
    if (std::any_of(out.begin(), out.end(), [&](const PortEntry& e) { return e.path == p; }))
      continue;
    PortEntry e;
    e.path = p;
    e.description = "pseudo-terminal";
    out.push_back(e);
  }
  return out;
}

PortResolution ResolvePort(const QString& identity, const std::vector<PortEntry>& ports) {
  PortResolution r;
  if (!identity.startsWith("usb:")) {
    // A path: it is there or not (a simulator's symlink, /dev/ttyS0, a by-id link).
    if (QFileInfo::exists(identity))
      r.path = identity;
    else
      r.message = identity + " is not present";
    return r;
  }
  const QStringList parts = identity.mid(4).split(':');
  bool ok_v = false, ok_p = false;
  const uint16_t vid = uint16_t(parts.value(0).toUInt(&ok_v, 16));
  const uint16_t pid = uint16_t(parts.value(1).toUInt(&ok_p, 16));
  const QString serial = parts.size() > 2 ? parts.mid(2).join(':') : QString();
  if (!ok_v || !ok_p) {
    r.message = identity + " is not usb:VID:PID[:SERIAL]";
    return r;
  }
  std::vector<const PortEntry*> matches;
  for (const auto& e : ports) {
    if (e.vid == vid && e.pid == pid && (serial.isEmpty() || e.serial == serial))
      matches.push_back(&e);
  }
  if (matches.empty()) {
    r.message = "no device " + identity + " is plugged in";
    return r;
  }
  r.path = matches.front()->path;
  if (matches.size() > 1)
    r.message =
        QString("%1 devices match %2; using %3 (remember the serial number to tell them apart)")
            .arg(matches.size())
            .arg(identity, r.path);
  return r;
}

}  // namespace lintel
