#pragma once
// Every persistent setting of the window, as typed keys in this one header (CloudCompare's
// ccPersistentSettings.h, Tiled's typed preferences). A key names its QSettings path and
// its default; read and write go through get()/set() so a value's type cannot drift.
//
//   QSettings store;
//   const QString device = settings::get(store, settings::kDevice);
//   settings::set(store, settings::kRecentSources, list);

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <QVariant>

namespace hf::ui::settings {

template <class T>
struct Key {
  const char* path;
  T fallback;
};

/// The value stored under `key`, or its default when absent or of another type.
template <class T>
T get(const QSettings& store, const Key<T>& key) {
  const QVariant value = store.value(QLatin1String(key.path));
  return value.isValid() && value.canConvert<T>() ? value.value<T>() : key.fallback;
}

template <class T>
void set(QSettings& store, const Key<T>& key, const T& value) {
  store.setValue(QLatin1String(key.path), QVariant::fromValue(value));
}

/// Sources opened, newest first (at most kMaxRecentSources).
inline const Key<QStringList> kRecentSources{"sources/recent", {}};
inline constexpr int kMaxRecentSources = 10;
/// The folder the File ▸ Open dialog starts in.
inline const Key<QString> kOpenFolder{"sources/openFolder", {}};
/// Integrate at the source's ground-truth poses when it has them, instead of tracking.
inline const Key<bool> kGroundTruthPoses{"sources/groundTruthPoses", false};
/// The parent folder training data was last written under.
inline const Key<QString> kTrainingDataFolder{"output/trainingDataFolder", {}};
/// QMainWindow::saveState() and saveGeometry() of the window.
inline const Key<QByteArray> kWindowState{"layout/windowState", {}};
inline const Key<QByteArray> kWindowGeometry{"layout/windowGeometry", {}};
/// The engine's compute device: "auto", "cpu", "cuda" or "cuda:N".
inline const Key<QString> kDevice{"engine/device", QStringLiteral("auto")};
/// Playback speed, x real time; 0: as fast as the engine goes.
inline const Key<double> kPlaybackSpeed{"playback/speed", 1.0};
/// Lengths in the depth readout: "m" or "mm".
inline const Key<QString> kLengthUnit{"units/length", QStringLiteral("m")};

/// `location` put first in the recent list (moved if present), trimmed to kMaxRecentSources.
QStringList withRecent(QStringList recent, const QString& location);

}  // namespace hf::ui::settings
