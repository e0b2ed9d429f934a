#include "core/devices/galvo_laser_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/devices/camera.h"
#include "core/devices/line_link.h"

namespace stria::devices {
namespace {

constexpr size_t kMaxRequestChars = 256;  // the documented limit on a request line
constexpr int kStopCheckMs = 50;

std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// An error reply; the text is kept on one line whatever the exception said.
std::string err(int code, std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return "ERR " + std::to_string(code) + " " + text;
}

enum ErrCode { kUnknownCommand = 1, kBadArgument = 2, kOutOfRange = 3, kBusy = 4, kFault = 5 };

}  // namespace

GalvoLaserProtocol::GalvoLaserProtocol(Galvo& galvo, Laser& laser, std::string id)
    : galvo_(galvo), laser_(laser), id_(std::move(id)) {}

std::string GalvoLaserProtocol::operator()(const std::string& request) {
  if (request.find_first_not_of(" \t\r\n") == std::string::npos) return "";
  ++requests_;
  std::lock_guard lock(mutex_);
  try {
    return answer(request);
  } catch (const std::out_of_range& e) {
    return err(kOutOfRange, e.what());
  } catch (const std::exception& e) {
    return err(kFault, e.what());  // the device below refused or failed
  }
}

std::string GalvoLaserProtocol::answer(const std::string& request) {
  const std::vector<std::string> words = splitWords(request);
  const std::string command = upper(words[0]);
  const size_t args = words.size() - 1;
  const auto wantArgs = [&](size_t n) -> std::string {
    if (args == n) return "";
    return err(kBadArgument, command + (n == 0 ? " takes no argument" : " takes one argument"));
  };
  const auto number = [&](double& value) -> std::string {
    if (std::string e = wantArgs(1); !e.empty()) return e;
    const auto parsed = parseDecimal(words[1]);
    if (!parsed) return err(kBadArgument, command + ": '" + words[1] + "' is not a number");
    value = *parsed;
    return "";
  };

  if (command == "ID?") {
    if (std::string e = wantArgs(0); !e.empty()) return e;
    return "OK " + id_;
  }
  if (command == "VOLT") {
    double v = 0;
    if (std::string e = number(v); !e.empty()) return e;
    const auto [lo, hi] = galvo_.voltageRange();
    if (!(v >= lo && v <= hi))
      return err(kOutOfRange, "VOLT " + formatDecimal(v) + " is outside [" + formatDecimal(lo) +
                                  ", " + formatDecimal(hi) + "] V");
    galvo_.setVoltage(v);  // returns once the mirror has settled
    return "OK";
  }
  if (command == "VOLT?") {
    if (std::string e = wantArgs(0); !e.empty()) return e;
    return "OK " + formatDecimal(galvo_.voltage());
  }
  if (command == "LASER") {
    if (std::string e = wantArgs(1); !e.empty()) return e;
    const std::string state = upper(words[1]);
    if (state != "ON" && state != "OFF")
      return err(kBadArgument, "LASER takes ON or OFF, not '" + words[1] + "'");
    laser_.setOn(state == "ON");
    return "OK";
  }
  if (command == "LASER?") {
    if (std::string e = wantArgs(0); !e.empty()) return e;
    return laser_.isOn() ? "OK ON" : "OK OFF";
  }
  if (command == "POWER") {
    double p = 0;
    if (std::string e = number(p); !e.empty()) return e;
    if (!(p >= 0 && p <= 1))
      return err(kOutOfRange, "POWER " + formatDecimal(p) + " is outside [0, 1]");
    laser_.setPower(p);
    return "OK";
  }
  if (command == "POWER?") {
    if (std::string e = wantArgs(0); !e.empty()) return e;
    return "OK " + formatDecimal(laser_.power());
  }
  if (command == "RANGE?") {
    if (std::string e = wantArgs(0); !e.empty()) return e;
    const auto [lo, hi] = galvo_.voltageRange();
    return "OK " + formatDecimal(lo) + " " + formatDecimal(hi);
  }
  if (command == "STATUS?") {
    if (std::string e = wantArgs(0); !e.empty()) return e;
    // settled=1 always: VOLT is acknowledged only after the backing galvo has settled.
    return "OK volt=" + formatDecimal(galvo_.voltage()) +
           " laser=" + (laser_.isOn() ? "ON" : "OFF") + " power=" + formatDecimal(laser_.power()) +
           " settled=1";
  }
  (void)kBusy;  // documented for real boards; this one answers every request in turn
  return err(kUnknownCommand, "unknown command '" + words[0] + "'");
}

// ---- serving a stream ----

namespace {

bool writeReply(int fd, const std::string& reply, std::atomic<bool>& stop) {
  const std::string data = reply + "\n";
  size_t done = 0;
  bool is_socket = true;
  while (done < data.size()) {
    ssize_t n = is_socket ? ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL) : -1;
    if (n < 0 && is_socket && errno == ENOTSOCK) {
      is_socket = false;  // a pty or serial port: plain write (no SIGPIPE there)
      continue;
    }
    if (!is_socket) n = ::write(fd, data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      if (stop) return false;
      pollfd p{fd, POLLOUT, 0};
      ::poll(&p, 1, kStopCheckMs);
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

void serveLineStream(int fd, GalvoLaserProtocol& protocol, std::atomic<bool>& stop) {
  std::string buffer;
  bool overlong = false;  // dropping the rest of a too long line, answered at its end
  while (!stop) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, kStopCheckMs);
    if (ready < 0 && errno != EINTR) return;
    if (ready <= 0) continue;
    char chunk[512];
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n == 0) return;  // peer closed
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      return;  // EIO: the other side of a pty closed; anything else: the link is gone
    }
    buffer.append(chunk, static_cast<size_t>(n));
    size_t eol;
    while ((eol = buffer.find('\n')) != std::string::npos) {
      const std::string line = buffer.substr(0, eol);
      buffer.erase(0, eol + 1);
      std::string reply;
      if (overlong || line.size() > kMaxRequestChars) {
        overlong = false;
        reply = err(kBadArgument,
                    "request longer than " + std::to_string(kMaxRequestChars) + " characters");
      } else {
        reply = protocol(line);
      }
      if (!reply.empty() && !writeReply(fd, reply, stop)) return;
    }
    if (buffer.size() > kMaxRequestChars) {
      overlong = true;
      buffer.clear();
    }
  }
}

