#include "core/devices/line_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace stria::devices {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kMaxReplyChars = 4096;  // far above any documented reply; guards a babbling port

int msLeft(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left > 0 ? static_cast<int>(left) : 0;
}

std::string errnoText() { return std::strerror(errno); }

DeviceError linkError(const std::string& name, const std::string& what) {
  return DeviceError(name + ": " + what);
}

void setNonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

// Reads and drops whatever is already waiting (a late reply to an earlier, timed-out request
// would otherwise be taken as the reply to this one). Returns false when the peer has closed.
bool discardPendingInput(int fd) {
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) continue;
    if (n == 0) return false;
    if (errno == EINTR) continue;
    return errno == EAGAIN || errno == EWOULDBLOCK;
  }
}

void writeAll(int fd, const std::string& data, Clock::time_point deadline, bool is_socket,
              const std::string& name, const std::string& request) {
  size_t done = 0;
  while (done < data.size()) {
    // MSG_NOSIGNAL: a closed peer must become an error message, not a SIGPIPE.
    const ssize_t n = is_socket ? ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL)
                                : ::write(fd, data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd, POLLOUT, 0};
      if (::poll(&p, 1, msLeft(deadline)) <= 0)
        throw linkError(name, "timeout: could not send '" + request + "'");
      continue;
    }
    throw linkError(name, "cannot send '" + request + "': " + errnoText());
  }
}

// The next non-empty line from `fd`, "\n" or "\r\n" removed; bytes after it stay in `pending`.
std::string readLine(int fd, std::string& pending, Clock::time_point deadline, int timeout_ms,
                     const std::string& name, const std::string& request) {
  for (;;) {
    size_t eol;
    while ((eol = pending.find('\n')) != std::string::npos) {
      std::string line = pending.substr(0, eol);
      pending.erase(0, eol + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) return line;
    }
    if (pending.size() > kMaxReplyChars)
      throw linkError(name, "reply to '" + request + "' is longer than " +
                                std::to_string(kMaxReplyChars) + " characters without a line end");
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, msLeft(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0)
      throw linkError(name, "timeout: no reply to '" + request + "' within " +
                                std::to_string(timeout_ms) + " ms");
    char buf[512];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      pending.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno == EIO || errno == ECONNRESET) {
      throw linkError(name, "connection closed while waiting for the reply to '" + request + "'");
    } else if (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK) {
      throw linkError(name, "read failed: " + errnoText());
    }
  }
}

void checkRequestLine(const std::string& line) {
  if (line.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument("line link: a request must be one line, got '" + line + "'");
}

}  // namespace

std::string formatDecimal(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

std::optional<double> parseDecimal(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

// ---- TCP ----

TcpLineLink::TcpLineLink(std::string host, int port, int connect_timeout_ms)
    : host_(std::move(host)), port_(port), connect_timeout_ms_(connect_timeout_ms) {
  if (port_ <= 0 || port_ > 65535)
    throw std::invalid_argument("tcp link: port " + std::to_string(port_) + " is not in 1..65535");
  connectNow();
}

TcpLineLink::~TcpLineLink() { disconnect(); }

std::string TcpLineLink::name() const { return "tcp://" + host_ + ":" + std::to_string(port_); }

void TcpLineLink::disconnect() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  pending_.clear();
}

void TcpLineLink::connectNow() {
  disconnect();
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port_);
  if (const int rc = ::getaddrinfo(host_.c_str(), service.c_str(), &hints, &found); rc != 0)
    throw linkError(name(), std::string("cannot resolve host: ") + gai_strerror(rc));
  std::string last_error = "no address";
  const auto deadline = Clock::now() + std::chrono::milliseconds(connect_timeout_ms_);
  for (addrinfo* a = found; a && fd_ < 0; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    setNonBlocking(fd);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc < 0 && errno == EINPROGRESS) {
      // Non-blocking connect, so a dead address costs connect_timeout_ms, not minutes.
      pollfd p{fd, POLLOUT, 0};
      if (::poll(&p, 1, msLeft(deadline)) <= 0) {
        last_error = "timeout: no connection within " + std::to_string(connect_timeout_ms_) + " ms";
        ::close(fd);
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      errno = err;
      rc = err == 0 ? 0 : -1;
    }
    if (rc < 0) {
      last_error = errnoText();
      ::close(fd);
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    fd_ = fd;
  }
  ::freeaddrinfo(found);
  if (fd_ < 0) throw linkError(name(), "cannot connect: " + last_error);
}

std::string TcpLineLink::request(const std::string& line, int timeout_ms) {
  checkRequestLine(line);
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  try {
    if (fd_ < 0 || !discardPendingInput(fd_)) connectNow();  // first use after a failure
    pending_.clear();
    writeAll(fd_, line + "\n", deadline, true, name(), line);
    return readLine(fd_, pending_, deadline, timeout_ms, name(), line);
  } catch (const DeviceError&) {
    disconnect();  // a fresh connection next time: no half-read reply, peer may have restarted
    throw;
  }
}

// ---- serial ----

namespace {

struct BaudCode {
  int baud;
  speed_t code;
};
constexpr BaudCode kBauds[] = {{9600, B9600},     {19200, B19200},   {38400, B38400},
                               {57600, B57600},   {115200, B115200}, {230400, B230400},
                               {460800, B460800}, {921600, B921600}};

}  // namespace

const char* SerialLineLink::supportedBauds() {
  return "9600 19200 38400 57600 115200 230400 460800 921600";
}

SerialLineLink::SerialLineLink(std::string device_path, int baud)
    : path_(std::move(device_path)), baud_(baud) {
  const BaudCode* speed = nullptr;
  for (const auto& b : kBauds)
    if (b.baud == baud) speed = &b;
  if (!speed)
    throw std::invalid_argument("serial " + path_ + ": baud rate " + std::to_string(baud) +
                                " is not supported (use one of " + supportedBauds() + ")");
  fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw linkError(name(), "cannot open the serial device: " + errnoText());
  termios t{};
  if (::tcgetattr(fd_, &t) != 0) {
    const std::string why = errnoText();
    ::close(fd_);
    throw linkError(name(), "not a serial device: " + why);
  }
  ::cfmakeraw(&t);  // no echo, no line editing, no CR/LF translation
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::cfsetispeed(&t, speed->code);
  ::cfsetospeed(&t, speed->code);
  if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
    const std::string why = errnoText();
    ::close(fd_);
    throw linkError(name(), "cannot configure the serial device: " + why);
  }
}

SerialLineLink::~SerialLineLink() {
  if (fd_ >= 0) ::close(fd_);
}

std::string SerialLineLink::name() const { return path_ + "@" + std::to_string(baud_); }

std::string SerialLineLink::request(const std::string& line, int timeout_ms) {
  checkRequestLine(line);
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  ::tcflush(fd_, TCIFLUSH);
  discardPendingInput(fd_);
  pending_.clear();
  writeAll(fd_, line + "\n", deadline, false, name(), line);
  return readLine(fd_, pending_, deadline, timeout_ms, name(), line);
}

}  // namespace stria::devices
