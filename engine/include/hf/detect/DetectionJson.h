#pragma once
// One frame's detections as one line of JSON (what `hf detect` prints per frame):
//
//   {"frame":3,"timestamp":0.1,"valid_pixels":30512,"votes":812.5,"detections":[
//    {"class":1,"score":0.21,"centre":[x,y,z],"orientation":[qx,qy,qz,qw],"size":[sx,sy,sz]}]}
//
// centre: camera frame, metres; orientation: rotation of T_camera_object, scalar last;
// size: box edge lengths, metres; score: normalised vote mass in [0, 1]; votes: the
// frame's vote mass; detections strongest first.

#include <cstdint>
#include <string>

#include "hf/detect/Detection.h"

namespace hf::detect {

/// The JSON object above, on one line without a newline; `timestamp` in seconds.
std::string detectionsToJson(std::int64_t frameIndex, double timestamp, const FrameDetections& found);

}  // namespace hf::detect
