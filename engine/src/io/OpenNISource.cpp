#include "hf/io/OpenNISource.h"

#include "hf/Config.h"
#include "hf/core/Error.h"

#if HF_HAVE_OPENNI2

#include <OpenNI.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "hf/io/DepthConversion.h"

namespace hf::io {
namespace {

// OpenNI2's extended error carries a leading tab and a trailing newline.
std::string extendedError() {
  std::string text = openni::OpenNI::getExtendedError();
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "no details from OpenNI2";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

// Under AddressSanitizer the runtime stays up until exit: shutdown() unloads the driver
// libraries, whose leaks LeakSanitizer then reports from unknown modules, where no
// suppression (below) can reach them.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kKeepRuntimeToExit = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kKeepRuntimeToExit = true;
#else
constexpr bool kKeepRuntimeToExit = false;
#endif
#else
constexpr bool kKeepRuntimeToExit = false;
#endif

// OpenNI::initialize() and shutdown() act on the whole process: the first source alive
// initialises, the last one to close shuts down, so several sources (or a source
// reopened by seek) never pull the runtime from under each other.
class OpenNIRuntimeLease {
 public:
  OpenNIRuntimeLease() {
    std::lock_guard lock(mutex());
    if (count() == 0 && openni::OpenNI::initialize() != openni::STATUS_OK) {
      const std::string reason = extendedError();
      openni::OpenNI::shutdown();
      throw Error("OpenNI2 initialisation failed: " + reason +
                  " (its drivers are looked up in OpenNI2/Drivers beside libOpenNI2.so)");
    }
    ++count();
  }
  ~OpenNIRuntimeLease() {
    std::lock_guard lock(mutex());
    if (--count() == 0 && !kKeepRuntimeToExit) openni::OpenNI::shutdown();
  }
  OpenNIRuntimeLease(const OpenNIRuntimeLease&) = delete;
  OpenNIRuntimeLease& operator=(const OpenNIRuntimeLease&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex instance;
    return instance;
  }
  static int& count() {
    static int instance = 0;
    return instance;
  }
};

std::string pixelFormatName(openni::PixelFormat format) {
  switch (format) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM: return "DEPTH_1_MM";
    case openni::PIXEL_FORMAT_DEPTH_100_UM: return "DEPTH_100_UM";
    case openni::PIXEL_FORMAT_SHIFT_9_2: return "SHIFT_9_2";
    case openni::PIXEL_FORMAT_SHIFT_9_3: return "SHIFT_9_3";
    case openni::PIXEL_FORMAT_RGB888: return "RGB888";
    case openni::PIXEL_FORMAT_YUV422: return "YUV422";
    case openni::PIXEL_FORMAT_GRAY8: return "GRAY8";
    case openni::PIXEL_FORMAT_GRAY16: return "GRAY16";
    case openni::PIXEL_FORMAT_JPEG: return "JPEG";
    case openni::PIXEL_FORMAT_YUYV: return "YUYV";
  }
  return "pixel format " + std::to_string(int(format));
}

// fx = size / (2 tan(fov / 2)); zero or absurd FOVs (recordings often store 0 for colour)
// are treated as absent.
bool usableFov(float horizontal, float vertical) {
  constexpr float kMin = 0.05f, kMax = 3.0f;  // radians: ~3 deg to ~172 deg
  return std::isfinite(horizontal) && std::isfinite(vertical) && horizontal > kMin &&
         horizontal < kMax && vertical > kMin && vertical < kMax;
}

Intrinsics intrinsicsFromFov(int width, int height, float hfov, float vfov) {
  Intrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = float(double(width) / (2.0 * std::tan(double(hfov) / 2.0)));
  intrinsics.fy = float(double(height) / (2.0 * std::tan(double(vfov) / 2.0)));
  intrinsics.cx = 0.5f * float(width - 1);
  intrinsics.cy = 0.5f * float(height - 1);
  return intrinsics;
}

using Clock = std::chrono::steady_clock;

constexpr std::chrono::milliseconds kWaitSlice{50};       // how soon interrupt() is seen
constexpr std::chrono::milliseconds kRecordingWait{2000};  // longer means the recording ended
constexpr std::chrono::milliseconds kLiveNextWait{5000};   // next() on a live device

constexpr const char* kDevicePrefix = "openni:";

// OpenNI2 lists every recording opened in this process among its devices, and keeps it
// there after it is closed, so ANY_DEVICE could mean a file. Sensors have URIs such as
// "1d27/0601@1/4"; recordings have absolute paths.
bool isLiveDeviceUri(const std::string& uri) {
  std::error_code error;
  return !uri.empty() && uri.front() != '/' && !std::filesystem::is_regular_file(uri, error);
}

// Called with the runtime up (an OpenNIRuntimeLease alive).
std::vector<OpenNIDeviceInfo> liveDevices() {
  openni::Array<openni::DeviceInfo> devices;
  openni::OpenNI::enumerateDevices(&devices);
  std::vector<OpenNIDeviceInfo> live;
  for (int i = 0; i < devices.getSize(); ++i) {
    const openni::DeviceInfo& device = devices[i];
    if (!isLiveDeviceUri(device.getUri())) continue;
    live.push_back(OpenNIDeviceInfo{device.getUri(), device.getName(), device.getVendor(), device.getUsbVendorId(),
                                    device.getUsbProductId()});
  }
  return live;
}

std::string deviceList(const std::vector<OpenNIDeviceInfo>& devices) {
  if (devices.empty()) return "none is connected";
  std::string list = "connected: ";
  for (std::size_t i = 0; i < devices.size(); ++i)
    list += (i ? ", " : "") + devices[i].uri + " (" + devices[i].vendor + " " + devices[i].name + ")";
  return list;
}

struct FileDescriptor {
  int fd = -1;
  FileDescriptor() = default;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

class OpenNISource final : public FrameSource {
 public:
  // `deviceUri`: the live device to open; empty for the first one (or a recording).
  OpenNISource(std::string location, bool live, std::string deviceUri)
      : location_(std::move(location)), live_(live), deviceUri_(std::move(deviceUri)) {
    if (!live_) openFile();
    lease_ = std::make_unique<OpenNIRuntimeLease>();
    start();
  }
  ~OpenNISource() override { stop(); }
  OpenNISource(const OpenNISource&) = delete;
  OpenNISource& operator=(const OpenNISource&) = delete;

