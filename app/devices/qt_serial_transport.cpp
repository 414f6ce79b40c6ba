#include "app/devices/qt_serial_transport.h"

namespace lintel {

std::unique_ptr<QtSerialTransport> QtSerialTransport::Open(const QString& path, int baud,
                                                           std::string* error) {
  std::unique_ptr<QtSerialTransport> t(new QtSerialTransport);
  t->port_.setPortName(path);
  if (!t->port_.open(QIODevice::ReadWrite)) {
    *error = path.toStdString() + ": " + t->port_.errorString().toStdString();
    return nullptr;
  }
  if (!t->port_.setBaudRate(baud) || !t->port_.setDataBits(QSerialPort::Data8) ||
      !t->port_.setParity(QSerialPort::NoParity) || !t->port_.setStopBits(QSerialPort::OneStop) ||
      !t->port_.setFlowControl(QSerialPort::NoFlowControl)) {
    *error = path.toStdString() + ": cannot set " + std::to_string(baud) +
             " baud 8N1: " + t->port_.errorString().toStdString();
    return nullptr;
  }
  t->port_.clear();  // stale bytes from before we opened are not this session's
  return t;
}

void QtSerialTransport::CheckError() {
  const auto e = port_.error();
  if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) {
    port_.clearError();
    return;
  }
  // A resource error is the device going away (an unplugged USB adapter, a closed pty).
  error_ = port_.portName().toStdString() + ": " + port_.errorString().toStdString();
  port_.close();
}

bool QtSerialTransport::Write(std::span<const uint8_t> bytes) {
  if (!port_.isOpen()) return false;
  const qint64 n = port_.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size()));
  if (n != qint64(bytes.size())) {
    CheckError();
    if (error_.empty()) error_ = port_.portName().toStdString() + ": short write";
    return false;
  }
  port_.flush();  // now, not at the next event-loop turn: interlock commands are urgent
  CheckError();
  return port_.isOpen();
}

std::vector<uint8_t> QtSerialTransport::Read(int timeout_ms) {
  std::vector<uint8_t> out;
  if (!port_.isOpen()) return out;
  // Also polls when there is no event loop (timeout 0 only looks).
  if (port_.bytesAvailable() == 0) port_.waitForReadyRead(timeout_ms);
  CheckError();
  if (!port_.isOpen()) return out;
  const QByteArray data = port_.readAll();
  out.assign(reinterpret_cast<const uint8_t*>(data.constData()),
             reinterpret_cast<const uint8_t*>(data.constData()) + data.size());
  return out;
}

bool QtSerialTransport::IsOpen() const { return port_.isOpen(); }

}  // namespace lintel
