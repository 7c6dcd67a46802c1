#pragma once
// File menu: open a folder, an .oni recording, a synthetic preset or scene file, a live
// OpenNI2 device, an annotation project, recent sources; save the project; write
// training data (start / stop); quit. Opening anything asks first about unsaved
// annotation changes.

#include <QObject>
#include <QString>

#include "ui/actions/ActionContext.h"
#include "ui/engine/EngineTypes.h"

class QAction;
class QMenu;

namespace hf::ui {

/// The synthetic sources the File ▸ Open synthetic list offers: "synth:<preset>" for each preset.
QStringList syntheticSourceNames();

class FileActions : public QObject {
  Q_OBJECT

 public:
  FileActions(const ActionContext& context, QMenu* menu, QObject* parent = nullptr);

  /// The request for opening `location` with the settings' device and pose choice.
  OpenRequest requestFor(const QString& location) const;
  /// Opens `location` and records it among the recent sources.
  void openLocation(const QString& location);
  /// Opens an annotation project file (its source with it).
  void openProject(const QString& path);
  QAction* writeAction() const { return write_; }

 private:
  void openFolder();
  void openRecording();
  void openSynthetic();
  void openLiveDevice();
  void toggleWriting();
  void saveProjectAs();
  bool mayCloseProject();
  void rebuildRecent();

  ActionContext context_;
  QMenu* recent_ = nullptr;
  QAction* write_ = nullptr;
};

}  // namespace hf::ui
