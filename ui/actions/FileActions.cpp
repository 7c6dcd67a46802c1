#include "ui/actions/FileActions.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "hf/Config.h"
#include "hf/io/OpenNISource.h"
#include "hf/synth/Presets.h"
#include "ui/annotation/ProjectStore.h"
#include "ui/app/AnnotationController.h"
#include "ui/app/MainWindow.h"
#include "ui/app/Settings.h"
#include "ui/engine/EngineController.h"

namespace hf::ui {

QStringList syntheticSourceNames() {
  QStringList names;
  for (const std::string& preset : synth::presetNames())
    names << QStringLiteral("synth:") + QString::fromStdString(preset);
  return names;
}

FileActions::FileActions(const ActionContext& context, QMenu* menu, QObject* parent)
    : QObject(parent), context_(context) {
  QAction* open = menu->addAction(tr("&Open folder…"), this, &FileActions::openFolder);
  open->setShortcut(QKeySequence::Open);
  open->setToolTip(tr("A TUM, 7-Scenes or dataset folder"));
  menu->addAction(tr("Open &recording…"), this, &FileActions::openRecording)
      ->setToolTip(tr("An OpenNI2 .oni recording"));
  menu->addAction(tr("Open &synthetic…"), this, &FileActions::openSynthetic)
      ->setToolTip(tr("A synthetic preset or scene file, rendered frame by frame"));
  menu->addAction(tr("&Live device…"), this, &FileActions::openLiveDevice);
  menu->addAction(tr("Open &project…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(context_.window, tr("Open an annotation project"),
                                                      settings::get(*context_.settings, settings::kOpenFolder),
                                                      tr("Annotation projects (*.json)"));
    if (!path.isEmpty()) openProject(path);
  });
  recent_ = menu->addMenu(tr("&Recent sources"));
  rebuildRecent();
  menu->addSeparator();
  QAction* save = menu->addAction(tr("&Save project"), this, [this] {
    context_.window->annotation()->startProject();
    ProjectStore* store = context_.window->annotation()->project();
    QString error;
    if (store->path().empty())
      saveProjectAs();
    else if (!store->save(&error))
      QMessageBox::warning(context_.window, tr("Save project"), error);
  });
  save->setShortcut(QKeySequence::Save);
  menu->addAction(tr("Save project &as…"), this, &FileActions::saveProjectAs);
  menu->addSeparator();
  write_ = menu->addAction(tr("&Write training data…"), this, &FileActions::toggleWriting);
  write_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_W));
  write_->setEnabled(false);
  menu->addSeparator();
  QAction* close = menu->addAction(tr("&Close source"), context_.engine, &EngineController::close);
  close->setEnabled(false);
  QAction* quit = menu->addAction(tr("&Quit"), context_.window, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  connect(context_.engine, &EngineController::opened, this, [this, close] {
    write_->setEnabled(true);
    close->setEnabled(true);
  });
  connect(context_.engine, &EngineController::closed, this, [this, close] {
    write_->setEnabled(false);
    close->setEnabled(false);
  });
  connect(context_.engine, &EngineController::writerChanged, this, [this](const session::WriterStatus& status) {
    write_->setText(status.active ? tr("Stop &writing training data") : tr("&Write training data…"));
  });
}

OpenRequest FileActions::requestFor(const QString& location) const {
  OpenRequest request;
  request.location = location;
  request.device = settings::get(*context_.settings, settings::kDevice);
  request.groundTruthPoses = settings::get(*context_.settings, settings::kGroundTruthPoses);
  return request;
}

bool FileActions::mayCloseProject() { return context_.window->annotation()->mayClose(); }

void FileActions::openLocation(const QString& location) {
  if (!mayCloseProject()) return;
  context_.engine->open(requestFor(location));
  settings::set(*context_.settings, settings::kRecentSources,
                settings::withRecent(settings::get(*context_.settings, settings::kRecentSources), location));
  rebuildRecent();
}

void FileActions::openProject(const QString& path) {
  if (!mayCloseProject()) return;
  OpenRequest request = requestFor(QString());
  request.projectPath = path;
  context_.engine->open(request);
}

