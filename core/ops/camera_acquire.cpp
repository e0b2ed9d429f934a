#include "core/ops/camera_acquire.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "core/devices/aravis_camera.h"
#include "core/io/atomic_write.h"
#include "core/stripe/stripe.h"

namespace stria::ops {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string frameName(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", i);
  return name;
}

// Writes frames on its own thread; the grab loop only queues them.
class FrameWriter {
 public:
  explicit FrameWriter(std::filesystem::path out) : out_(std::move(out)) {
    thread_ = std::thread([this] { run(); });
  }
  ~FrameWriter() {
    try {
      finish();
    } catch (...) {  // errors reach the caller through finish(); a throw here would terminate
    }
  }
  // Blocks while kMaxQueued frames wait, so memory stays bounded when the disk is slower than
  // the camera (the grab loop then slows down instead).
  void push(int index, const devices::Frame& frame) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < kMaxQueued || !error_.empty(); });
    queue_.emplace_back(index, frame);
    cv_.notify_one();
  }
  // Waits for every queued frame; rethrows the first write error.
  void finish() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
      cv_.notify_one();
    }
    if (thread_.joinable()) thread_.join();
    if (!written_.empty()) {  // the final, complete index
      try {
        writeIndex();
      } catch (const std::exception& e) {
        if (error_.empty()) error_ = e.what();
      }
    }
    if (!error_.empty()) {
      const std::string e = error_;
      error_.clear();
      throw std::runtime_error(e);
    }
  }
  const std::vector<std::pair<int, devices::Frame>>& written() const { return written_; }

 private:
  void run() {
    while (true) {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return done_ || !queue_.empty(); });
      if (queue_.empty()) return;
      auto [index, frame] = std::move(queue_.front());
      queue_.pop_front();
      const bool last_queued = queue_.empty();
      space_.notify_one();
      lock.unlock();
      try {
        writeImageAtomic(out_ / frameName(index), frame.image);
        frame.image.release();
        written_.emplace_back(index, std::move(frame));
        // The index is rewritten whole: every 25 frames and whenever the queue runs dry, so a
        // long grab does not rewrite it once per frame.
        if (last_queued || written_.size() % 25 == 0) writeIndex();
      } catch (const std::exception& e) {
        std::lock_guard error_lock(mutex_);
        if (error_.empty()) error_ = e.what();
        space_.notify_all();
      }
    }
  }
  // frames.yaml lists exactly the frames on disk, rewritten after each.
  void writeIndex() {
    writeYamlAtomic(out_ / "frames.yaml", [&](cv::FileStorage& fs) {
      fs << "frames"
         << "[";
      for (const auto& [index, f] : written_) {
        fs << "{"
           << "file" << frameName(index) << "id" << static_cast<double>(f.id) << "timestamp_s"
           << f.timestamp_s << "device_timestamp_ns" << static_cast<double>(f.device_timestamp_ns)
           << "exposure_us" << f.exposure_us << "gain_db" << f.gain_db << "pixel_format"
           << f.pixel_format << "bit_depth" << f.bit_depth << "}";
      }
      fs << "]";
    });
  }
  std::filesystem::path out_;
  std::thread thread_;
  std::mutex mutex_;
  static constexpr size_t kMaxQueued = 64;
  std::condition_variable cv_, space_;
  std::deque<std::pair<int, devices::Frame>> queue_;
  std::vector<std::pair<int, devices::Frame>> written_;
  bool done_ = false;
  std::string error_;
};

