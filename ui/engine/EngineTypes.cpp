#include "ui/engine/EngineTypes.h"

namespace hf::ui {

void registerEngineTypes() {
  qRegisterMetaType<SnapshotPtr>();
  qRegisterMetaType<RenderPtr>();
  qRegisterMetaType<OpenRequest>();
  qRegisterMetaType<SourceInfo>();
  qRegisterMetaType<PlaybackStats>();
  qRegisterMetaType<RenderRequest>();
  qRegisterMetaType<VolumeInfo>();
  qRegisterMetaType<PlaceRequest>();
  qRegisterMetaType<PlaceInViewRequest>();
  qRegisterMetaType<annotate::WorldBox>();
  qRegisterMetaType<annotate::PlacementResult>();
  qRegisterMetaType<session::WriterStatus>();
  qRegisterMetaType<ErrorKind>();
}

}  // namespace hf::ui
