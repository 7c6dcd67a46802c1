#pragma once
// The Detect mode's controls: the forest (the one the Train mode just wrote, or any
// folder of tree-*.json.gz), the source (any the window opens, a live device included),
// the device, Open; play / pause / step; sliders for the threshold, tree depth and
// stride and the orientation estimate, each applied from the next frame on; the frame
// rate and per-stage times; and the verbose readout of Appendix C (`v`): positions,
// orientations and classes of each frame.

#include <QWidget>

#include "ui/detect/DetectionTypes.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSlider;

namespace hf::ui {

class DetectionController;

class DetectPanel : public QWidget {
  Q_OBJECT

 public:
  /// `interactive` off: no file dialogs (scripted runs).
  DetectPanel(DetectionController& detection, bool interactive, QWidget* parent = nullptr);

  void setForest(const QString& folder);
  QString forest() const;
  void setSource(const QString& location);
  QString source() const;
  void setDevice(const QString& device);
  /// Synthetic presets: frames and image size the next open renders (0: the preset's).
  void setPresetSize(int frames, int width, int height);
  /// A dataset whose annotations give each class's box size (empty: 0.5 m boxes).
  void setBoxesDataset(const QString& folder) { boxesDataset_ = folder; }
  /// The request Open sends.
  DetectOpenRequest request() const;
  /// Opens the forest and source in the fields.
  void openNow();

  QSlider* thresholdSlider() const { return threshold_; }
  QSlider* depthSlider() const { return depth_; }
  QSlider* strideSlider() const { return stride_; }
  QComboBox* orientationBox() const { return orientation_; }
  /// The verbose readout of Appendix C (`v` toggles it).
  void setVerbose(bool on);
  bool verbose() const;
  QString verboseText() const;
  QString statusText() const;
  QString stageText() const;

  /// Threshold slider steps per unit of normalised mass.
  static constexpr int kThresholdSteps = 1000;

 public slots:
  void showFrame(const hf::ui::DetectionFramePtr& frame, const hf::ui::PlaybackStats& stats);

 private:
  void showInfo(const DetectionInfo& info);
  void updateSliderLabels();

  DetectionController& detection_;
  bool interactive_;
  QLineEdit *forest_, *source_;
  QComboBox* device_;
  QPushButton *open_, *play_, *step_;
  QSlider *threshold_, *depth_, *stride_;
  QLabel *thresholdLabel_, *depthLabel_, *strideLabel_;
  QComboBox* orientation_;
  QLabel *status_, *stages_, *info_;
  QPlainTextEdit* verbose_;
  QString boxesDataset_;
  int presetFrames_ = 0, presetWidth_ = 0, presetHeight_ = 0;
  bool updating_ = false;  // setting the sliders from the worker's options: send nothing
};

/// Appendix C's verbose lines for one frame: "frame 12 · 2 detections" then, per
/// detection, its class, score, position (metres) and orientation (quaternion qx qy qz qw).
QStringList verboseLines(const session::DetectionSnapshot& snapshot);

}  // namespace hf::ui
