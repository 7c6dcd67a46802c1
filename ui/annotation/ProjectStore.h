#pragma once
// ProjectStore: the annotation project file of the window (annotate::AnnotationProject,
// docs/annotate.md "Project file"). Changes are autosaved to the project file itself a
// moment after the last one (debounced) and on close; every write is atomic
// (annotate::writeProjectFile: a temporary file renamed over the old one), so a crash or
// a full disk mid-save leaves the previous file intact. The project is "dirty" while a
// change is not on disk: a save is pending or failed, or the project has no file yet.
// Closing or opening another project asks through an injectable prompt
// (Save / Discard / Cancel), so the question is testable without a dialog.

#include <QObject>
#include <QString>
#include <QTimer>
#include <filesystem>
#include <functional>
#include <optional>

#include "ui/annotation/BoxDocument.h"
#include "hf/annotate/AnnotationProject.h"

class QWidget;

namespace hf::ui {

enum class UnsavedChoice { Save, Discard, Cancel };

class ProjectStore : public QObject {
  Q_OBJECT
 public:
  /// Asks what to do with unsaved changes; the argument says what is unsaved.
  using Prompt = std::function<UnsavedChoice(const QString& message)>;
  /// Asks where to save a project that has no file yet; nullopt: cancelled.
  using PathPrompt = std::function<std::optional<std::filesystem::path>()>;

  /// Autosave delay after the last change, milliseconds.
  static constexpr int kAutosaveDelayMs = 2000;

  explicit ProjectStore(QObject* parent = nullptr);
  ~ProjectStore() override;

  const annotate::AnnotationProject& project() const { return project_; }
  /// The project file; empty for a project not saved yet.
  const std::filesystem::path& path() const { return path_; }
  bool isDirty() const { return dirty_; }

  /// Starts a project with no file (dirty until saved).
  void setNew(annotate::AnnotationProject project);
  /// Reads a project file; false with `error` set (naming the file and field) when it
  /// cannot be read. Does not ask about unsaved changes (call maybeClose() first).
  bool open(const std::filesystem::path& path, QString* error);
  /// Writes the project now (atomic); false with the message on failure (also emitted
  /// as saveFailed). With no path, fails.
  bool save(QString* error = nullptr);
  /// Writes to `path` and makes it the project's file.
  bool saveAs(const std::filesystem::path& path, QString* error = nullptr);

  /// Changes the project (settings, source, ...) and schedules the autosave.
  void modify(const std::function<void(annotate::AnnotationProject&)>& change);
  /// Records a box edit of the document holding from `frame` on (consecutive edits of
  /// one box at one frame replace each other, so a drag leaves one edit) and schedules
  /// the autosave.
  void recordEdit(const SessionEdit& edit, std::int64_t frame);

  void setAutosaveDelay(int milliseconds);
  void setPrompt(Prompt prompt) { prompt_ = std::move(prompt); }
  void setPathPrompt(PathPrompt prompt) { pathPrompt_ = std::move(prompt); }
  /// A prompt and a path prompt with message boxes / a file dialog over `parent`.
  static Prompt messageBoxPrompt(QWidget* parent);
  static PathPrompt fileDialogPathPrompt(QWidget* parent);

  /// Before closing the project (quit, open another): true when it may close. A clean
  /// project closes; a dirty one with a file and a pending autosave is saved; otherwise
  /// the prompt decides (Save: saved, asking for a path if needed; Discard; Cancel: false).
  bool maybeClose();
  /// Saves a pending autosave now (quit); true when nothing is left unsaved on disk.
  bool flush();

 signals:
  void saved(const QString& path);
  void saveFailed(const QString& message);
  void dirtyChanged(bool dirty);

 private:
  void markDirty();
  void setDirty(bool dirty);

  annotate::AnnotationProject project_;
  std::filesystem::path path_;
  bool dirty_ = false;
  bool lastSaveFailed_ = false;
  QTimer autosave_;
  Prompt prompt_;
  PathPrompt pathPrompt_;
};

}  // namespace hf::ui
