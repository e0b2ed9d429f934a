#pragma once
// The board side of the galvo/laser protocol (docs/galvo-laser-protocol.md), backed by any
// Galvo and Laser: the virtual cell serves its in-process rig with it so the real client
// (GalvoLaserController) is exercised end to end, and tests use it as a reference board.
#include <atomic>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/devices/galvo_laser.h"

namespace stria::devices {

// One request line in, one reply line out (no line end). Thread-safe: requests from several
// clients are answered one at a time.
class GalvoLaserProtocol {
 public:
  GalvoLaserProtocol(Galvo& galvo, Laser& laser,
                     std::string id = "Stria virtual galvo/laser board");
  // The reply to `request` ("\r" and surrounding blanks tolerated). A blank line is not a
  // request: the reply is "" and servers send nothing.
  std::string operator()(const std::string& request);
  // Requests answered so far (blank lines not counted): lets tests prove nothing was sent.
  uint64_t requestCount() const { return requests_.load(); }

 private:
  std::string answer(const std::string& request);
  Galvo& galvo_;
  Laser& laser_;
  std::string id_;
  std::mutex mutex_;
  std::atomic<uint64_t> requests_{0};
};

// Serves `protocol` on `fd` (a socket, the master side of a pty, a serial port) until `stop`
// becomes true, the peer closes, or a read/write fails. Checks `stop` at least every 50 ms.
// Does not close `fd`.
void serveLineStream(int fd, GalvoLaserProtocol& protocol, std::atomic<bool>& stop);

// A TCP listener with one thread per client, all serving the same protocol object.
class GalvoLaserTcpServer {
 public:
  // `port` 0 picks a free port (see port()). Throws DeviceError when it cannot listen.
  GalvoLaserTcpServer(GalvoLaserProtocol& protocol, int port,
                      const std::string& bind_address = "127.0.0.1");
  ~GalvoLaserTcpServer();  // stop()
  GalvoLaserTcpServer(const GalvoLaserTcpServer&) = delete;
  GalvoLaserTcpServer& operator=(const GalvoLaserTcpServer&) = delete;

  int port() const { return port_; }
  // Closes the listener and every client connection and joins all threads. Idempotent.
  void stop();

 private:
  struct Client {
    int fd = -1;
    std::atomic<bool> done{false};
    std::thread thread;
  };
  void acceptLoop();
  void reapFinishedClients();
  GalvoLaserProtocol& protocol_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex stop_mutex_;  // stop() from the destructor and from a user thread
  // Touched only by the listener thread, and by stop() once the listener has been joined.
  std::list<std::unique_ptr<Client>> clients_;
  std::thread listener_;
};

}  // namespace stria::devices