  // A recording's next() ignores interrupt() (it never waits long); the flag stays for
  // the next read().
  std::optional<Frame> next() override {
    FrameRead result = readFrame(kLiveNextWait, live_);
    switch (result.status) {
      case ReadStatus::Frame: return std::move(result.frame);
      case ReadStatus::End: return std::nullopt;
      case ReadStatus::Timeout:
        throw Error("no frame from the OpenNI2 device " + location_ + " within 5 s: " + extendedError());
      case ReadStatus::Interrupted: throw Cancelled();
    }
    return std::nullopt;
  }

  FrameRead read(std::chrono::milliseconds timeout) override { return readFrame(timeout, true); }

  void interrupt() override { interrupted_.store(true); }

  std::optional<std::int64_t> frameCount() const override { return frameCount_; }

  // PlaybackControl::seek is not used: the OniFile driver of OpenNI 2.2 crashes seeking
  // in OpenNI 1.x recordings (such as the test .oni) and refuses to seek once playback has
  // reached the end. Reopening the file and skipping forward is slower but always works.
  void seek(std::int64_t index) override {
    if (live_) throw Error("cannot seek in " + location_ + ": a live OpenNI2 device has no frame positions");
    if (index < 0 || (frameCount_ && index > *frameCount_))
      throw Error("cannot seek in " + location_ + " to frame " + std::to_string(index) + ": it has " +
                  std::to_string(frameCount_.value_or(0)) + " frames");
    if (index < position_) {
      stop();
      start();
    }
    while (position_ < index) {
      if (readPair(Clock::time_point::max(), false) != Wait::Frame)
        throw Error("cannot seek in " + location_ + " to frame " + std::to_string(index) +
                    ": the recording ended at frame " + std::to_string(position_));
      pairedDepth_.release();
      pairedColor_.release();
      ++position_;
    }
  }

  std::int64_t position() const override { return position_; }
  Intrinsics intrinsics() const override { return intrinsics_; }
  bool hasGroundTruth() const override { return false; }
  SourceKind kind() const override { return live_ ? SourceKind::OpenNIDevice : SourceKind::Oni; }
  std::string location() const override { return location_; }

