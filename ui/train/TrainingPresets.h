#pragma once
// TrainingPresets: the training presets the Train page offers. Built-in ones are the
// files forest-<name>.json (Fast, Standard: thesis Tables 7.2 and 7.1) read from
//   1. <executable>/../share/houghfusion/presets, where the package installs them
//      (an installed copy a user or packager edits is the one that counts), else
//   2. the copy built into the program from resources/presets (:/houghfusion/presets in
//      resources/houghfusion.qrc), so a build tree or a moved binary needs no source tree.
// User presets are <name>.json in QStandardPaths::AppDataLocation/presets. Every file is
// read and written through the training schema (io/ParameterJson.h), so a preset holding
// an unknown key or a value out of range is refused with the file and field named.

#include <QString>
#include <vector>

#include "hf/forest/TrainingParameters.h"

namespace hf::ui {

struct PresetEntry {
  QString name;  ///< "fast", "standard" or the user's name
  QString path;  ///< the file (":/..." for a built-in one)
  bool builtIn = false;
};

class TrainingPresets {
 public:
  /// Presets from `builtInFolder` (forest-*.json) and `userFolder` (*.json).
  TrainingPresets(QString builtInFolder, QString userFolder);
  /// The installed folder when present, else the built-in resource folder.
  static QString defaultBuiltInFolder();
  /// QStandardPaths::AppDataLocation/presets.
  static QString defaultUserFolder();

  const QString& builtInFolder() const { return builtIn_; }
  const QString& userFolder() const { return user_; }
  /// Built-in presets (fast, standard, others found), then the user's by name.
  std::vector<PresetEntry> list() const;
  /// The preset's parameters, from the schema's defaults plus the file's values; throws
  /// hf::Error naming the file and field, or for an unknown name.
  forest::TrainingParameters load(const QString& name) const;
  /// Writes `parameters` as the user preset `name` (letters, digits, space, '-', '_'; not a
  /// built-in name) and returns its path; throws hf::Error when the name is not allowed or
  /// writing fails.
  QString save(const QString& name, const forest::TrainingParameters& parameters) const;
  /// Deletes the user preset `name`; false when there is none.
  bool remove(const QString& name) const;

 private:
  QString builtIn_, user_;
};

}  // namespace hf::ui
