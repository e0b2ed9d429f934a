#include "core/devices/galvo_laser_controller.h"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace stria::devices {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

const char* errMeaning(int code) {
  switch (code) {
    case 1:
      return "unknown command";
    case 2:
      return "bad argument";
    case 3:
      return "out of range";
    case 4:
      return "busy";
    case 5:
      return "hardware fault";
    default:
      return "unknown error code";
  }
}

}  // namespace

void GalvoLaserControllerOptions::check() const {
  if (timeout_ms <= 0)
    throw std::invalid_argument("galvo/laser controller: timeout_ms must be > 0");
  if (retries < 0) throw std::invalid_argument("galvo/laser controller: retries must be >= 0");
  if (!(settle_ms >= 0))
    throw std::invalid_argument("galvo/laser controller: settle_ms must be >= 0");
  if (!(voltage_range.first < voltage_range.second))
    throw std::invalid_argument("galvo/laser controller: voltage_range must have min < max");
}

// ---- the Galvo and Laser interfaces over the controller ----

class GalvoLaserController::GalvoAdapter : public Galvo {
 public:
  explicit GalvoAdapter(GalvoLaserController& c) : c_(c) {}
  std::string description() const override {
    return "galvo on " + c_.portName() + " (" + c_.boardId() + ")";
  }
  std::pair<double, double> voltageRange() const override { return c_.voltageRange(); }
  void setVoltage(double volts) override {
    checkVoltage(volts, c_.voltageRange());  // before anything goes on the wire
    c_.request("VOLT " + formatDecimal(volts));
    {
      std::lock_guard lock(c_.mutex_);
      c_.voltage_ = volts;
    }
    // The board acknowledges once the DAC is written; the mirror needs settle_ms more.
    if (c_.options_.settle_ms > 0)
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(c_.options_.settle_ms));
  }
  double voltage() const override {
    std::lock_guard lock(c_.mutex_);
    return c_.voltage_;
  }

 private:
  GalvoLaserController& c_;
};

class GalvoLaserController::LaserAdapter : public Laser {
 public:
  explicit LaserAdapter(GalvoLaserController& c) : c_(c) {}
  std::string description() const override {
    return "laser on " + c_.portName() + " (" + c_.boardId() + ")";
  }
  void setOn(bool on) override {
    c_.request(on ? "LASER ON" : "LASER OFF");
    std::lock_guard lock(c_.mutex_);
    c_.laser_on_ = on;
  }
  bool isOn() const override {
    std::lock_guard lock(c_.mutex_);
    return c_.laser_on_;
  }
  void setPower(double fraction) override {
    if (!(fraction >= 0 && fraction <= 1))
      throw std::out_of_range("laser: power " + formatDecimal(fraction, 3) +
                              " is outside [0, 1]; nothing was sent");
    c_.request("POWER " + formatDecimal(fraction));
    std::lock_guard lock(c_.mutex_);
    c_.power_ = fraction;
  }
  double power() const override {
    std::lock_guard lock(c_.mutex_);
    return c_.power_;
  }

 private:
  GalvoLaserController& c_;
};

// ---- the controller ----

GalvoLaserController::GalvoLaserController(std::unique_ptr<LineLink> link,
                                           GalvoLaserControllerOptions options)
    : link_(std::move(link)), options_(options) {
  if (!link_) throw std::invalid_argument("galvo/laser controller: no link");
  options_.check();
  id_ = request("ID?");
  const std::string range = request("RANGE?");
  std::istringstream in(range);
  std::string lo_text, hi_text, extra;
  in >> lo_text >> hi_text;
  const auto lo = parseDecimal(lo_text), hi = parseDecimal(hi_text);
  if (!lo || !hi || (in >> extra) || !(*lo < *hi))
    throw DeviceError(deviceError("RANGE?", "unexpected reply 'OK " + range + "'"));
  range_ = {std::max(*lo, options_.voltage_range.first),
            std::min(*hi, options_.voltage_range.second)};
  if (!(range_.first < range_.second))
    throw DeviceError(deviceError(
        "RANGE?", "the board's range [" + lo_text + ", " + hi_text + "] V does not overlap [" +
                      formatDecimal(options_.voltage_range.first, 3) + ", " +
                      formatDecimal(options_.voltage_range.second, 3) + "] V of the options"));
  voltage_ = readVoltage();
  const std::string laser = request("LASER?");
  if (laser != "ON" && laser != "OFF")
    throw DeviceError(deviceError("LASER?", "unexpected reply 'OK " + laser + "'"));
  laser_on_ = laser == "ON";
  power_ = requestNumber("POWER?");
  galvo_ = std::make_unique<GalvoAdapter>(*this);
  laser_ = std::make_unique<LaserAdapter>(*this);
}

GalvoLaserController::~GalvoLaserController() = default;

Galvo& GalvoLaserController::galvo() { return *galvo_; }
Laser& GalvoLaserController::laser() { return *laser_; }
std::string GalvoLaserController::portName() const { return link_->name(); }
const std::string& GalvoLaserController::boardId() const { return id_; }
std::pair<double, double> GalvoLaserController::voltageRange() const { return range_; }