 private:
  // OpenNI2 keeps one device per URI: two sources opening the same path would share one
  // player, each read advancing both. So the recording is opened here and OpenNI2 is given
  // /proc/self/fd/N, a name unique while this source holds the descriptor (and short:
  // OpenNI2 truncates URIs at 255 characters).
  void openFile() {
    std::error_code error;
    if (!std::filesystem::is_regular_file(location_, error))
      throw Error("cannot play " + location_ + ": " +
                  (std::filesystem::exists(location_, error) ? "it is not a file" : "no such file"));
    file_.fd = ::open(location_.c_str(), O_RDONLY | O_CLOEXEC);
    if (file_.fd < 0) throw Error("cannot play " + location_ + ": " + std::strerror(errno));
    const std::string alias = "/proc/self/fd/" + std::to_string(file_.fd);
    uri_ = std::filesystem::exists(alias, error) ? alias : location_;
  }

  void start() {
    openDevice();
    createStreams();
    if (auto* playback = device_.getPlaybackControl()) {
      // Speed -1 ("manual") hands out the next recorded frame only when the previous one
      // was read: as fast as the caller reads, and none dropped, which speed 0 (the
      // player's fastest) would do since a stream holds only its latest frame.
      playback->setSpeed(-1.0f);
      playback->setRepeatEnabled(false);
      std::int64_t frames = playback->getNumberOfFrames(depth_);
      if (hasColor_) frames = std::min<std::int64_t>(frames, playback->getNumberOfFrames(color_));
      frameCount_ = std::max<std::int64_t>(frames, 0);
    }
    if (depth_.start() != openni::STATUS_OK)
      throw Error("cannot start the depth stream of " + location_ + ": " + extendedError());
    if (hasColor_ && color_.start() != openni::STATUS_OK)
      throw Error("cannot start the colour stream of " + location_ + ": " + extendedError());
    checkModes();
    position_ = 0;
    ended_ = false;
    // The OniFile player thread sets its running flag when it gets going; if the device
    // is closed before that (a source opened and dropped at once on a busy machine), the
    // flag is set again after close() cleared it, close() kills the thread after 3 s and
    // the process crashes later. A first frame proves the thread runs; it stays queued.
    if (!live_) waitForFrame(Clock::now() + kRecordingWait, false);
  }

  void stop() noexcept {
    depthQueue_.clear();
    colorQueue_.clear();
    pairedDepth_.release();
    pairedColor_.release();
    if (color_.isValid()) {
      color_.stop();
      color_.destroy();
    }
    if (depth_.isValid()) {
      depth_.stop();
      depth_.destroy();
    }
    if (device_.isValid()) device_.close();
  }

  void openDevice() {
    if (live_) {
      const std::string uri = liveDeviceUri();
      if (device_.open(uri.c_str()) != openni::STATUS_OK)
        throw Error("cannot open the OpenNI2 device " + uri + ": " + extendedError());
    } else if (device_.open(uri_.c_str()) != openni::STATUS_OK) {
      throw Error("cannot play " + location_ + ": OpenNI2 cannot open it as a recording: " + extendedError());
    }
    if (device_.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR))
      device_.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR);
    if (live_) device_.setDepthColorSyncEnabled(true);
  }

  // The URI of the device asked for: the first live one, or deviceUri_ if connected.
  std::string liveDeviceUri() const {
    const std::vector<OpenNIDeviceInfo> devices = liveDevices();
    if (deviceUri_.empty()) {
      if (devices.empty())
        throw Error(
            "no OpenNI2 device found: is the sensor plugged in and powered, and may this user open "
            "it (udev rules for /dev/bus/usb)? To play a recording, pass the path of an .oni file");
      return devices.front().uri;
    }
    for (const OpenNIDeviceInfo& device : devices)
      if (device.uri == deviceUri_) return device.uri;
    throw Error("no OpenNI2 device with URI \"" + deviceUri_ + "\" is connected (" + deviceList(devices) +
                "): is it plugged in and powered, and may this user open it (udev rules for /dev/bus/usb)?");
  }

