#include "core/devices/ur_rtde.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace stria::devices::ur {

using Clock = std::chrono::steady_clock;

// ---- byte codec ---------------------------------------------------------------------------------

ByteWriter& ByteWriter::u8(uint8_t v) {
  bytes_.push_back(static_cast<char>(v));
  return *this;
}
ByteWriter& ByteWriter::u16(uint16_t v) { return u8(static_cast<uint8_t>(v >> 8)).u8(v & 0xff); }
ByteWriter& ByteWriter::u32(uint32_t v) {
  return u16(static_cast<uint16_t>(v >> 16)).u16(static_cast<uint16_t>(v & 0xffff));
}
ByteWriter& ByteWriter::u64(uint64_t v) {
  return u32(static_cast<uint32_t>(v >> 32)).u32(static_cast<uint32_t>(v & 0xffffffffu));
}
ByteWriter& ByteWriter::f32(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return u32(bits);
}
ByteWriter& ByteWriter::f64(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return u64(bits);
}
ByteWriter& ByteWriter::raw(const std::string& bytes) {
  bytes_ += bytes;
  return *this;
}

const uint8_t* ByteReader::take(size_t n) {
  if (n > remaining()) {
    std::ostringstream m;
    m << what_ << ": message truncated (needs " << n << " more bytes at offset " << pos_ << ", "
      << remaining() << " left)";
    throw std::runtime_error(m.str());
  }
  const auto* p = reinterpret_cast<const uint8_t*>(bytes_.data()) + pos_;
  pos_ += n;
  return p;
}
uint8_t ByteReader::u8() { return *take(1); }
uint16_t ByteReader::u16() {
  const uint8_t* p = take(2);
  return static_cast<uint16_t>((p[0] << 8) | p[1]);
}
uint32_t ByteReader::u32() {
  const uint8_t* p = take(4);
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}
uint64_t ByteReader::u64() {
  const uint64_t hi = u32();
  return (hi << 32) | u32();
}
float ByteReader::f32() {
  const uint32_t bits = u32();
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
double ByteReader::f64() {
  const uint64_t bits = u64();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
std::string ByteReader::raw(size_t n) {
  const uint8_t* p = take(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

// ---- TCP ----------------------------------------------------------------------------------------

TcpSocket::TcpSocket(TcpSocket&& o) noexcept
    : fd_(o.fd_), peer_(std::move(o.peer_)), error_(std::move(o.error_)) {
  o.fd_ = -1;
}
TcpSocket& TcpSocket::operator=(TcpSocket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    peer_ = std::move(o.peer_);
    error_ = std::move(o.error_);
    o.fd_ = -1;
  }
  return *this;
}

TcpSocket TcpSocket::connect(const std::string& host, int port, double timeout_s) {
  const std::string peer = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found))
    throw std::runtime_error(peer + ": cannot resolve host (" + gai_strerror(rc) + ")");
  std::string last_error = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    // Non-blocking connect so the timeout holds (an unplugged robot never answers SYN).
    const int flags = fcntl(fd, F_GETFL, 0);
    fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc < 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, static_cast<int>(timeout_s * 1000));
      if (rc == 0) {
        last_error = "connection timed out after " + std::to_string(timeout_s) + " s";
        ::close(fd);
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err ? -1 : 0;
      errno = err;
    }
    if (rc < 0) {
      last_error = std::strerror(errno);
      ::close(fd);
      continue;
    }
    fcntl(fd, F_SETFL, flags);
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // small command packets
    freeaddrinfo(found);
    return TcpSocket(fd, peer);
  }
  freeaddrinfo(found);
  throw std::runtime_error(peer + ": cannot connect (" + last_error + ")");
}

void TcpSocket::sendAll(const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    if (fd_ < 0) throw std::runtime_error(peer_ + ": send on a closed connection");
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(peer_ + ": send failed (" + std::strerror(errno) + ")");
    sent += static_cast<size_t>(n);
  }
}

int TcpSocket::receive(std::string& buffer, double timeout_s) {
  if (fd_ < 0) {
    error_ = "connection closed";
    return -1;
  }
  pollfd p{fd_, POLLIN, 0};
  const int rc = ::poll(&p, 1, std::max(0, static_cast<int>(std::ceil(timeout_s * 1000))));
  if (rc == 0) return 0;
  if (rc < 0) {
    if (errno == EINTR) return 0;
    error_ = std::string("poll failed (") + std::strerror(errno) + ")";
    return -1;
  }
  char chunk[8192];
  const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
  if (n == 0) {
    error_ = "connection closed by the peer";
    return -1;
  }
  if (n < 0) {
    if (errno == EINTR || errno == EAGAIN) return 0;
    error_ = std::string("receive failed (") + std::strerror(errno) + ")";
    return -1;
  }
  buffer.append(chunk, static_cast<size_t>(n));
  return static_cast<int>(n);
}

