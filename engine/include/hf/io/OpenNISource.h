#pragma once
// FrameSource over OpenNI2: playback of an .oni recording or the first live sensor
// (Kinect v1, PrimeSense, Xtion through the PS1080 driver).
//
// Frames: colour RGB888, depth in metres (device millimetres x 0.001), timestamp in
// seconds of the device clock, each depth frame paired with the colour frame recorded
// with it. Depth is registered to colour (IMAGE_REGISTRATION_DEPTH_TO_COLOR) wherever the
// device supports it; a recording keeps the registration it was made with. Images are
// un-mirrored when the device or recording mirrors them, so x points right as in every
// other source.
//
// Intrinsics come from the field of view that OpenNI2 reports (it stores no focal
// lengths): fx = width / (2 tan(hfov / 2)), fy = height / (2 tan(vfov / 2)), principal
// point at the image centre ((width - 1) / 2, (height - 1) / 2). The colour stream's FOV
// is used when reported, because registered depth pixels lie in the colour camera;
// otherwise the depth stream's.
//
// Recordings play as fast as the caller reads (no frame is dropped), do not repeat at the
// end, report their frame count and can seek; a live device has no frame count and
// cannot seek.
//
// read(timeout) waits in slices of at most 50 ms, so interrupt() from another thread ends
// a wait within about that long; a live device returns Timeout when no frame came in
// time. next() waits up to 5 s for a live frame (then throws) and, on a live device,
// throws hf::Cancelled when interrupted. A recording never times out: a wait of 2 s for
// its next frame means it ended.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hf/io/FrameSource.h"

namespace hf::io {

/// A connected OpenNI2 sensor (recordings are not listed).
struct OpenNIDeviceInfo {
  std::string uri;     ///< what to open: "openni:" + uri, e.g. "openni:1d27/0601@1/4"
  std::string name;    ///< e.g. "PS1080"
  std::string vendor;  ///< e.g. "PrimeSense"
  int usbVendorId = 0;
  int usbProductId = 0;
};

/// The live OpenNI2 devices connected now; empty when there is none or the build has no
/// OpenNI2. Throws hf::Error when the OpenNI2 runtime cannot start (missing drivers).
std::vector<OpenNIDeviceInfo> listOpenNIDevices();

/// Opens an .oni file, the first live OpenNI2 device for "openni", or the device with a
/// given URI for "openni:<uri>" (see listOpenNIDevices). Throws hf::Error when the file
/// cannot be played, no (such) device is connected, or the build has no OpenNI2.
std::unique_ptr<FrameSource> openOpenNISource(const std::string& location);

}  // namespace hf::io