  void createStreams() {
    if (!device_.hasSensor(openni::SENSOR_DEPTH) || depth_.create(device_, openni::SENSOR_DEPTH) != openni::STATUS_OK)
      throw Error("cannot use " + location_ + ": it has no depth stream (" + extendedError() + ")");
    hasColor_ = device_.hasSensor(openni::SENSOR_COLOR) &&
                color_.create(device_, openni::SENSOR_COLOR) == openni::STATUS_OK;
    if (live_) {
      // A recording's modes are fixed; a live sensor is asked for VGA at 30 Hz in the
      // formats this source reads, and not to mirror.
      chooseMode(depth_, {openni::PIXEL_FORMAT_DEPTH_1_MM, openni::PIXEL_FORMAT_DEPTH_100_UM});
      depth_.setMirroringEnabled(false);
      if (hasColor_) {
        chooseMode(color_, {openni::PIXEL_FORMAT_RGB888});
        color_.setMirroringEnabled(false);
      }
    }
    mirrored_ = depth_.getMirroringEnabled();
    colorMirrored_ = hasColor_ && color_.getMirroringEnabled();
  }

  static void chooseMode(openni::VideoStream& stream, std::initializer_list<openni::PixelFormat> formats) {
    const openni::Array<openni::VideoMode>& modes = stream.getSensorInfo().getSupportedVideoModes();
    for (openni::PixelFormat format : formats)
      for (int i = 0; i < modes.getSize(); ++i)
        if (modes[i].getPixelFormat() == format && modes[i].getResolutionX() == 640 &&
            modes[i].getResolutionY() == 480 && modes[i].getFps() == 30) {
          stream.setVideoMode(modes[i]);
          return;
        }
  }

  void checkModes() {
    const openni::VideoMode depthMode = depth_.getVideoMode();
    switch (depthMode.getPixelFormat()) {
      case openni::PIXEL_FORMAT_DEPTH_1_MM: metresPerUnit_ = kMillimetre; break;
      case openni::PIXEL_FORMAT_DEPTH_100_UM: metresPerUnit_ = 1e-4; break;
      default:
        throw Error("cannot use " + location_ + ": depth comes as " + pixelFormatName(depthMode.getPixelFormat()) +
                    ", not DEPTH_1_MM or DEPTH_100_UM");
    }
    const int width = depthMode.getResolutionX(), height = depthMode.getResolutionY();
    if (hasColor_) {
      const openni::VideoMode colorMode = color_.getVideoMode();
      if (colorMode.getPixelFormat() != openni::PIXEL_FORMAT_RGB888)
        throw Error("cannot use " + location_ + ": colour comes as " + pixelFormatName(colorMode.getPixelFormat()) +
                    ", not RGB888");
      if (colorMode.getResolutionX() != width || colorMode.getResolutionY() != height)
        throw Error("cannot use " + location_ + ": colour is " + std::to_string(colorMode.getResolutionX()) + "x" +
                    std::to_string(colorMode.getResolutionY()) + " but depth is " + std::to_string(width) + "x" +
                    std::to_string(height) + "; depth registered to colour needs both the same size");
    }
    const int fps = depthMode.getFps();
    pairingToleranceUs_ = fps > 0 ? 500000 / fps : 16667;

    if (hasColor_ && usableFov(color_.getHorizontalFieldOfView(), color_.getVerticalFieldOfView()))
      intrinsics_ = intrinsicsFromFov(width, height, color_.getHorizontalFieldOfView(), color_.getVerticalFieldOfView());
    else if (usableFov(depth_.getHorizontalFieldOfView(), depth_.getVerticalFieldOfView()))
      intrinsics_ = intrinsicsFromFov(width, height, depth_.getHorizontalFieldOfView(), depth_.getVerticalFieldOfView());
    else
      intrinsics_ = Intrinsics::kinectV1().resized(width, height);
    intrinsics_.validate(location_);
  }

  enum class Wait { Frame, Timeout, Interrupted };

  // One read: the next frame, End at the end of a recording, Timeout when a live device
  // sent nothing within `timeout`, Interrupted after interrupt() when `interruptible`.
  FrameRead readFrame(std::chrono::milliseconds timeout, bool interruptible) {
    FrameRead result;
    if (ended_ || (frameCount_ && position_ >= *frameCount_)) return result;
    const Clock::time_point deadline = Clock::now() + std::max(timeout, std::chrono::milliseconds(0));
    switch (readPair(deadline, interruptible)) {
      case Wait::Interrupted: result.status = ReadStatus::Interrupted; return result;
      case Wait::Timeout:
        if (live_) {
          result.status = ReadStatus::Timeout;
          return result;
        }
        ended_ = true;  // a recording short of its frame count: do not wait again per call
        return result;
      case Wait::Frame: break;
    }
    Frame frame;
    frame.index = position_;
    frame.timestamp = double(pairedDepth_.getTimestamp()) * 1e-6;
    frame.depth = convertDepth(pairedDepth_);
    frame.color = hasColor_ ? convertColor(pairedColor_) : Image<Rgb8>(frame.depth.width(), frame.depth.height());
    pairedDepth_.release();
    pairedColor_.release();
    ++position_;
    result.status = ReadStatus::Frame;
    result.frame = std::move(frame);
    return result;
  }