// Runs `argv` for `seconds`, then SIGINT (SIGKILL if it is still there 5 s later); returns what
// it printed.
std::string runFor(const std::vector<std::string>& argv, double seconds) {
  // Everything the child needs is built before fork(): after it only async-signal-safe calls.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) {
    close(out[0]);
    close(out[1]);
    throw std::runtime_error("cannot start " + argv[0] + ": fork failed");
  }
  if (pid == 0) {
    dup2(out[1], 1);
    dup2(out[1], 2);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(out[1]);
  std::string text;
  std::thread reader([&] {
    char buffer[4096];
    ssize_t n;
    while ((n = read(out[0], buffer, sizeof buffer)) > 0) text.append(buffer, n);
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  kill(pid, SIGINT);
  int status = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  reader.join();
  close(out[0]);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw std::runtime_error(argv[0] + " is not installed (Debian package aravis-tools)");
  return text;
}

// arv-camera-test prints one "<n> frames/s" line per second: the median of the steady ones.
double referenceFps(const std::string& text) {
  std::vector<double> rates;
  const std::regex line(R"((\d+(?:\.\d+)?) frames?/s)");
  for (std::sregex_iterator it(text.begin(), text.end(), line), end; it != end; ++it)
    rates.push_back(std::stod((*it)[1]));
  if (rates.size() > 2) rates.erase(rates.begin());  // the first second includes the start
  if (rates.empty()) return 0;
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

}  // namespace

GrabResult grabToFolder(devices::Camera& camera, int count, const std::filesystem::path& out,
                        const Progress& progress) {
  if (count < 1) throw std::invalid_argument("grab: the frame count must be >= 1");
  std::filesystem::create_directories(out);
  GrabResult r;
  const uint64_t dropped_before = camera.droppedFrames();
  FrameWriter writer(out);
  const auto t0 = Clock::now();
  std::string failure;
  try {
    for (int i = 0; i < count; ++i) {
      devices::Frame frame = camera.grab();
      if (i == 0) {
        r.width = frame.image.cols;
        r.height = frame.image.rows;
        r.pixel_format = frame.pixel_format;
      }
      writer.push(i, frame);
      ++r.frames;
      reportProgress(progress, (i + 1.0) / count, "grabbing frames");
    }
  } catch (const Cancelled&) {
    writer.finish();  // keep what was grabbed
    throw;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  r.seconds = secondsSince(t0);
  r.fps = r.frames > 1 ? r.frames / r.seconds : 0;
  r.dropped = camera.droppedFrames() - dropped_before;
  writer.finish();
  for (const auto& [index, frame] : writer.written()) r.files.push_back(out / frameName(index));
  if (!failure.empty())
    throw devices::DeviceError(failure + " (after " + std::to_string(r.frames) +
                               " frames; they are in " + out.string() + ")");
  return r;
}

namespace {

struct StriaRun {
  double fps = 0;
  int frames = 0;
  uint64_t dropped = 0;
  double points_per_frame = 0;
  int width = 0, height = 0, packet_size = 0;
};

// Free-run acquisition into the stripe extractor for `o.seconds`.
StriaRun runStria(const AcquisitionBenchOptions& o) {
  devices::AravisOptions aravis;
  aravis.trigger = devices::TriggerMode::FreeRun;
  // Plain UDP sockets on both sides: arv-camera-test's packet-socket mode receives nothing on
  // loopback, so the comparison uses the transport that works everywhere.
  aravis.packet_socket = false;
  devices::AravisCamera camera(o.device, aravis);
  camera.setRoi({0, 0, o.width, o.height});
  camera.setFeature("AcquisitionFrameRate", std::to_string(o.frame_rate_hz));
  StriaRun r;
  try {
    r.packet_size = std::stoi(camera.feature("GevSCPSPacketSize"));
  } catch (const std::exception&) {
    r.packet_size = 0;  // USB3 Vision, or a camera without the standard feature
  }
  const StripeOptions stripe;
  double points = 0;
  camera.grab(2000);  // the stream is up
  const uint64_t dropped_before = camera.droppedFrames();
  const auto t0 = Clock::now();
  while (secondsSince(t0) < o.seconds) {
    const devices::Frame frame = camera.grab(2000);
    points += static_cast<double>(extractStripe(frame.image, stripe).points.size());
    ++r.frames;
  }
  r.fps = r.frames / secondsSince(t0);
  r.dropped = camera.droppedFrames() - dropped_before;
  r.points_per_frame = r.frames ? points / r.frames : 0;
  r.width = camera.size().width;
  r.height = camera.size().height;
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

AcquisitionBenchResult measureAcquisition(const AcquisitionBenchOptions& o) {
  AcquisitionBenchResult r;
  r.requested_fps = o.frame_rate_hz;
  // Stria and the reference take turns, so a load that comes and goes on the machine touches
  // both alike; the medians are reported.
  std::vector<double> stria_fps, reference_fps;
  for (int round = 0; round < std::max(1, o.rounds); ++round) {
    const StriaRun s = runStria(o);
    stria_fps.push_back(s.fps);
    r.frames += s.frames;
    r.dropped += s.dropped;
    r.stripe_points_per_frame = s.points_per_frame;
    r.width = s.width;
    r.height = s.height;
    if (o.reference_program.empty()) continue;
    std::vector<std::string> argv = {o.reference_program,
                                     "-n",
                                     o.device,
                                     "-f",
                                     std::to_string(o.frame_rate_hz),
                                     "-w",
                                     std::to_string(o.width),
                                     "-h",
                                     std::to_string(o.height),
                                     "--no-packet-socket",
                                     "-a"};
    // The same transport as Stria's: its negotiated GigE packet size.
    if (s.packet_size > 0) {
      argv.push_back("-i");
      argv.push_back(std::to_string(s.packet_size));
    }
    std::ostringstream cmd;
    for (const auto& a : argv) cmd << (cmd.tellp() > 0 ? " " : "") << a;
    r.reference_command = cmd.str();
    // One more second: arv-camera-test's first line covers its start-up.
    reference_fps.push_back(referenceFps(runFor(argv, o.seconds + 1.0)));
  }
  r.fps = median(stria_fps);
  r.fps_samples = stria_fps;
  r.reference_fps = median(reference_fps);
  r.reference_fps_samples = reference_fps;
  r.ratio = r.reference_fps > 0 ? r.fps / r.reference_fps : 0;
  return r;
}

}  // namespace stria::ops
