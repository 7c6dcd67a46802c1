#include "ui/review/RefinePanel.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include "ui/annotation/BoxDocument.h"
#include "ui/engine/EngineController.h"
#include "ui/views/BoxProjection.h"
#include "ui/views/ImageConversion.h"
#include "ui/views/RgbView.h"

namespace hf::ui {

RefinePreview::RefinePreview(QWidget* parent) : ImageCanvas(parent) {
  setPlaceholder(tr("select a ready box and press Refine box"));
  setMinimumSize(160, 120);
}

void RefinePreview::showOutcome(const SnapshotPtr& frame, const std::optional<RefineOutcome>& outcome) {
  frame_ = frame;
  outcome_ = outcome;
  setImage(frame && outcome ? toQImage(frame->color) : QImage());
  setVisible(frame && outcome);  // room for the review's image while there is nothing to compare
}

void RefinePreview::paintOverlay(QPainter& painter) {
  if (!frame_ || !outcome_) return;
  const double scale = std::max(painter.transform().m11(), 1e-6);
  paintBoxWireframes(painter, {outcome_->rough}, frame_->worldFromCamera, frame_->intrinsics, scale);
  // The refined box dashed, in white so it reads over the box's own colour.
  QPen dashed(QColor(255, 255, 255), 2.0 / scale, Qt::DashLine);
  painter.setPen(dashed);
  for (const ProjectedEdge& edge :
       projectBoxEdges(outcome_->result.box, frame_->worldFromCamera, frame_->intrinsics))
    painter.drawLine(QPointF(edge.a.x(), edge.a.y()), QPointF(edge.b.x(), edge.b.y()));
}

RefinePanel::RefinePanel(EngineController& engine, BoxDocument& document, QWidget* parent)
    : QWidget(parent),
      engine_(engine),
      document_(document),
      refine_(new QAction(tr("Refine box"), this)),
      result_(new QLabel(this)),
      preview_(new RefinePreview(this)),
      accept_(new QPushButton(tr("Accept"), this)),
      discard_(new QPushButton(tr("Discard"), this)) {
  refine_->setToolTip(tr("Align the selected box to the model around it (fitness and RMSE are shown before "
                         "you accept)"));
  auto* refineButton = new QToolButton(this);
  refineButton->setDefaultAction(refine_);
  result_->setWordWrap(true);
  accept_->setToolTip(tr("Put the refined shape on the box (Edit ▸ Undo takes it back)"));
  auto* buttons = new QHBoxLayout;
  buttons->setContentsMargins(0, 0, 0, 0);
  buttons->addWidget(refineButton);
  buttons->addStretch(1);
  buttons->addWidget(accept_);
  buttons->addWidget(discard_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(buttons);
  layout->addWidget(result_);
  layout->addWidget(preview_, 1);

  connect(refine_, &QAction::triggered, this, &RefinePanel::refineSelected);
  connect(accept_, &QPushButton::clicked, this, &RefinePanel::accept);
  connect(discard_, &QPushButton::clicked, this, &RefinePanel::discard);
  connect(&engine_, &EngineController::refined, this, &RefinePanel::onRefined);
  connect(&engine_, &EngineController::failed, this, [this](ErrorKind, const QString& message) {
    if (!inFlight_) return;  // not ours
    inFlight_ = false;
    result_->setText(tr("refine failed: %1").arg(message));
    updateEnabled();
    emit outcomeShown();
  });
  connect(&document_, &BoxDocument::selectionChanged, this, [this] { updateEnabled(); });
  connect(&document_, &BoxDocument::changed, this, [this] { updateEnabled(); });
  connect(&engine_, &EngineController::closed, this, [this] {
    inFlight_ = false;
    discard();
  });
  result_->setText(tr("Refine box aligns the selected box to the model around it."));
  preview_->setVisible(false);
  updateEnabled();
}

QString RefinePanel::resultText() const { return result_->text(); }

void RefinePanel::updateEnabled() {
  const DocumentBox* selected = document_.selected();
  refine_->setEnabled(!inFlight_ && selected && selected->ready);
  accept_->setEnabled(outcome_.has_value());
  discard_->setEnabled(outcome_.has_value());
}

void RefinePanel::refineSelected() {
  const DocumentBox* selected = document_.selected();
  if (!selected || !selected->ready || inFlight_) return;
  inFlight_ = true;
  outcome_.reset();
  preview_->showOutcome(nullptr, std::nullopt);
  result_->setText(tr("refining box %1…").arg(selected->box.id));
  updateEnabled();
  engine_.refineBox(selected->box);
}

void RefinePanel::onRefined(const RefineOutcome& outcome) {
  inFlight_ = false;
  outcome_ = outcome;
  const annotate::RefineResult& r = outcome.result;
  const Eigen::Vector3f moved = r.box.worldFromObject.translation() - outcome.rough.worldFromObject.translation();
  result_->setText(tr("box %1: fitness %2 · RMSE %3 mm · moved %4 mm · %5 iterations%6 — accept to apply")
                       .arg(outcome.rough.id)
                       .arg(double(r.fitness), 0, 'f', 3)
                       .arg(double(r.rmse) * 1000.0, 0, 'f', 1)
                       .arg(double(moved.norm()) * 1000.0, 0, 'f', 0)
                       .arg(r.iterations)
                       .arg(r.converged ? tr(", converged") : tr(", not converged")));
  preview_->showOutcome(engine_.current(), outcome_);
  updateEnabled();
  emit outcomeShown();
}

void RefinePanel::accept() {
  if (!outcome_) return;
  const DocumentBox* box = document_.find(outcome_->rough.id);
  const bool unchanged = box && box->box.worldFromObject.matrix().isApprox(outcome_->rough.worldFromObject.matrix(), 1e-6f) &&
                         box->box.size.isApprox(outcome_->rough.size, 1e-6f);
  if (!unchanged) {
    result_->setText(tr("the box changed since it was refined: refine it again"));
    discard();
    return;
  }
  document_.setShape(outcome_->rough.id, BoxShape::of(outcome_->result.box));
  result_->setText(tr("box %1 refined (Edit ▸ Undo takes it back)").arg(outcome_->rough.id));
  outcome_.reset();
  preview_->showOutcome(nullptr, std::nullopt);
  updateEnabled();
}

void RefinePanel::discard() {
  outcome_.reset();
  preview_->showOutcome(nullptr, std::nullopt);
  updateEnabled();
}

}  // namespace hf::ui
