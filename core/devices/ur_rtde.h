#pragma once
// Universal Robots Real-Time Data Exchange (RTDE, protocol version 2, TCP port 30004), written
// from UR's public "Real-Time Data Exchange (RTDE) Guide": the wire codec (big-endian, packet =
// uint16 size including the 3-byte header, uint8 type, payload), the output data types, a small
// TCP socket wrapper, and a client that negotiates an output recipe and keeps the latest data
// package on a reader thread. Only outputs (controller -> us) are used; Stria never writes RTDE
// inputs (motion goes through URScript on the secondary interface, see ur_robot.h).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace stria::devices::ur {

// ---- big-endian byte codec --------------------------------------------------------------------

class ByteWriter {
 public:
  ByteWriter& u8(uint8_t v);
  ByteWriter& u16(uint16_t v);
  ByteWriter& u32(uint32_t v);
  ByteWriter& i32(int32_t v) { return u32(static_cast<uint32_t>(v)); }
  ByteWriter& u64(uint64_t v);
  ByteWriter& f32(float v);
  ByteWriter& f64(double v);
  ByteWriter& raw(const std::string& bytes);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads from a byte string; throws std::runtime_error("<what>: message truncated ...") when a
// field runs past the end.
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  uint8_t u8();
  uint16_t u16();
  uint32_t u32();
  int32_t i32() { return static_cast<int32_t>(u32()); }
  uint64_t u64();
  float f32();
  double f64();
  std::string raw(size_t n);
  std::string rest() { return raw(remaining()); }
  size_t remaining() const { return bytes_.size() - pos_; }

 private:
  const uint8_t* take(size_t n);
  const std::string& bytes_;
  std::string what_;
  size_t pos_ = 0;
};

// ---- TCP ----------------------------------------------------------------------------------------

// A connected TCP socket (RAII). Errors name host:port.
class TcpSocket {
 public:
  TcpSocket() = default;
  explicit TcpSocket(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}
  ~TcpSocket() { close(); }
  TcpSocket(TcpSocket&& o) noexcept;
  TcpSocket& operator=(TcpSocket&& o) noexcept;
  TcpSocket(const TcpSocket&) = delete;
  TcpSocket& operator=(const TcpSocket&) = delete;

  // Throws std::runtime_error("host:port: ...") on resolve/connect failure or timeout.
  static TcpSocket connect(const std::string& host, int port, double timeout_s);
  const std::string& peer() const { return peer_; }
  // Sends everything; throws std::runtime_error naming the peer on failure.
  void sendAll(const std::string& bytes);
  // Appends what arrives within `timeout_s` to `buffer`: > 0 bytes read, 0 timeout, -1 closed or
  // failed (then `error()` says why).
  int receive(std::string& buffer, double timeout_s);
  const std::string& error() const { return error_; }
  // Wakes a thread blocked in receive() (it then sees the connection closed); thread-safe.
  void shutdown();
  void close();

 private:
  int fd_ = -1;
  std::string peer_, error_;
};

// A listening TCP socket. Port 0 = ephemeral.
class TcpListener {
 public:
  TcpListener(const std::string& bind_address, int port);  // throws std::runtime_error
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  int port() const { return port_; }
  // A connection accepted within `timeout_s`, or nullopt.
  std::optional<TcpSocket> accept(double timeout_s);

 private:
  int fd_ = -1;
  int port_ = 0;
};

// ---- RTDE packets ------------------------------------------------------------------------------

enum class RtdeCommand : uint8_t {
  RequestProtocolVersion = 'V',
  GetUrcontrolVersion = 'v',
  TextMessage = 'M',
  DataPackage = 'U',
  ControlPackageSetupOutputs = 'O',
  ControlPackageSetupInputs = 'I',
  ControlPackageStart = 'S',
  ControlPackagePause = 'P',
};
constexpr uint16_t kRtdeProtocolVersion = 2;

struct RtdePacket {
  uint8_t type = 0;
  std::string payload;
};
std::string encodeRtdePacket(RtdeCommand type, const std::string& payload);
// Takes one complete packet off the front of `buffer` (bytes as received); false when it is not
// complete yet. Throws std::runtime_error on a size field below the header size.
bool takeRtdePacket(std::string& buffer, RtdePacket& out);

// TEXT_MESSAGE of protocol version 2: message, source, warning level.
enum class RtdeWarningLevel : uint8_t { Exception = 0, Error = 1, Warning = 2, Info = 3 };
struct RtdeTextMessage {
  std::string message, source;
  RtdeWarningLevel level = RtdeWarningLevel::Info;
};
std::string encodeRtdeTextMessage(const RtdeTextMessage& m);  // the payload
RtdeTextMessage decodeRtdeTextMessage(const std::string& payload);

// ---- RTDE data types ---------------------------------------------------------------------------