  // Waits for the next depth frame and its colour partner. A recording numbers the frames
  // of its streams alike, so partners share a frame index; a live sensor's counters are
  // independent, so there partners are the frames closest in time (within half a frame
  // period). A frame without a partner is dropped. A live device waits until `deadline`;
  // a recording up to kRecordingWait per frame (Timeout: it ended).
  Wait readPair(Clock::time_point deadline, bool interruptible) {
    for (;;) {
      if (!hasColor_ && !depthQueue_.empty()) {
        pairedDepth_ = depthQueue_.front();
        depthQueue_.pop_front();
        return Wait::Frame;
      }
      while (!depthQueue_.empty() && !colorQueue_.empty()) {
        const openni::VideoFrameRef& d = depthQueue_.front();
        const openni::VideoFrameRef& c = colorQueue_.front();
        const bool partners = live_ ? std::abs(std::int64_t(d.getTimestamp()) - std::int64_t(c.getTimestamp())) <=
                                          pairingToleranceUs_
                                    : d.getFrameIndex() == c.getFrameIndex();
        if (partners) {
          pairedDepth_ = d;
          pairedColor_ = c;
          depthQueue_.pop_front();
          colorQueue_.pop_front();
          return Wait::Frame;
        }
        const bool depthOlder = live_ ? d.getTimestamp() < c.getTimestamp() : d.getFrameIndex() < c.getFrameIndex();
        (depthOlder ? depthQueue_ : colorQueue_).pop_front();
      }
      const Wait wait = waitForFrame(live_ ? deadline : Clock::now() + kRecordingWait, interruptible);
      if (wait != Wait::Frame) return wait;
    }
  }

  // Queues the next frame of either stream. Waits in slices of kWaitSlice, so that an
  // interrupt() is seen soon; the frames already queued are kept either way.
  Wait waitForFrame(Clock::time_point deadline, bool interruptible) {
    openni::VideoStream* streams[2] = {&depth_, &color_};
    for (;;) {
      if (interruptible && interrupted_.exchange(false)) return Wait::Interrupted;
      const Clock::time_point now = Clock::now();
      const auto left = deadline > now ? std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now)
                                       : std::chrono::milliseconds(0);
      int ready = -1;
      const int sliceMs = int(std::min(left, kWaitSlice).count());
      const openni::Status status = openni::OpenNI::waitForAnyStream(streams, hasColor_ ? 2 : 1, &ready, sliceMs);
      if (status == openni::STATUS_TIME_OUT) {
        if (Clock::now() >= deadline) return Wait::Timeout;
        continue;
      }
      if (status != openni::STATUS_OK || ready < 0 || ready > 1)
        throw Error("waiting for a frame of " + location_ + " failed: " + extendedError());
      openni::VideoFrameRef frame;
      if (streams[ready]->readFrame(&frame) != openni::STATUS_OK)
        throw Error("cannot read a frame of " + location_ + ": " + extendedError());
      auto& queue = ready == 0 ? depthQueue_ : colorQueue_;
      queue.push_back(frame);
      // A stream that runs ahead of the other cannot have partners that far back.
      constexpr std::size_t kMaxQueued = 8;
      if (queue.size() > kMaxQueued) queue.pop_front();
      return Wait::Frame;
    }
  }

  void checkFrameSize(const openni::VideoFrameRef& frame, int bytesPerPixel, const char* what) const {
    if (frame.getWidth() != intrinsics_.width || frame.getHeight() != intrinsics_.height ||
        frame.getStrideInBytes() < frame.getWidth() * bytesPerPixel ||
        frame.getDataSize() < frame.getStrideInBytes() * frame.getHeight())
      throw Error(std::string("bad ") + what + " frame " + std::to_string(frame.getFrameIndex()) + " in " + location_ +
                  ": " + std::to_string(frame.getWidth()) + "x" + std::to_string(frame.getHeight()) +
                  " with " + std::to_string(frame.getDataSize()) + " bytes, expected " +
                  std::to_string(intrinsics_.width) + "x" + std::to_string(intrinsics_.height));
  }