void TcpSocket::shutdown() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
}
void TcpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

TcpListener::TcpListener(const std::string& bind_address, int port) {
  const std::string where = bind_address + ":" + std::to_string(port);
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(where + ": socket failed (" + std::strerror(errno) + ")");
  const int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, bind_address.c_str(), &addr.sin_addr) != 1) {
    ::close(fd_);
    throw std::runtime_error(where + ": not an IPv4 address");
  }
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0 || ::listen(fd_, 8) < 0) {
    const std::string err = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(where + ": cannot listen (" + err + ")");
  }
  socklen_t len = sizeof addr;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}
TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}
std::optional<TcpSocket> TcpListener::accept(double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return std::nullopt;
  sockaddr_in peer{};
  socklen_t len = sizeof peer;
  const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC);
  if (fd < 0) return std::nullopt;
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  char text[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &peer.sin_addr, text, sizeof text);
  return TcpSocket(fd, std::string(text) + ":" + std::to_string(ntohs(peer.sin_port)));
}

// ---- RTDE packets -------------------------------------------------------------------------------

std::string encodeRtdePacket(RtdeCommand type, const std::string& payload) {
  if (payload.size() + 3 > 0xffff) throw std::runtime_error("RTDE: packet payload too large");
  ByteWriter w;
  w.u16(static_cast<uint16_t>(payload.size() + 3)).u8(static_cast<uint8_t>(type)).raw(payload);
  return w.bytes();
}

bool takeRtdePacket(std::string& buffer, RtdePacket& out) {
  if (buffer.size() < 3) return false;
  const auto* b = reinterpret_cast<const uint8_t*>(buffer.data());
  const size_t size = (size_t{b[0]} << 8) | b[1];
  if (size < 3)
    throw std::runtime_error("RTDE: packet size " + std::to_string(size) +
                             " is below the 3-byte header");
  if (buffer.size() < size) return false;
  out.type = b[2];
  out.payload = buffer.substr(3, size - 3);
  buffer.erase(0, size);
  return true;
}

std::string encodeRtdeTextMessage(const RtdeTextMessage& m) {
  ByteWriter w;
  w.u8(static_cast<uint8_t>(std::min<size_t>(m.message.size(), 255)))
      .raw(m.message.substr(0, 255))
      .u8(static_cast<uint8_t>(std::min<size_t>(m.source.size(), 255)))
      .raw(m.source.substr(0, 255))
      .u8(static_cast<uint8_t>(m.level));
  return w.bytes();
}
RtdeTextMessage decodeRtdeTextMessage(const std::string& payload) {
  ByteReader r(payload, "RTDE text message");
  RtdeTextMessage m;
  m.message = r.raw(r.u8());
  m.source = r.raw(r.u8());
  m.level = static_cast<RtdeWarningLevel>(r.u8());
  return m;
}

// ---- RTDE types ---------------------------------------------------------------------------------

namespace {
struct TypeInfo {
  RtdeType type;
  const char* name;
  int count;
  bool real;
};
constexpr TypeInfo kTypes[] = {
    {RtdeType::Bool, "BOOL", 1, false},
    {RtdeType::Uint8, "UINT8", 1, false},
    {RtdeType::Uint32, "UINT32", 1, false},
    {RtdeType::Uint64, "UINT64", 1, false},
    {RtdeType::Int32, "INT32", 1, false},
    {RtdeType::Double, "DOUBLE", 1, true},
    {RtdeType::Vector3d, "VECTOR3D", 3, true},
    {RtdeType::Vector6d, "VECTOR6D", 6, true},
    {RtdeType::Vector6Int32, "VECTOR6INT32", 6, false},
    {RtdeType::Vector6Uint32, "VECTOR6UINT32", 6, false},
};
const TypeInfo& info(RtdeType t) {
  for (const auto& i : kTypes)
    if (i.type == t) return i;
  throw std::logic_error("RTDE: unknown type enumerator");
}
}  // namespace

std::string rtdeTypeName(RtdeType t) { return info(t).name; }
RtdeType parseRtdeType(const std::string& name) {
  for (const auto& i : kTypes)
    if (name == i.name) return i.type;
  throw std::runtime_error("RTDE: unsupported data type '" + name + "'");
}