enum class RtdeType {
  Bool,
  Uint8,
  Uint32,
  Uint64,
  Int32,
  Double,
  Vector3d,
  Vector6d,
  Vector6Int32,
  Vector6Uint32,
};
// "DOUBLE", "VECTOR6D", ... as the controller names them; parse throws std::runtime_error for an
// unknown name (a "NOT_FOUND" is handled by the caller, it names a variable).
std::string rtdeTypeName(RtdeType t);
RtdeType parseRtdeType(const std::string& name);

// One value: reals for DOUBLE/VECTOR*D, integers for the integer and bool types (UINT64 is kept
// in `u64` as it may not fit an int64).
struct RtdeValue {
  RtdeType type = RtdeType::Double;
  std::vector<double> reals;
  std::vector<int64_t> integers;
  uint64_t u64 = 0;
  static RtdeValue real(double v);
  static RtdeValue vector(RtdeType t, const std::vector<double>& v);  // VECTOR3D / VECTOR6D
  static RtdeValue integer(RtdeType t, int64_t v);                    // BOOL/UINT8/UINT32/INT32
  static RtdeValue integers6(RtdeType t, const std::vector<int64_t>& v);
  static RtdeValue unsigned64(uint64_t v);
};
void encodeRtdeValue(ByteWriter& w, const RtdeValue& v);  // throws on a wrong element count
RtdeValue decodeRtdeValue(ByteReader& r, RtdeType t);

// ---- RTDE client -------------------------------------------------------------------------------

// The recipe Stria uses for a UR robot's status.
std::vector<std::string> defaultUrRecipe();

struct RtdeClientOptions {
  int port = 30004;
  double frequency_hz = 125;  // CB3 controllers stream at most 125 Hz, e-Series 500 Hz
  std::vector<std::string> variables = defaultUrRecipe();
  double connect_timeout_s = 2;
  double data_timeout_s = 0.5;  // no data package for this long = connection lost
  void check() const;           // throws std::invalid_argument
};

struct RtdeControllerVersion {
  uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
  std::string text() const;  // "5.11.0.0"
};

struct RtdeDataPackage {
  uint64_t sequence = 0;  // counts the packages received on this connection
  std::chrono::steady_clock::time_point received;
  std::map<std::string, RtdeValue> values;
  // Throw std::runtime_error when the variable is not in the recipe or has another shape.
  const RtdeValue& at(const std::string& name) const;
  double real(const std::string& name) const;
  std::vector<double> reals(const std::string& name) const;
  int64_t integer(const std::string& name) const;
};

class RtdeClient {
 public:
  explicit RtdeClient(RtdeClientOptions options = {});
  ~RtdeClient();
  RtdeClient(const RtdeClient&) = delete;
  RtdeClient& operator=(const RtdeClient&) = delete;

  // Protocol version 2, controller version, output recipe, start; then a reader thread keeps the
  // latest data package (text messages from the controller are skipped: its errors come over the
  // secondary interface). Throws std::runtime_error naming host:port and the failed step (a
  // NOT_FOUND recipe variable is named). Reconnects when already connected.
  void connect(const std::string& host);
  void disconnect();
  // Connected and no loss detected (read error, closed by the controller, or no data package
  // within data_timeout_s while started).
  bool connected() const;
  std::string lostReason() const;  // why the last connection ended; empty while connected

  // CONTROL_PACKAGE_PAUSE / START on a running connection (the reply is awaited). Throw
  // std::runtime_error when not connected or not accepted.
  void pause();
  void resume();
  void sendTextMessage(const RtdeTextMessage& m);

  RtdeControllerVersion controllerVersion() const;
  std::vector<RtdeType> recipeTypes() const;
  int recipeId() const;
  std::optional<RtdeDataPackage> latest() const;

 private:
  RtdePacket awaitReply(RtdeCommand type, std::chrono::steady_clock::time_point deadline);
  void send(RtdeCommand type, const std::string& payload);
  void readerLoop();
  void markLost(const std::string& why);
  void awaitControlReply(RtdeCommand type, const char* what);

  RtdeClientOptions options_;
  std::string host_, where_;  // where_ = "RTDE host:port"
  TcpSocket socket_;
  std::string rx_;  // received bytes not yet parsed (handshake, then reader thread only)
  std::thread reader_;

  mutable std::mutex mutex_;
  std::condition_variable replies_cv_;
  bool running_ = false;  // connection up and no loss seen
  bool paused_ = false;
  bool stop_reader_ = false;
  std::string lost_reason_;
  RtdeControllerVersion version_;
  std::vector<RtdeType> types_;
  int recipe_id_ = 0;
  std::optional<RtdeDataPackage> latest_;
  std::map<uint8_t, int> control_replies_;  // 'S'/'P' -> accepted (0/1), consumed by waiters
  std::mutex send_mutex_;
};

}  // namespace stria::devices::ur