// ---- TCP server ----

GalvoLaserTcpServer::GalvoLaserTcpServer(GalvoLaserProtocol& protocol, int port,
                                         const std::string& bind_address)
    : protocol_(protocol) {
  const std::string where = bind_address + ":" + std::to_string(port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (port < 0 || port > 65535 || ::inet_pton(AF_INET, bind_address.c_str(), &addr.sin_addr) != 1)
    throw std::invalid_argument("galvo/laser server: cannot listen on '" + where +
                                "': need an IPv4 address and a port in 0..65535");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0)
    throw DeviceError("galvo/laser server: socket: " + std::string(strerror(errno)));
  int one = 1;
  // SO_REUSEADDR: a restarted server gets its port back despite connections in TIME_WAIT.
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, 8) != 0) {
    const std::string why = strerror(errno);
    ::close(listen_fd_);
    throw DeviceError("galvo/laser server: cannot listen on " + where + ": " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  listener_ = std::thread([this] { acceptLoop(); });
}

GalvoLaserTcpServer::~GalvoLaserTcpServer() { stop(); }

void GalvoLaserTcpServer::acceptLoop() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, kStopCheckMs) <= 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    reapFinishedClients();
    auto client = std::make_unique<Client>();
    Client* c = client.get();
    c->fd = fd;
    c->thread = std::thread([this, c] {
      serveLineStream(c->fd, protocol_, stop_);
      ::close(c->fd);  // the client thread owns its connection
      c->done = true;
    });
    clients_.push_back(std::move(client));
  }
}

void GalvoLaserTcpServer::reapFinishedClients() {
  for (auto it = clients_.begin(); it != clients_.end();) {
    if ((*it)->done) {
      (*it)->thread.join();
      it = clients_.erase(it);
    } else {
      ++it;
    }
  }
}

void GalvoLaserTcpServer::stop() {
  std::lock_guard lock(stop_mutex_);
  stop_ = true;
  if (listener_.joinable()) listener_.join();
  for (auto& c : clients_)
    if (c->thread.joinable()) c->thread.join();  // each exits within one stop check
  clients_.clear();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
}

}  // namespace stria::devices