std::string GalvoLaserController::deviceError(const std::string& command,
                                              const std::string& what) const {
  return "galvo/laser board " + link_->name() + ": '" + command + "': " + what;
}

std::string GalvoLaserController::request(const std::string& command) {
  std::string reply;
  {
    std::lock_guard lock(mutex_);
    for (int attempt = 0;; ++attempt) {
      try {
        reply = link_->request(command, options_.timeout_ms);
        break;
      } catch (const DeviceError& e) {
        // Every command is idempotent (absolute values, queries), so repeating one is safe.
        if (attempt >= options_.retries)
          throw DeviceError("galvo/laser board " + std::string(e.what()) + " (gave up after " +
                            std::to_string(attempt + 1) + " attempts)");
      }
    }
  }
  if (reply == "OK") return "";
  if (reply.rfind("OK ", 0) == 0) return trim(reply.substr(3));
  if (reply.rfind("ERR ", 0) == 0) {
    std::istringstream in(reply.substr(4));
    int code = 0;
    in >> code;
    std::string text;
    std::getline(in, text);
    throw DeviceError(deviceError(command, "refused with ERR " + std::to_string(code) + " (" +
                                               errMeaning(code) + "): " + trim(text)));
  }
  throw DeviceError(deviceError(command, "unexpected reply '" + reply + "'"));
}

double GalvoLaserController::requestNumber(const std::string& command) {
  const std::string text = request(command);
  const auto value = parseDecimal(text);
  if (!value) throw DeviceError(deviceError(command, "unexpected reply 'OK " + text + "'"));
  return *value;
}

double GalvoLaserController::readVoltage() {
  const double v = requestNumber("VOLT?");
  std::lock_guard lock(mutex_);
  voltage_ = v;
  return v;
}

GalvoLaserStatus GalvoLaserController::status() {
  const std::string text = request("STATUS?");
  GalvoLaserStatus s;
  std::istringstream in(text);
  bool have_volt = false, have_laser = false;
  for (std::string pair; in >> pair;) {
    const size_t eq = pair.find('=');
    if (eq == std::string::npos) continue;  // tolerate extra words from newer firmware
    const std::string key = pair.substr(0, eq), value = pair.substr(eq + 1);
    if (key == "volt" && parseDecimal(value)) {
      s.volt = *parseDecimal(value);
      have_volt = true;
    } else if (key == "laser") {
      s.laser_on = value == "ON";
      have_laser = value == "ON" || value == "OFF";
    } else if (key == "power" && parseDecimal(value)) {
      s.power = *parseDecimal(value);
    } else if (key == "settled") {
      s.settled = value == "1";
    }
  }
  if (!have_volt || !have_laser)
    throw DeviceError(deviceError("STATUS?", "reply lacks volt= or laser=: 'OK " + text + "'"));
  return s;
}

// ---- URLs ----

std::unique_ptr<LineLink> openLineLink(const std::string& url, int connect_timeout_ms) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("device URL '" + url + "': " + why +
                                 " (use tcp://host:port, serial:///dev/ttyUSB0?baud=115200 or "
                                 "a /dev path)");
  };
  const auto toInt = [&](const std::string& text, const char* what) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
        text.size() > 7)
      throw bad(std::string("bad ") + what + " '" + text + "'");
    return std::stoi(text);
  };
  if (url.rfind("tcp://", 0) == 0) {
    std::string rest = url.substr(6), host, port = "5020";
    if (!rest.empty() && rest.back() == '/') rest.pop_back();
    if (!rest.empty() && rest.front() == '[') {  // [IPv6]:port
      const size_t close = rest.find(']');
      if (close == std::string::npos) throw bad("unclosed '['");
      host = rest.substr(1, close - 1);
      if (close + 1 < rest.size()) {
        if (rest[close + 1] != ':') throw bad("expected ':' after ']'");
        port = rest.substr(close + 2);
      }
    } else {
      const size_t colon = rest.find(':');
      host = rest.substr(0, colon);
      if (colon != std::string::npos) port = rest.substr(colon + 1);
    }
    if (host.empty()) throw bad("no host");
    return std::make_unique<TcpLineLink>(host, toInt(port, "port"), connect_timeout_ms);
  }
  std::string path = url;
  int baud = 115200;
  if (url.rfind("serial://", 0) == 0) {
    path = url.substr(9);
    const size_t q = path.find('?');
    if (q != std::string::npos) {
      const std::string query = path.substr(q + 1);
      path.erase(q);
      if (query.rfind("baud=", 0) != 0) throw bad("the only serial option is baud=");
      baud = toInt(query.substr(5), "baud rate");
    }
  } else if (url.empty() || url.front() != '/') {
    throw bad("unknown kind of link");
  }
  if (path.empty() || path.front() != '/') throw bad("the serial device must be an absolute path");
  return std::make_unique<SerialLineLink>(path, baud);
}

}  // namespace stria::devices
