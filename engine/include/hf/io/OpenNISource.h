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

#include <memory>
#include <string>

#include "hf/io/FrameSource.h"

namespace hf::io {

/// Opens an .oni file, or the first live OpenNI2 device for "openni". Throws hf::Error
/// when the file cannot be played, no device is connected, or the build has no OpenNI2.
std::unique_ptr<FrameSource> openOpenNISource(const std::string& location);

}  // namespace hf::io
