#include "ui/review/WrittenFrames.h"

#include <exception>

#include "hf/core/Error.h"
#include "hf/io/DatasetReader.h"
#include "ui/views/ImageConversion.h"

namespace hf::ui {

namespace {
constexpr float kMaskOpacity = 0.6f;  // as the mask dock
}

struct WrittenFrameReader::Cache {
  QString folder;
  std::unique_ptr<io::DatasetReader> reader;
};

void WrittenFrameReader::read(const QString& folder, qint64 index) {
  pending_ = std::make_pair(folder, index);
  if (scheduled_) return;
  scheduled_ = true;
  QMetaObject::invokeMethod(this, &WrittenFrameReader::readNewest, Qt::QueuedConnection);
}

void WrittenFrameReader::readNewest() {
  scheduled_ = false;
  if (!pending_) return;
  const auto [folder, index] = *pending_;
  pending_.reset();
  auto frame = std::make_shared<WrittenFrame>();
  frame->folder = folder;
  frame->index = index;
  try {
    if (!cache_) cache_ = std::make_shared<Cache>();
    if (!cache_->reader || cache_->folder != folder || index >= cache_->reader->frameCount()) {
      cache_->reader = std::make_unique<io::DatasetReader>(folder.toStdString());
      cache_->folder = folder;
    }
    frame->count = cache_->reader->frameCount();
    HF_REQUIRE(index >= 0 && index < frame->count, "no frame " + std::to_string(index) + " in " +
                                                        folder.toStdString() + " (it has " +
                                                        std::to_string(frame->count) + ")");
    const io::DatasetFrame data = cache_->reader->read(index);
    frame->overlay = data.mask.empty() ? toQImage(data.color) : maskOverlay(data.color, data.mask, kMaskOpacity);
    frame->objects = data.objects;
  } catch (const std::exception& e) {
    frame->error = QString::fromStdString(e.what());
  }
  emit frameRead(frame);
}

WrittenFrames::WrittenFrames(QObject* parent) : QObject(parent) {
  qRegisterMetaType<WrittenFramePtr>();
  auto* reader = new WrittenFrameReader;
  reader->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, reader, &QObject::deleteLater);
  connect(this, &WrittenFrames::commandRead, reader, &WrittenFrameReader::read, Qt::QueuedConnection);
  connect(reader, &WrittenFrameReader::frameRead, this, &WrittenFrames::frameRead, Qt::QueuedConnection);
  thread_.setObjectName(QStringLiteral("review-reader"));
  thread_.start();
}

WrittenFrames::~WrittenFrames() {
  thread_.quit();
  thread_.wait();
}

}  // namespace hf::ui
