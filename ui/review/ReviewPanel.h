#pragma once
// Review (issue "The window", item 5): scrub the live or the written frames with the
// mask over the image, see each frame's agreement (the fraction of a box's mask pixels
// where the rendered model depth and the live depth agree; the frame's is its lowest
// box's) as marks on the timeline, red where it falls below the threshold (the masks
// drift), and write chosen frames again with the edited boxes: this frame, the flagged
// frames or all written ones, with progress and cancel. The thesis's tool could only
// change future frames.
//
//   live frames     the engine's snapshots as they come (the timeline seeks)
//   written frames  the dataset folder being written, read on a reader thread

#include <QWidget>

#include "ui/engine/EngineTypes.h"
#include "ui/engine/ReviewTypes.h"
#include "ui/review/Agreement.h"
#include "ui/review/WrittenFrames.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSlider;

namespace hf::ui {

class BoxDocument;
class EngineController;
class ImageCanvas;
class RefinePanel;
class Timeline;

class ReviewPanel : public QWidget {
  Q_OBJECT
 public:
  /// Which frames a re-write takes.
  enum class Scope { ThisFrame, Flagged, AllWritten };

  /// `timeline` gets the agreement marks (may be null); `document` is the box editing
  /// (refine accepts into it).
  ReviewPanel(EngineController& engine, Timeline* timeline, BoxDocument& document, QWidget* parent = nullptr);

  const ReviewTrack& track() const { return track_; }
  ImageCanvas* canvas() const { return canvas_; }
  RefinePanel* refine() const { return refine_; }
  QSlider* writtenSlider() const { return writtenSlider_; }
  QComboBox* scopeBox() const { return scope_; }
  QPushButton* rewriteButton() const { return rewrite_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  /// The line under the image: frame, agreement per box, or why there is none.
  QString infoText() const;
  /// True while showing the written frames (false: the live ones).
  bool showingWritten() const;
  /// The source frames a re-write with `scope` takes now.
  QList<qint64> framesFor(Scope scope) const;

 public slots:
  void showLive();
  /// Shows written frame `index` of the folder being (or last) written.
  void showWritten(qint64 index);
  void setThreshold(double threshold);
  /// Writes the scope's frames again with the session's boxes as they are now.
  void rewrite(hf::ui::ReviewPanel::Scope scope);

 signals:
  /// A written frame was shown (or its error).
  void writtenShown();
  void rewriteDone(qint64 done, qint64 total, bool cancelled);

 private:
  void onSnapshot(const SnapshotPtr& snapshot);
  void onWriter(const session::WriterStatus& status);
  void onWrittenFrame(const WrittenFramePtr& frame);
  void showSnapshotFrame(const SnapshotPtr& snapshot);
  void updateControls();
  void remark(std::int64_t frame);

  EngineController& engine_;
  Timeline* timeline_;
  ReviewTrack track_;
  WrittenFrames reader_;
  QRadioButton* live_;
  QRadioButton* written_;
  QDoubleSpinBox* threshold_;
  ImageCanvas* canvas_;
  QLabel* info_;
  QSlider* writtenSlider_;
  QLabel* writtenLabel_;
  QComboBox* scope_;
  QPushButton* rewrite_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* rewriteLabel_;
  RefinePanel* refine_;
  QList<qint64> writtenSources_;  // the session's written source frames, ascending
  QString folder_;           // the dataset folder being (or last) written
  qint64 writtenCount_ = 0;  // frames on disk there
  bool rewriting_ = false;
};

}  // namespace hf::ui
