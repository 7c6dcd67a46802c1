#pragma once
// Reading the dataset folder being written, for the review's scrubbing: a reader on its
// own thread (PNG decoding never runs on the GUI thread) that answers the newest request
// and drops the ones it overtook, as the model view's renders do. The folder is scanned
// again when a frame past its last known one is asked for (it grows while writing).

#include <QObject>
#include <QImage>
#include <QString>
#include <QStringList>
#include <QThread>
#include <memory>
#include <optional>

#include "hf/io/DatasetFrame.h"

namespace hf::ui {

/// One written frame as the review shows it.
struct WrittenFrame {
  QString folder;
  qint64 index = 0;       ///< frame number in the dataset (0 .. count-1)
  qint64 count = 0;       ///< frames in the folder when it was read
  QImage overlay;         ///< colour with the mask over it
  std::vector<io::ObjectAnnotation> objects;
  QString error;          ///< the engine's message when it could not be read
};
using WrittenFramePtr = std::shared_ptr<const WrittenFrame>;

class WrittenFrameReader : public QObject {
  Q_OBJECT
 public slots:
  /// Reads frame `index` of dataset folder `folder`; requests that pile up are merged.
  void read(const QString& folder, qint64 index);

 signals:
  void frameRead(const hf::ui::WrittenFramePtr& frame);

 private:
  void readNewest();
  std::optional<std::pair<QString, qint64>> pending_;
  bool scheduled_ = false;
  struct Cache;
  std::shared_ptr<Cache> cache_;
};

/// The GUI thread's handle: owns the reader's thread.
class WrittenFrames : public QObject {
  Q_OBJECT
 public:
  explicit WrittenFrames(QObject* parent = nullptr);
  ~WrittenFrames() override;
  void read(const QString& folder, qint64 index) { emit commandRead(folder, index); }

 signals:
  void frameRead(const hf::ui::WrittenFramePtr& frame);
  void commandRead(const QString& folder, qint64 index);

 private:
  QThread thread_;
};

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::ui::WrittenFramePtr)
