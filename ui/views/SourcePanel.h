#pragma once
// The source dock: what is open (location, kind, frames, ground truth, device), how the
// source stores depth, the intrinsics in use (editable: they become the project's
// intrinsics and the source is opened again with them) and a metric preview of the
// current frame, because a wrong depth scale or focal length is the commonest silent
// failure of such tools: the distance at the image centre and the width the image spans
// there must look right for the scene.

#include <QWidget>
#include <optional>

#include "hf/core/Intrinsics.h"
#include "ui/engine/EngineTypes.h"

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace hf::ui {

/// The metric preview line of a snapshot: depth at the image centre (median of a small
/// window, metres) and the width x height the image spans at that depth.
QString metricPreview(const session::AnnotationSnapshot& snapshot);

class SourcePanel : public QWidget {
  Q_OBJECT

 public:
  explicit SourcePanel(QWidget* parent = nullptr);
  /// The intrinsics the fields now hold.
  Intrinsics editedIntrinsics() const;
  QString previewText() const;

 public slots:
  void showSource(const hf::ui::SourceInfo& info);
  void showSnapshot(const hf::ui::SnapshotPtr& snapshot);
  void clear();

 signals:
  /// Open the source again with these project intrinsics (nullopt: the source's own).
  void intrinsicsEdited(std::optional<hf::Intrinsics> intrinsics);

 private:
  QDoubleSpinBox* addSpin(const QString& name, double maximum);

  QLabel* summary_;
  QLabel* kind_;
  QLabel* depthUnit_;
  QLabel* size_;
  QLabel* preview_;
  QFormLayout* form_;
  QDoubleSpinBox *fx_, *fy_, *cx_, *cy_;
  QPushButton* apply_;
  QPushButton* useSource_;
  std::optional<SourceInfo> info_;
};

}  // namespace hf::ui
