#pragma once
// Serves a Stria camera (the virtual rig's) as a real GigE Vision camera, through Aravis's
// fake-camera GVCP/GVSP implementation: any GigE Vision client, Stria's Aravis backend among
// them, discovers it, sets its features and streams from it. Each frame the client asks for
// is rendered by `source` at that moment, with the exposure and gain the client set, so it
// shows the current board or object pose, galvo voltage and laser state.
#include <atomic>
#include <memory>
#include <string>

#include "core/devices/camera.h"

namespace stria::devices {

class GigeCameraServer {
 public:
  // `interface`: a network interface name ("lo") or its IPv4 address. GigE Vision's control
  // port (UDP 3956) allows one camera per interface. Throws DeviceError when it cannot serve.
  GigeCameraServer(Camera& source, const std::string& interface = "lo",
                   const std::string& serial = "STRIA-VC");
  ~GigeCameraServer();
  GigeCameraServer(const GigeCameraServer&) = delete;
  GigeCameraServer& operator=(const GigeCameraServer&) = delete;

  // What a client opens: the Aravis device id ("Aravis-Fake-STRIA-VC") and the address.
  std::string deviceId() const;
  std::string address() const;
  uint64_t framesServed() const { return frames_; }
  // The last error of `source` while rendering (the client then gets no frame), empty if none.
  std::string lastError() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<uint64_t> frames_{0};
  friend struct GigeFill;
};

}  // namespace stria::devices
