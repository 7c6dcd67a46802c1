#include "ui/annotation/ProjectStore.h"

#include <QFileDialog>
#include <QMessageBox>
#include <exception>

namespace hf::ui {

namespace {
// The project as written to `file`: a source on disk is written relative to the file's
// folder (readProjectFile resolves it back), so a project folder can move as a whole.
annotate::AnnotationProject forFile(const annotate::AnnotationProject& project, const std::filesystem::path& file) {
  annotate::AnnotationProject written = project;
  std::error_code error;
  if (!project.source.empty() && std::filesystem::exists(project.source, error)) {
    const auto source = std::filesystem::absolute(project.source, error).lexically_normal();
    const auto folder = std::filesystem::absolute(file, error).parent_path().lexically_normal();
    const auto relative = source.lexically_relative(folder);
    if (!error && !relative.empty()) written.source = relative.string();
  }
  return written;
}
}  // namespace

ProjectStore::ProjectStore(QObject* parent) : QObject(parent) {
  autosave_.setSingleShot(true);
  autosave_.setInterval(kAutosaveDelayMs);
  connect(&autosave_, &QTimer::timeout, this, [this] { save(); });
}

ProjectStore::~ProjectStore() {
  // A change made just before the window closed is not lost with the store.
  if (autosave_.isActive() && !path_.empty()) save();
}

void ProjectStore::setNew(annotate::AnnotationProject project) {
  autosave_.stop();
  project_ = std::move(project);
  path_.clear();
  lastSaveFailed_ = false;
  setDirty(true);
}

bool ProjectStore::open(const std::filesystem::path& path, QString* error) {
  try {
    annotate::AnnotationProject project = annotate::readProjectFile(path);
    autosave_.stop();
    project_ = std::move(project);
    path_ = path;
    lastSaveFailed_ = false;
    setDirty(false);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool ProjectStore::save(QString* error) {
  autosave_.stop();
  QString message;
  if (path_.empty()) {
    message = tr("the project has no file yet: choose where to save it");
  } else {
    try {
      annotate::writeProjectFile(path_, forFile(project_, path_));
      lastSaveFailed_ = false;
      setDirty(false);
      emit saved(QString::fromStdString(path_.string()));
      return true;
    } catch (const std::exception& e) {
      message = QString::fromStdString(e.what());
    }
  }
  lastSaveFailed_ = true;
  if (error) *error = message;
  emit saveFailed(message);
  return false;
}

bool ProjectStore::saveAs(const std::filesystem::path& path, QString* error) {
  const std::filesystem::path previous = path_;
  path_ = path;
  if (save(error)) return true;
  path_ = previous;
  return false;
}

void ProjectStore::modify(const std::function<void(annotate::AnnotationProject&)>& change) {
  change(project_);
  markDirty();
}

void ProjectStore::recordEdit(const SessionEdit& edit, std::int64_t frame) {
  const annotate::BoxEdit next = toProjectEdit(edit, frame);
  const int id = edit.box.id;
  auto editedId = [](const annotate::BoxEdit& e) { return e.kind == annotate::BoxEdit::Kind::Set ? e.box.id : e.removeId; };
  // The last edit of the same box at the same frame is superseded by this one: applying
  // both in order gives what applying this one alone gives.
  if (!project_.edits.empty() && project_.edits.back().firstFrame == frame && editedId(project_.edits.back()) == id)
    project_.edits.back() = next;
  else
    project_.edits.push_back(next);
  markDirty();
}

void ProjectStore::setAutosaveDelay(int milliseconds) { autosave_.setInterval(milliseconds); }

void ProjectStore::markDirty() {
  setDirty(true);
  if (!path_.empty()) autosave_.start();
}

void ProjectStore::setDirty(bool dirty) {
  if (dirty == dirty_) return;
  dirty_ = dirty;
  emit dirtyChanged(dirty);
}

bool ProjectStore::flush() {
  if (autosave_.isActive()) return save();
  return !dirty_;
}

bool ProjectStore::maybeClose() {
  if (!dirty_) return true;
  // A pending autosave is what the user expects to happen anyway.
  if (!path_.empty() && !lastSaveFailed_ && save()) return true;
  const QString what = path_.empty()
                           ? tr("The annotation project has not been saved yet.")
                           : tr("The last changes to %1 could not be saved.").arg(QString::fromStdString(path_.string()));
  const UnsavedChoice choice = prompt_ ? prompt_(what) : UnsavedChoice::Cancel;
  switch (choice) {
    case UnsavedChoice::Save: {
      if (!path_.empty()) return save();
      const auto path = pathPrompt_ ? pathPrompt_() : std::nullopt;
      return path && saveAs(*path);
    }
    case UnsavedChoice::Discard:
      autosave_.stop();
      setDirty(false);
      return true;
    case UnsavedChoice::Cancel: return false;
  }
  return false;
}

ProjectStore::Prompt ProjectStore::messageBoxPrompt(QWidget* parent) {
  return [parent](const QString& message) {
    const auto answer = QMessageBox::warning(parent, tr("Unsaved annotation project"), message,
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                             QMessageBox::Save);
    if (answer == QMessageBox::Save) return UnsavedChoice::Save;
    if (answer == QMessageBox::Discard) return UnsavedChoice::Discard;
    return UnsavedChoice::Cancel;
  };
}

ProjectStore::PathPrompt ProjectStore::fileDialogPathPrompt(QWidget* parent) {
  return [parent]() -> std::optional<std::filesystem::path> {
    const QString file = QFileDialog::getSaveFileName(parent, tr("Save the annotation project"), {},
                                                      tr("Annotation project (*.json)"));
    if (file.isEmpty()) return std::nullopt;
    return std::filesystem::path(file.toStdString());
  };
}

}  // namespace hf::ui