RtdeValue RtdeValue::real(double v) { return vector(RtdeType::Double, {v}); }
RtdeValue RtdeValue::vector(RtdeType t, const std::vector<double>& v) {
  RtdeValue r;
  r.type = t;
  r.reals = v;
  return r;
}
RtdeValue RtdeValue::integer(RtdeType t, int64_t v) { return integers6(t, {v}); }
RtdeValue RtdeValue::integers6(RtdeType t, const std::vector<int64_t>& v) {
  RtdeValue r;
  r.type = t;
  r.integers = v;
  return r;
}
RtdeValue RtdeValue::unsigned64(uint64_t v) {
  RtdeValue r;
  r.type = RtdeType::Uint64;
  r.u64 = v;
  return r;
}

void encodeRtdeValue(ByteWriter& w, const RtdeValue& v) {
  const TypeInfo& t = info(v.type);
  if (v.type == RtdeType::Uint64) {
    w.u64(v.u64);
    return;
  }
  const size_t n = t.real ? v.reals.size() : v.integers.size();
  if (n != static_cast<size_t>(t.count))
    throw std::runtime_error(std::string("RTDE: a ") + t.name + " needs " +
                             std::to_string(t.count) + " elements, got " + std::to_string(n));
  for (int i = 0; i < t.count; ++i) {
    switch (v.type) {
      case RtdeType::Bool:
      case RtdeType::Uint8:
        w.u8(static_cast<uint8_t>(v.integers[i]));
        break;
      case RtdeType::Uint32:
      case RtdeType::Vector6Uint32:
        w.u32(static_cast<uint32_t>(v.integers[i]));
        break;
      case RtdeType::Int32:
      case RtdeType::Vector6Int32:
        w.i32(static_cast<int32_t>(v.integers[i]));
        break;
      default:
        w.f64(v.reals[i]);
        break;
    }
  }
}

RtdeValue decodeRtdeValue(ByteReader& r, RtdeType type) {
  const TypeInfo& t = info(type);
  RtdeValue v;
  v.type = type;
  if (type == RtdeType::Uint64) {
    v.u64 = r.u64();
    return v;
  }
  for (int i = 0; i < t.count; ++i) {
    switch (type) {
      case RtdeType::Bool:
      case RtdeType::Uint8:
        v.integers.push_back(r.u8());
        break;
      case RtdeType::Uint32:
      case RtdeType::Vector6Uint32:
        v.integers.push_back(r.u32());
        break;
      case RtdeType::Int32:
      case RtdeType::Vector6Int32:
        v.integers.push_back(r.i32());
        break;
      default:
        v.reals.push_back(r.f64());
        break;
    }
  }
  return v;
}

// ---- RTDE client --------------------------------------------------------------------------------

std::vector<std::string> defaultUrRecipe() {
  return {"timestamp",  "actual_q",    "actual_qd",    "actual_TCP_pose",
          "robot_mode", "safety_mode", "runtime_state"};
}

void RtdeClientOptions::check() const {
  if (port <= 0 || port > 65535)
    throw std::invalid_argument("RTDE options: port " + std::to_string(port) + " out of range");
  if (!(frequency_hz > 0 && frequency_hz <= 500))
    throw std::invalid_argument("RTDE options: frequency_hz must be in (0, 500]");
  if (variables.empty()) throw std::invalid_argument("RTDE options: empty recipe");
  for (const auto& v : variables)
    if (v.empty() || v.find(',') != std::string::npos)
      throw std::invalid_argument("RTDE options: bad variable name '" + v + "'");
  if (!(connect_timeout_s > 0) || !(data_timeout_s > 0))
    throw std::invalid_argument("RTDE options: timeouts must be positive");
}

std::string RtdeControllerVersion::text() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix) + "." +
         std::to_string(build);
}

const RtdeValue& RtdeDataPackage::at(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end())
    throw std::runtime_error("RTDE: '" + name + "' is not in the output recipe");
  return it->second;
}
double RtdeDataPackage::real(const std::string& name) const {
  const RtdeValue& v = at(name);
  if (v.reals.size() != 1) throw std::runtime_error("RTDE: '" + name + "' is not a DOUBLE");
  return v.reals[0];
}
std::vector<double> RtdeDataPackage::reals(const std::string& name) const {
  const RtdeValue& v = at(name);
  if (v.reals.empty()) throw std::runtime_error("RTDE: '" + name + "' is not a real vector");
  return v.reals;
}
int64_t RtdeDataPackage::integer(const std::string& name) const {
  const RtdeValue& v = at(name);
  if (v.type == RtdeType::Uint64) return static_cast<int64_t>(v.u64);
  if (v.integers.size() != 1) throw std::runtime_error("RTDE: '" + name + "' is not an integer");
  return v.integers[0];
}

