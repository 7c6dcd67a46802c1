#include "ui/detect/DetectMode.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>

#include "ui/app/Docks.h"
#include "ui/detect/DetectPanel.h"
#include "ui/detect/DetectionController.h"
#include "ui/detect/DetectionMaskView.h"
#include "ui/detect/DetectionView.h"
#include "ui/detect/HoughDock.h"
#include "ui/views/ModelGlView.h"

namespace hf::ui {

QStringList DetectMode::dockNames() {
  return {QStringLiteral("detect"), QStringLiteral("detect-rgb"), QStringLiteral("detect-mask"),
          QStringLiteral("hough")};
}

DetectMode::DetectMode(QMainWindow& window, bool interactive, QObject* parent)
    : QObject(parent),
      controller_(new DetectionController(this)),
      panel_(new DetectPanel(*controller_, interactive)),
      rgb_(new DetectionView),
      mask_(new DetectionMaskView),
      hough_(new HoughDock(ModelGlView::glAvailable())) {
  QDockWidget* controls = makeDock(window, QStringLiteral("detect"), tr("Detect"), panel_, Qt::LeftDockWidgetArea);
  QDockWidget* rgb = makeDock(window, QStringLiteral("detect-rgb"), tr("Detections"), rgb_, Qt::RightDockWidgetArea);
  QDockWidget* mask =
      makeDock(window, QStringLiteral("detect-mask"), tr("Detection masks"), mask_, Qt::RightDockWidgetArea);
  QDockWidget* hough = makeDock(window, QStringLiteral("hough"), tr("Hough space"), hough_, Qt::RightDockWidgetArea);
  docks_ = {controls, rgb, mask, hough};
  window.splitDockWidget(rgb, hough, Qt::Horizontal);
  window.splitDockWidget(rgb, mask, Qt::Vertical);
  for (QDockWidget* dock : docks_) dock->hide();

  toggleHough_ = new QAction(tr("Hough-space view"), this);
  toggleHough_->setShortcut(Qt::Key_Space);
  toggleHough_->setToolTip(tr("Show or hide the Hough-space view (Space, as Appendix C)"));
  connect(toggleHough_, &QAction::triggered, this, [hough] { hough->setVisible(hough->isHidden()); });
  verbose_ = new QAction(tr("Verbose readout"), this);
  verbose_->setShortcut(Qt::Key_V);
  verbose_->setCheckable(true);
  verbose_->setToolTip(tr("Positions, orientations and classes of each frame (v, as Appendix C)"));
  connect(verbose_, &QAction::toggled, panel_, &DetectPanel::setVerbose);
  window.addAction(toggleHough_);
  window.addAction(verbose_);
  setKeysEnabled(false);
  connectViews();
}

DetectMode::~DetectMode() = default;

void DetectMode::setKeysEnabled(bool on) {
  toggleHough_->setEnabled(on);
  verbose_->setEnabled(on);
}

void DetectMode::useForest(const QString& folder, const QString& dataset) {
  panel_->setForest(folder);
  if (!dataset.isEmpty()) panel_->setBoxesDataset(dataset);
}

void DetectMode::connectViews() {
  DetectionController* c = controller_;
  connect(c, &DetectionController::frameReady, this, [this](const DetectionFramePtr& frame, const PlaybackStats& stats) {
    rgb_->showFrame(frame);
    mask_->showFrame(frame);
    if (!docks_[3]->isHidden()) hough_->showFrame(frame);
    panel_->showFrame(frame, stats);
  });
  connect(c, &DetectionController::closed, this, [this] {
    rgb_->clear();
    mask_->clear();
    hough_->clear();
  });
  // Ask the engine for the Hough pictures only while someone looks at them.
  QDockWidget* hough = docks_[3];
  connect(hough, &QDockWidget::visibilityChanged, this, [this, hough] {
    const bool shown = !hough->isHidden();
    controller_->setProjections(shown);
    HoughCellRequest cells = hough_->cellRequest();
    cells.on = cells.on && shown;
    controller_->setCells(cells);
  });
  connect(hough_, &HoughDock::cellRequestChanged, this, [this, hough](const HoughCellRequest& request) {
    HoughCellRequest cells = request;
    cells.on = cells.on && !hough->isHidden();
    controller_->setCells(cells);
  });
}

}  // namespace hf::ui
