// The serial link through Qt SerialPort, behind the core's Transport interface, so the
// controller and glove logic (and their interlocks) are the same over any link.
#pragma once

#include <QSerialPort>
#include <memory>
#include <string>

#include "core/devices/controller.h"

namespace lintel {

class QtSerialTransport : public devices::Transport {
 public:
  // Opens `path` raw, 8N1, no flow control. nullptr with *error when it cannot.
  static std::unique_ptr<QtSerialTransport> Open(const QString& path, int baud, std::string* error);

  bool Write(std::span<const uint8_t> bytes) override;
  std::vector<uint8_t> Read(int timeout_ms) override;
  bool IsOpen() const override;
  std::string error() const override { return error_; }

 private:
  QtSerialTransport() = default;
  void CheckError();
  QSerialPort port_;
  std::string error_;
};

}  // namespace lintel