RtdeClient::RtdeClient(RtdeClientOptions options) : options_(std::move(options)) {
  options_.check();
}
RtdeClient::~RtdeClient() { disconnect(); }

void RtdeClient::send(RtdeCommand type, const std::string& payload) {
  std::lock_guard lock(send_mutex_);
  socket_.sendAll(encodeRtdePacket(type, payload));
}

RtdePacket RtdeClient::awaitReply(RtdeCommand type, Clock::time_point deadline) {
  RtdePacket p;
  for (;;) {
    while (takeRtdePacket(rx_, p)) {
      if (p.type == static_cast<uint8_t>(type)) return p;
      // Anything else (a stray data package, a text message) is skipped during the handshake.
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0)
      throw std::runtime_error(where_ + ": no reply to '" +
                               std::string(1, static_cast<char>(type)) + "' within " +
                               std::to_string(options_.connect_timeout_s) + " s");
    if (socket_.receive(rx_, left) < 0) throw std::runtime_error(where_ + ": " + socket_.error());
  }
}

void RtdeClient::connect(const std::string& host) {
  disconnect();
  host_ = host;
  where_ = "RTDE " + host + ":" + std::to_string(options_.port);
  const auto deadline = [&] {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(options_.connect_timeout_s));
  };
  try {
    socket_ = TcpSocket::connect(host, options_.port, options_.connect_timeout_s);
    rx_.clear();

    send(RtdeCommand::RequestProtocolVersion, ByteWriter().u16(kRtdeProtocolVersion).bytes());
    RtdePacket p = awaitReply(RtdeCommand::RequestProtocolVersion, deadline());
    if (ByteReader(p.payload, where_ + " protocol version reply").u8() != 1)
      throw std::runtime_error(where_ + ": the controller refused RTDE protocol version 2 " +
                               "(controller software too old?)");

    send(RtdeCommand::GetUrcontrolVersion, "");
    p = awaitReply(RtdeCommand::GetUrcontrolVersion, deadline());
    ByteReader vr(p.payload, where_ + " controller version reply");
    RtdeControllerVersion version;
    version.major = vr.u32();
    version.minor = vr.u32();
    version.bugfix = vr.u32();
    version.build = vr.u32();

    std::string names;
    for (const auto& v : options_.variables) names += (names.empty() ? "" : ",") + v;
    send(RtdeCommand::ControlPackageSetupOutputs,
         ByteWriter().f64(options_.frequency_hz).raw(names).bytes());
    p = awaitReply(RtdeCommand::ControlPackageSetupOutputs, deadline());
    ByteReader sr(p.payload, where_ + " setup outputs reply");
    const int recipe_id = sr.u8();
    const std::string type_list = sr.rest();
    std::vector<std::string> type_names;
    std::stringstream split(type_list);
    for (std::string t; std::getline(split, t, ',');) type_names.push_back(t);
    if (type_names.size() != options_.variables.size())
      throw std::runtime_error(
          where_ + ": the recipe reply lists " + std::to_string(type_names.size()) + " types for " +
          std::to_string(options_.variables.size()) + " variables ('" + type_list + "')");
    std::vector<RtdeType> types;
    for (size_t i = 0; i < type_names.size(); ++i) {
      if (type_names[i] == "NOT_FOUND")
        throw std::runtime_error(where_ + ": the controller does not know the output variable '" +
                                 options_.variables[i] +
                                 "' (NOT_FOUND; check the name and the controller version " +
                                 version.text() + ")");
      if (type_names[i] == "IN_USE")
        throw std::runtime_error(where_ + ": output variable '" + options_.variables[i] +
                                 "' is IN_USE by another client");
      types.push_back(parseRtdeType(type_names[i]));
    }
    if (recipe_id == 0) throw std::runtime_error(where_ + ": the recipe was refused (id 0)");

    send(RtdeCommand::ControlPackageStart, "");
    p = awaitReply(RtdeCommand::ControlPackageStart, deadline());
    if (ByteReader(p.payload, where_ + " start reply").u8() != 1)
      throw std::runtime_error(where_ + ": the controller refused to start the data stream");

    std::lock_guard lock(mutex_);
    version_ = version;
    types_ = types;
    recipe_id_ = recipe_id;
    latest_.reset();
    control_replies_.clear();
    running_ = true;
    paused_ = false;
    stop_reader_ = false;
    lost_reason_.clear();
  } catch (...) {
    socket_.close();
    throw;
  }
  reader_ = std::thread([this] { readerLoop(); });
}

