#pragma once
// Refine (issue "The window", item 4): the selected box aligned to the model by the
// engine (AnnotationSession::refineBox: the model cropped around the box, fitted as
// one-click placement fits, until it settles). The panel shows the fit's fitness and
// RMSE and a preview, the refined box dashed over the current frame beside the box as
// it is, before the user accepts; accepting is one undoable edit of the box document
// (BoxDocument::setShape), discarding changes nothing.

#include <QWidget>
#include <optional>

#include "ui/engine/EngineTypes.h"
#include "ui/engine/ReviewTypes.h"
#include "ui/views/ImageCanvas.h"

class QAction;
class QLabel;
class QPushButton;

namespace hf::ui {

class BoxDocument;
class EngineController;

/// The current frame with a box as it is (solid) and its refined shape (dashed).
class RefinePreview : public ImageCanvas {
  Q_OBJECT
 public:
  explicit RefinePreview(QWidget* parent = nullptr);
  void showOutcome(const SnapshotPtr& frame, const std::optional<RefineOutcome>& outcome);

 protected:
  void paintOverlay(QPainter& painter) override;

 private:
  SnapshotPtr frame_;
  std::optional<RefineOutcome> outcome_;
};

class RefinePanel : public QWidget {
  Q_OBJECT
 public:
  RefinePanel(EngineController& engine, BoxDocument& document, QWidget* parent = nullptr);
  /// "Refine box": enabled while a ready box is selected and no refine is in flight.
  QAction* refineAction() const { return refine_; }
  QPushButton* acceptButton() const { return accept_; }
  QPushButton* discardButton() const { return discard_; }
  /// The line with the fit's figures (or why there is none).
  QString resultText() const;
  /// The refine waiting for accept or discard.
  const std::optional<RefineOutcome>& outcome() const { return outcome_; }
  RefinePreview* preview() const { return preview_; }

 public slots:
  /// Asks the engine to refine the selected box.
  void refineSelected();
  /// Puts the refined shape on the box (one undo step); refused when the box changed since.
  void accept();
  void discard();

 signals:
  /// An answer (or an error) arrived for the refine asked for.
  void outcomeShown();

 private:
  void onRefined(const RefineOutcome& outcome);
  void updateEnabled();

  EngineController& engine_;
  BoxDocument& document_;
  QAction* refine_;
  QLabel* result_;
  RefinePreview* preview_;
  QPushButton* accept_;
  QPushButton* discard_;
  std::optional<RefineOutcome> outcome_;
  bool inFlight_ = false;
};

}  // namespace hf::ui
