#pragma once
// The galvo (a mirror driven by a command voltage through a DAC) and the line laser. Limits are
// enforced here, on our side, before anything is sent to the hardware.
#include <string>
#include <utility>

namespace stria::devices {

class Galvo {
 public:
  virtual ~Galvo() = default;
  virtual std::string description() const = 0;
  virtual std::pair<double, double> voltageRange() const = 0;
  // Commands `volts` and waits until the mirror has settled. Throws std::out_of_range naming the
  // range when `volts` is outside voltageRange(); nothing is sent then.
  virtual void setVoltage(double volts) = 0;
  virtual double voltage() const = 0;  // the last commanded (or read back) voltage
};

class Laser {
 public:
  virtual ~Laser() = default;
  virtual std::string description() const = 0;
  virtual void setOn(bool on) = 0;
  virtual bool isOn() const = 0;
  virtual void setPower(double fraction) = 0;  // 0..1; throws std::out_of_range otherwise
  virtual double power() const = 0;
};

// Throws std::out_of_range("galvo: V = 6.000 V is outside the range [-5, 5] V") when needed.
void checkVoltage(double volts, const std::pair<double, double>& range);

}  // namespace stria::devices
