#include "ui/detect/DetectionTypes.h"

namespace hf::ui {

void registerDetectionTypes() {
  registerEngineTypes();  // PlaybackStats, ErrorKind
  qRegisterMetaType<DetectOpenRequest>();
  qRegisterMetaType<HoughCellRequest>();
  qRegisterMetaType<DetectionFramePtr>();
  qRegisterMetaType<DetectionInfo>();
  qRegisterMetaType<OrientationChoice>();
}

}  // namespace hf::ui