void FileActions::saveProjectAs() {
  const QString path = QFileDialog::getSaveFileName(context_.window, tr("Save the annotation project"), QString(),
                                                    tr("Annotation projects (*.json)"));
  if (path.isEmpty()) return;
  context_.window->annotation()->startProject();
  QString error;
  if (!context_.window->annotation()->project()->saveAs(path.toStdString(), &error))
    QMessageBox::warning(context_.window, tr("Save project"), error);
}

void FileActions::openFolder() {
  const QString folder =
      QFileDialog::getExistingDirectory(context_.window, tr("Open a TUM, 7-Scenes or dataset folder"),
                                        settings::get(*context_.settings, settings::kOpenFolder));
  if (folder.isEmpty()) return;
  settings::set(*context_.settings, settings::kOpenFolder, QFileInfo(folder).absolutePath());
  openLocation(folder);
}

void FileActions::openRecording() {
  const QString file = QFileDialog::getOpenFileName(context_.window, tr("Open an OpenNI2 recording"),
                                                    settings::get(*context_.settings, settings::kOpenFolder),
                                                    tr("OpenNI2 recordings (*.oni)"));
  if (file.isEmpty()) return;
  settings::set(*context_.settings, settings::kOpenFolder, QFileInfo(file).absolutePath());
  openLocation(file);
}

void FileActions::openSynthetic() {
  QStringList items = syntheticSourceNames();
  items << tr("Scene file…");
  bool ok = false;
  const QString choice = QInputDialog::getItem(
      context_.window, tr("Open synthetic"),
      tr("A preset (add /<sequence> for one of its sequences), or a scene file:"), items, 0, true, &ok);
  if (!ok || choice.isEmpty()) return;
  if (choice == items.back()) {
    const QString file =
        QFileDialog::getOpenFileName(context_.window, tr("Scene file"), QString(), tr("Scene files (*.json)"));
    if (!file.isEmpty()) openLocation(file);
    return;
  }
  openLocation(choice);
}

void FileActions::openLiveDevice() {
  if (!HF_HAVE_OPENNI2) {
    QMessageBox::information(context_.window, tr("Live device"),
                             tr("This build has no OpenNI2, so it cannot read live devices. Install libopenni2-dev "
                                "(scripts/install-deps) and build again."));
    return;
  }
  std::vector<io::OpenNIDeviceInfo> devices;
  try {
    devices = io::listOpenNIDevices();
  } catch (const Error& e) {
    QMessageBox::warning(context_.window, tr("Live device"), QString::fromStdString(e.what()));
    return;
  }
  if (devices.empty()) {
    QMessageBox::information(context_.window, tr("Live device"),
                             tr("No OpenNI2 device is connected. Plug in a Kinect v1, PrimeSense or Xtion sensor "
                                "and try again."));
    return;
  }
  QStringList names;
  for (const io::OpenNIDeviceInfo& device : devices)
    names << QStringLiteral("%1 %2 (%3)")
                 .arg(QString::fromStdString(device.vendor), QString::fromStdString(device.name),
                      QString::fromStdString(device.uri));
  int chosen = 0;
  if (devices.size() > 1) {
    bool ok = false;
    const QString name = QInputDialog::getItem(context_.window, tr("Live device"), tr("Device:"), names, 0, false, &ok);
    if (!ok) return;
    chosen = int(names.indexOf(name));
  }
  openLocation(QStringLiteral("openni:") + QString::fromStdString(devices[std::size_t(chosen)].uri));
}

void FileActions::toggleWriting() {
  if (context_.engine->writer().active) {
    context_.engine->stopWriting();
    return;
  }
  const QString folder =
      QFileDialog::getExistingDirectory(context_.window, tr("Write training data to (a new or empty folder)"),
                                        settings::get(*context_.settings, settings::kTrainingDataFolder));
  if (folder.isEmpty()) return;
  settings::set(*context_.settings, settings::kTrainingDataFolder, QFileInfo(folder).absolutePath());
  context_.engine->startWriting(folder);
}

void FileActions::rebuildRecent() {
  recent_->clear();
  const QStringList recent = settings::get(*context_.settings, settings::kRecentSources);
  for (const QString& location : recent)
    recent_->addAction(location, this, [this, location] { openLocation(location); });
  recent_->setEnabled(!recent.isEmpty());
}

}  // namespace hf::ui
