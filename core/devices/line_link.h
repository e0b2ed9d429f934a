#pragma once
// A transport for line-based request/reply protocols (the galvo/laser board, see
// docs/galvo-laser-protocol.md): write one request line, read one reply line. Every failure is
// a DeviceError whose message starts with the link's name, so the operator knows which cable or
// address to check.
#include <optional>
#include <string>
#include <string_view>

#include "core/devices/camera.h"  // DeviceError

namespace stria::devices {

// Numbers on the wire: plain decimals ("-1.250000"), whatever the process locale is (the GUI
// sets one where the decimal separator is a comma).
std::string formatDecimal(double value, int decimals = 6);
// A finite decimal ("1", "-0.5", "+2.25", "1e-3"); nullopt for anything else, trailing text
// included.
std::optional<double> parseDecimal(std::string_view text);

class LineLink {
 public:
  virtual ~LineLink() = default;
  // "tcp://127.0.0.1:5020", "/dev/ttyUSB0@115200": used at the start of every error message.
  virtual std::string name() const = 0;
  // Discards stale input, writes `line` + "\n" and returns the next non-empty reply line without
  // its line end ("\n" or "\r\n"). Throws DeviceError naming the link on timeout (the whole
  // request, write and read, gets `timeout_ms`), closed connection or write failure, and
  // std::invalid_argument when `line` contains a line break.
  virtual std::string request(const std::string& line, int timeout_ms) = 0;
};

// TCP with TCP_NODELAY (one short line each way per request: no Nagle delay). Connects in the
// constructor; after a failure the next request reconnects first.
class TcpLineLink : public LineLink {
 public:
  TcpLineLink(std::string host, int port, int connect_timeout_ms = 2000);
  ~TcpLineLink() override;
  TcpLineLink(const TcpLineLink&) = delete;
  TcpLineLink& operator=(const TcpLineLink&) = delete;

  std::string name() const override;
  std::string request(const std::string& line, int timeout_ms) override;

 private:
  void connectNow();
  void disconnect();
  std::string host_;
  int port_;
  int connect_timeout_ms_;
  int fd_ = -1;
  std::string pending_;  // bytes read past the last reply line
};

// A serial port (or pty) in raw mode, 8 data bits, no parity, 1 stop bit, no flow control.
class SerialLineLink : public LineLink {
 public:
  // Throws std::invalid_argument for a baud rate outside supportedBauds(), DeviceError naming
  // the path when the device cannot be opened or configured.
  SerialLineLink(std::string device_path, int baud = 115200);
  ~SerialLineLink() override;
  SerialLineLink(const SerialLineLink&) = delete;
  SerialLineLink& operator=(const SerialLineLink&) = delete;

  std::string name() const override;
  std::string request(const std::string& line, int timeout_ms) override;

  static const char* supportedBauds();  // "9600 19200 ... 921600", for messages and help

 private:
  std::string path_;
  int baud_;
  int fd_ = -1;
  std::string pending_;
};

}  // namespace stria::devices