  Image<float> convertDepth(const openni::VideoFrameRef& frame) const {
    checkFrameSize(frame, 2, "depth");
    Image<float> depth(frame.getWidth(), frame.getHeight());
    const auto* bytes = static_cast<const std::uint8_t*>(frame.getData());
    for (int y = 0; y < depth.height(); ++y) {
      const auto* in = reinterpret_cast<const std::uint16_t*>(bytes + std::size_t(y) * frame.getStrideInBytes());
      float* out = depth.row(y);
      for (int x = 0; x < depth.width(); ++x) {
        const int source = mirrored_ ? depth.width() - 1 - x : x;
        out[x] = depthFromUnits(in[source], metresPerUnit_);
      }
    }
    return depth;
  }

  Image<Rgb8> convertColor(const openni::VideoFrameRef& frame) const {
    checkFrameSize(frame, 3, "colour");
    Image<Rgb8> color(frame.getWidth(), frame.getHeight());
    const auto* bytes = static_cast<const std::uint8_t*>(frame.getData());
    for (int y = 0; y < color.height(); ++y) {
      const auto* in = reinterpret_cast<const openni::RGB888Pixel*>(bytes + std::size_t(y) * frame.getStrideInBytes());
      Rgb8* out = color.row(y);
      for (int x = 0; x < color.width(); ++x) {
        const openni::RGB888Pixel& p = in[colorMirrored_ ? color.width() - 1 - x : x];
        out[x] = Rgb8{p.r, p.g, p.b};
      }
    }
    return color;
  }

  // Declared first so that it is released last, after every OpenNI2 object below; it
  // outlives the reopening that seek() does.
  std::unique_ptr<OpenNIRuntimeLease> lease_;
  std::string location_;
  bool live_ = false;
  std::string deviceUri_;  // the live device asked for; empty: the first
  std::atomic<bool> interrupted_{false};
  FileDescriptor file_;  // the recording, held open so that uri_ stays unique
  std::string uri_;  // what OpenNI2 opens
  openni::Device device_;
  openni::VideoStream depth_;
  openni::VideoStream color_;
  bool hasColor_ = false;
  bool mirrored_ = false;
  bool colorMirrored_ = false;
  double metresPerUnit_ = kMillimetre;
  std::int64_t pairingToleranceUs_ = 16667;
  Intrinsics intrinsics_;
  std::optional<std::int64_t> frameCount_;
  std::int64_t position_ = 0;
  bool ended_ = false;
  std::deque<openni::VideoFrameRef> depthQueue_, colorQueue_;
  openni::VideoFrameRef pairedDepth_, pairedColor_;
};

}  // namespace

std::vector<OpenNIDeviceInfo> listOpenNIDevices() {
  OpenNIRuntimeLease lease;
  return liveDevices();
}

std::unique_ptr<FrameSource> openOpenNISource(const std::string& location) {
  if (location == "openni") return std::make_unique<OpenNISource>(location, true, std::string());
  if (location.rfind(kDevicePrefix, 0) == 0) {
    const std::string uri = location.substr(std::string(kDevicePrefix).size());
    if (uri.empty()) throw Error("cannot open " + location + ": no device URI after \"openni:\"");
    return std::make_unique<OpenNISource>(location, true, uri);
  }
  return std::make_unique<OpenNISource>(location, false, std::string());
}

}  // namespace hf::io

#if defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer))
// LeakSanitizer's documented hook, read at exit: the OpenNI2 runtime and its drivers keep
// some allocations for good; those are theirs and must not fail the sanitizer tests.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOpenNI2.so\nleak:libOniFile.so\nleak:libPS1080.so\nleak:libPSLink.so\nleak:libDummyDevice.so\n";
}
// Without this, every run that used OpenNI2 would end with a table of the suppressions,
// breaking the one-line error output of `hf`.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

#else  // HF_HAVE_OPENNI2

namespace hf::io {

std::vector<OpenNIDeviceInfo> listOpenNIDevices() { return {}; }

std::unique_ptr<FrameSource> openOpenNISource(const std::string& location) {
  throw Error("cannot open " + location +
              ": this build of HoughFusion was built without OpenNI2 (install libopenni2-dev and reconfigure)");
}

}  // namespace hf::io

#endif  // HF_HAVE_OPENNI2
