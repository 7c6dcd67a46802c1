#include "ui/train/TrainingPresets.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QStandardPaths>

#include "hf/core/Error.h"
#include "hf/forest/TrainingSchema.h"
#include "hf/io/ParameterJson.h"

namespace hf::ui {

namespace {

const QString kBuiltInPrefix = QStringLiteral("forest-");
const QString kResourceFolder = QStringLiteral(":/houghfusion/presets");

// Built-ins first in the thesis's order (Fast is the one to try first), then others.
int builtInRank(const QString& name) {
  if (name == QLatin1String("fast")) return 0;
  if (name == QLatin1String("standard")) return 1;
  return 2;
}

}  // namespace

TrainingPresets::TrainingPresets(QString builtInFolder, QString userFolder)
    : builtIn_(std::move(builtInFolder)), user_(std::move(userFolder)) {}

QString TrainingPresets::defaultBuiltInFolder() {
  const QString installed =
      QDir(QCoreApplication::applicationDirPath()).absoluteFilePath(QStringLiteral("../share/houghfusion/presets"));
  if (QFile::exists(installed + QStringLiteral("/forest-fast.json"))) return QDir::cleanPath(installed);
  return kResourceFolder;
}

QString TrainingPresets::defaultUserFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/presets");
}

std::vector<PresetEntry> TrainingPresets::list() const {
  std::vector<PresetEntry> builtIns, users;
  for (const QFileInfo& f : QDir(builtIn_).entryInfoList({kBuiltInPrefix + QStringLiteral("*.json")}, QDir::Files))
    builtIns.push_back({f.completeBaseName().mid(kBuiltInPrefix.size()), f.filePath(), true});
  std::stable_sort(builtIns.begin(), builtIns.end(), [](const PresetEntry& a, const PresetEntry& b) {
    return std::pair(builtInRank(a.name), a.name) < std::pair(builtInRank(b.name), b.name);
  });
  if (!user_.isEmpty())
    for (const QFileInfo& f : QDir(user_).entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
      users.push_back({f.completeBaseName(), f.filePath(), false});
  builtIns.insert(builtIns.end(), users.begin(), users.end());
  return builtIns;
}

forest::TrainingParameters TrainingPresets::load(const QString& name) const {
  for (const PresetEntry& entry : list()) {
    if (entry.name != name) continue;
    // Read through Qt so the built-in resource copy reads like a file.
    QFile file(entry.path);
    if (!file.open(QIODevice::ReadOnly))
      throw Error("cannot read preset " + entry.path.toStdString() + ": " + file.errorString().toStdString(),
                  ErrorKind::Io);
    const QByteArray text = file.readAll();
    const auto& schema = forest::trainingSchema();
    return io::parametersFromJson(std::string_view(text.constData(), std::size_t(text.size())),
                                  entry.path.toStdString(), schema, schema.defaults());
  }
  throw Error("no training preset '" + name.toStdString() + "'");
}

QString TrainingPresets::save(const QString& name, const forest::TrainingParameters& parameters) const {
  static const QRegularExpression allowed(QStringLiteral("^[A-Za-z0-9_][A-Za-z0-9 _-]{0,63}$"));
  if (!allowed.match(name).hasMatch())
    throw Error("preset name '" + name.toStdString() +
                "': use up to 64 letters, digits, spaces, '-' or '_', starting with a letter, digit or '_'");
  for (const PresetEntry& entry : list())
    if (entry.builtIn && entry.name.compare(name, Qt::CaseInsensitive) == 0)
      throw Error("preset name '" + name.toStdString() + "' is a built-in preset's; choose another");
  if (!QDir().mkpath(user_))
    throw Error("cannot create the preset folder " + user_.toStdString(), ErrorKind::Io);
  const QString path = QDir(user_).filePath(name + QStringLiteral(".json"));
  const auto& schema = forest::trainingSchema();
  schema.validate(parameters);
  io::writeParameterFile(path.toStdString(), schema, parameters, {{"_source", "saved from the houghfusion window"}});
  return path;
}

bool TrainingPresets::remove(const QString& name) const {
  for (const PresetEntry& entry : list())
    if (!entry.builtIn && entry.name == name) return QFile::remove(entry.path);
  return false;
}

}  // namespace hf::ui
