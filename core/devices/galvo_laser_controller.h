#pragma once
// The real galvo + laser backend: Stria's side of the DAC board protocol
// (docs/galvo-laser-protocol.md) over any LineLink (TCP or serial), exposed as the Galvo and
// Laser interfaces every operation uses.
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "core/devices/galvo_laser.h"
#include "core/devices/line_link.h"

namespace stria::devices {

struct GalvoLaserControllerOptions {
  int timeout_ms = 500;  // per attempt, write + reply
  int retries = 2;  // extra attempts after a timeout or lost link (every command is idempotent)
  double settle_ms = 0;  // wait after VOLT is acknowledged, before setVoltage() returns
  // Stria's own limits; the range used is their intersection with the board's RANGE? reply.
  std::pair<double, double> voltage_range{-10.0, 10.0};
  void check() const;  // throws std::invalid_argument naming the bad option
};

// What STATUS? reports.
struct GalvoLaserStatus {
  double volt = 0;
  bool laser_on = false;
  double power = 0;
  bool settled = false;
};

class GalvoLaserController {
 public:
  // Asks the board for ID?, RANGE?, VOLT?, LASER? and POWER?; throws DeviceError when it does
  // not answer or when its range does not overlap options.voltage_range.
  explicit GalvoLaserController(std::unique_ptr<LineLink> link,
                                GalvoLaserControllerOptions options = {});
  ~GalvoLaserController();
  GalvoLaserController(const GalvoLaserController&) = delete;
  GalvoLaserController& operator=(const GalvoLaserController&) = delete;

  Galvo& galvo();
  Laser& laser();

  std::string portName() const;                    // the link's name, e.g. "tcp://127.0.0.1:5020"
  const std::string& boardId() const;              // the text of the ID? reply
  std::pair<double, double> voltageRange() const;  // the intersection (see options)

  // One request with the retries; returns what follows "OK" (trimmed, may be empty). An ERR
  // reply becomes a DeviceError with the port, the command, the code and the text.
  std::string request(const std::string& command);
  double readVoltage();  // VOLT? (the voltage the board applies now)
  GalvoLaserStatus status();

 private:
  class GalvoAdapter;
  class LaserAdapter;
  double requestNumber(const std::string& command);
  std::string deviceError(const std::string& command, const std::string& what) const;

  std::unique_ptr<LineLink> link_;
  GalvoLaserControllerOptions options_;
  mutable std::mutex mutex_;  // one request on the wire at a time; guards the cached state
  std::string id_;
  std::pair<double, double> range_;
  double voltage_ = 0;  // last acknowledged (or read back)
  bool laser_on_ = false;
  double power_ = 0;
  std::unique_ptr<GalvoAdapter> galvo_;
  std::unique_ptr<LaserAdapter> laser_;
};

// A link from a URL: "tcp://host:port" (port 5020 when left out), "serial:///dev/ttyUSB0" with
// an optional "?baud=115200", or a bare "/dev/..." path (115200 baud). Throws
// std::invalid_argument for anything else, DeviceError when the port cannot be opened.
std::unique_ptr<LineLink> openLineLink(const std::string& url, int connect_timeout_ms = 2000);

}  // namespace stria::devices