void RtdeClient::disconnect() {
  {
    std::lock_guard lock(mutex_);
    stop_reader_ = true;
    if (running_) lost_reason_ = "disconnected by the client";
    running_ = false;
  }
  socket_.shutdown();
  if (reader_.joinable()) reader_.join();
  {
    // No sender may be writing to the descriptor while it is closed (its number is reused).
    std::lock_guard send_lock(send_mutex_);
    socket_.close();
  }
  replies_cv_.notify_all();
}

void RtdeClient::markLost(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (running_) lost_reason_ = why;
    running_ = false;
  }
  replies_cv_.notify_all();
}

void RtdeClient::readerLoop() {
  auto last_data = Clock::now();
  uint64_t sequence = 0;
  try {
    for (;;) {
      bool paused;
      {
        std::lock_guard lock(mutex_);
        if (stop_reader_ || !running_) return;
        paused = paused_;
      }
      const int n = socket_.receive(rx_, 0.02);
      if (n < 0) {
        markLost(where_ + ": " + socket_.error());
        return;
      }
      RtdePacket p;
      while (takeRtdePacket(rx_, p)) {
        const auto type = static_cast<RtdeCommand>(p.type);
        if (type == RtdeCommand::DataPackage) {
          ByteReader r(p.payload, where_ + " data package");
          RtdeDataPackage package;
          std::vector<RtdeType> types;
          {
            std::lock_guard lock(mutex_);
            types = types_;
            if (r.u8() != recipe_id_) continue;  // another recipe's package
          }
          for (size_t i = 0; i < types.size(); ++i)
            package.values[options_.variables[i]] = decodeRtdeValue(r, types[i]);
          if (r.remaining() != 0)
            throw std::runtime_error(where_ + ": data package longer than the recipe");
          package.sequence = ++sequence;
          package.received = last_data = Clock::now();
          std::lock_guard lock(mutex_);
          latest_ = std::move(package);
        } else if (type == RtdeCommand::ControlPackageStart ||
                   type == RtdeCommand::ControlPackagePause) {
          const int accepted = ByteReader(p.payload, where_ + " control reply").u8();
          {
            std::lock_guard lock(mutex_);
            control_replies_[p.type] = accepted;
            if (accepted) paused_ = type == RtdeCommand::ControlPackagePause;
            paused = paused_;
          }
          last_data = Clock::now();
          replies_cv_.notify_all();
        }
      }
      const double silent = std::chrono::duration<double>(Clock::now() - last_data).count();
      if (!paused && silent > options_.data_timeout_s) {
        markLost(where_ + ": no data package for " + std::to_string(silent) + " s");
        return;
      }
    }
  } catch (const std::exception& e) {
    markLost(e.what());
  }
}

void RtdeClient::awaitControlReply(RtdeCommand type, const char* what) {
  const auto key = static_cast<uint8_t>(type);
  std::unique_lock lock(mutex_);
  if (!running_) throw std::runtime_error(where_ + ": " + what + ": not connected");
  control_replies_.erase(key);
  lock.unlock();
  send(type, "");
  lock.lock();
  const bool got =
      replies_cv_.wait_for(lock, std::chrono::duration<double>(options_.connect_timeout_s),
                           [&] { return control_replies_.count(key) > 0 || !running_; });
  if (!got || !control_replies_.count(key))
    throw std::runtime_error(where_ + ": " + what + ": no reply");
  if (control_replies_[key] != 1) throw std::runtime_error(where_ + ": " + what + " refused");
}

void RtdeClient::pause() { awaitControlReply(RtdeCommand::ControlPackagePause, "pause"); }
void RtdeClient::resume() { awaitControlReply(RtdeCommand::ControlPackageStart, "start"); }

void RtdeClient::sendTextMessage(const RtdeTextMessage& m) {
  if (!connected()) throw std::runtime_error(where_ + ": text message: not connected");
  send(RtdeCommand::TextMessage, encodeRtdeTextMessage(m));
}

bool RtdeClient::connected() const {
  std::lock_guard lock(mutex_);
  return running_;
}
std::string RtdeClient::lostReason() const {
  std::lock_guard lock(mutex_);
  return lost_reason_;
}
RtdeControllerVersion RtdeClient::controllerVersion() const {
  std::lock_guard lock(mutex_);
  return version_;
}
std::vector<RtdeType> RtdeClient::recipeTypes() const {
  std::lock_guard lock(mutex_);
  return types_;
}
int RtdeClient::recipeId() const {
  std::lock_guard lock(mutex_);
  return recipe_id_;
}
std::optional<RtdeDataPackage> RtdeClient::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

}  // namespace stria::devices::ur
