#include "ui/evaluate/EvaluatePage.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>

#include "hf/core/Device.h"
#include "ui/evaluate/ConfusionTable.h"
#include "ui/evaluate/EvaluationRunner.h"
#include "ui/evaluate/EvaluationSummaryTable.h"
#include "ui/evaluate/OrientationHistogram.h"
#include "ui/evaluate/PrecisionRecallChart.h"

namespace hf::ui {
namespace {

constexpr int kProgressSteps = 1000;

/// A line edit with a "…" button that picks a folder.
QWidget* folderPicker(QLineEdit* edit, const QString& caption, QWidget* parent) {
  auto* row = new QWidget(parent);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(edit, 1);
  auto* browse = new QPushButton(QStringLiteral("…"), row);
  browse->setToolTip(caption);
  layout->addWidget(browse);
  QObject::connect(browse, &QPushButton::clicked, edit, [edit, caption] {
    const QString folder = QFileDialog::getExistingDirectory(edit, caption, edit->text());
    if (!folder.isEmpty()) edit->setText(folder);
  });
  return row;
}

QString secondsText(double seconds) {
  if (seconds < 0.0) return QStringLiteral("?");
  if (seconds < 90.0) return QStringLiteral("%1 s").arg(seconds, 0, 'f', 0);
  return QStringLiteral("%1 min").arg(seconds / 60.0, 0, 'f', 1);
}

}  // namespace

EvaluatePage::EvaluatePage(QWidget* parent) : QWidget(parent), runner_(new EvaluationRunner(this)) {
  setObjectName(QStringLiteral("evaluatePage"));
  buildForm();
  connect(runner_, &EvaluationRunner::progressed, this, [this](const session::EvaluationProgress& p) {
    progress_->setValue(int(p.fraction * kProgressSteps));
    const QString stage = tr("depth %1 (%2..%3), frame %4 of %5, %6 left")
                              .arg(p.depth)
                              .arg(p.startDepth)
                              .arg(p.maxDepth)
                              .arg(p.frame)
                              .arg(p.frames)
                              .arg(secondsText(p.etaSeconds));
    status_->setText(stage);
    emit progressed(p.fraction, stage);
  });
  connect(runner_, &EvaluationRunner::finished, this, [this](const EvaluationResultPtr& result) {
    setRunning(false);
    showResult(result);
    emit finished(result);
  });
  connect(runner_, &EvaluationRunner::cancelled, this, [this] {
    setRunning(false);
    progress_->setValue(0);
    status_->setText(tr("Cancelled; the results shown are the previous run's, if any."));
    emit cancelled();
  });
  connect(runner_, &EvaluationRunner::failed, this, [this](ErrorKind kind, const QString& message) {
    setRunning(false);
    showError(kind, message);
    emit failed(kind, message);
  });
}

EvaluatePage::~EvaluatePage() = default;  // the runner (a child) cancels and joins its thread

void EvaluatePage::buildForm() {
  dataset_ = new QLineEdit(this);
  dataset_->setPlaceholderText(tr("a dataset folder with annotations"));
  dataset_->setToolTip(tr("The test set (hf predict's TESTDIR): a dataset folder with camera.json and "
                          "frame-*.json, or a folder of them"));
  forest_ = new QLineEdit(this);
  forest_->setPlaceholderText(tr("a folder of tree-*.json.gz"));
  forest_->setToolTip(tr("The forest to evaluate (hf predict's TREE...)"));
  startDepth_ = new QSpinBox(this);
  maxDepth_ = new QSpinBox(this);
  for (QSpinBox* box : {startDepth_, maxDepth_}) {
    box->setRange(1, 1000);
    box->setValue(15);
  }
  startDepth_->setToolTip(tr("The first tree depth to test (root = 1), hf predict's START"));
  maxDepth_->setToolTip(tr("The last tree depth to test, hf predict's MAX"));
  // START <= MAX always: moving one past the other carries the other along.
  connect(startDepth_, &QSpinBox::valueChanged, this, [this](int v) {
    if (maxDepth_->value() < v) maxDepth_->setValue(v);
  });
  connect(maxDepth_, &QSpinBox::valueChanged, this, [this](int v) {
    if (startDepth_->value() > v) startDepth_->setValue(v);
  });
  frames_ = new QSpinBox(this);
  frames_->setRange(0, 1000000);
  frames_->setSpecialValueText(tr("all"));
  frames_->setToolTip(tr("Evaluate only the first N frames (hf predict --frames)"));
  device_ = new QComboBox(this);
  device_->addItems({QStringLiteral("auto"), QStringLiteral("cpu")});
  for (int i = 0; i < cudaDeviceCount(); ++i) device_->addItem(QStringLiteral("cuda:%1").arg(i));
  device_->setToolTip(tr("Where the detector runs"));

  run_ = new QPushButton(tr("Run"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  export_ = new QPushButton(tr("Export…"), this);
  export_->setToolTip(tr("Write hf predict's files: performance.data, precision_recall.data, "
                         "confusion_matrix.data, report.json, precision_recall.png"));
  cancel_->setEnabled(false);
  export_->setEnabled(false);
  connect(run_, &QPushButton::clicked, this, &EvaluatePage::run);
  connect(cancel_, &QPushButton::clicked, this, &EvaluatePage::cancel);
  connect(export_, &QPushButton::clicked, this, &EvaluatePage::chooseExportFolder);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, kProgressSteps);
  progress_->setValue(0);
  status_ = new QLabel(tr("Choose a dataset and a forest, then Run."), this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* form = new QFormLayout;
  form->addRow(tr("Dataset"), folderPicker(dataset_, tr("Choose the annotated test set"), this));
  form->addRow(tr("Forest"), folderPicker(forest_, tr("Choose the forest folder"), this));
  auto* depths = new QHBoxLayout;
  depths->addWidget(startDepth_);
  depths->addWidget(new QLabel(tr("to"), this));
  depths->addWidget(maxDepth_);
  form->addRow(tr("Depths"), depths);
  form->addRow(tr("Frames"), frames_);
  form->addRow(tr("Device"), device_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(export_);

  auto* side = new QVBoxLayout;
  side->addLayout(form);
  side->addLayout(buttons);
  side->addWidget(progress_);
  side->addWidget(status_);
  side->addStretch(1);
  auto* sidePanel = new QWidget(this);
  sidePanel->setLayout(side);
  sidePanel->setMaximumWidth(380);

  summary_ = new EvaluationSummaryTable(this);
  chart_ = new PrecisionRecallChart(this);
  confusion_ = new ConfusionTable(this);
  histogram_ = new OrientationHistogram(this);
  depthChoice_ = new QComboBox(this);
  depthChoice_->setToolTip(tr("The depth whose confusion matrix and orientation errors are shown"));
  connect(depthChoice_, &QComboBox::currentIndexChanged, this, &EvaluatePage::selectDepth);
  connect(summary_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (row >= 0) depthChoice_->setCurrentIndex(row);
  });

  auto* perDepth = new QWidget(this);
  auto* perDepthLayout = new QVBoxLayout(perDepth);
  perDepthLayout->setContentsMargins(0, 0, 0, 0);
  auto* choiceRow = new QHBoxLayout;
  choiceRow->addWidget(new QLabel(tr("Confusion matrix and orientation errors at"), perDepth));
  choiceRow->addWidget(depthChoice_);
  choiceRow->addStretch(1);
  perDepthLayout->addLayout(choiceRow);
  perDepthLayout->addWidget(confusion_);
  perDepthLayout->addWidget(histogram_, 1);

  auto* lower = new QSplitter(Qt::Horizontal, this);
  lower->addWidget(chart_);
  lower->addWidget(perDepth);
  lower->setStretchFactor(0, 1);
  lower->setStretchFactor(1, 1);
  lower->setSizes({1, 1});  // equal halves at first
  // The summary is as tall as its rows; the plots take the rest.
  auto* results = new QWidget(this);
  auto* resultsLayout = new QVBoxLayout(results);
  resultsLayout->setContentsMargins(0, 0, 0, 0);
  resultsLayout->addWidget(summary_);
  resultsLayout->addWidget(lower, 1);

  auto* layout = new QHBoxLayout(this);
  layout->addWidget(sidePanel);
  layout->addWidget(results, 1);
}

void EvaluatePage::setDataset(const QString& folder) { dataset_->setText(folder); }
QString EvaluatePage::dataset() const { return dataset_->text(); }
void EvaluatePage::setForest(const QString& folder) { forest_->setText(folder); }
QString EvaluatePage::forest() const { return forest_->text(); }

void EvaluatePage::setDepthRange(int start, int max) {
  maxDepth_->setValue(std::max(start, max));
  startDepth_->setValue(start);
  maxDepth_->setValue(max);
}

void EvaluatePage::setDevice(const QString& device) {
  int index = device_->findText(device);
  if (index < 0) {
    device_->addItem(device);  // Device::parse checks it when Run is pressed
    index = device_->count() - 1;
  }
  device_->setCurrentIndex(index);
}

void EvaluatePage::setMaxFrames(qint64 frames) { frames_->setValue(int(std::clamp<qint64>(frames, 0, 1000000))); }

EvaluationRequest EvaluatePage::request() const {
  EvaluationRequest r;
  r.dataset = dataset_->text().trimmed();
  r.forest = forest_->text().trimmed();
  r.startDepth = startDepth_->value();
  r.maxDepth = maxDepth_->value();
  r.device = device_->currentText();
  r.maxFrames = frames_->value();
  return r;
}

void EvaluatePage::run() {
  if (runner_->isRunning()) return;
  const EvaluationRequest r = request();
  if (r.dataset.isEmpty() || r.forest.isEmpty()) {
    showError(ErrorKind::BadInput, r.dataset.isEmpty() ? tr("choose the dataset to evaluate on")
                                                       : tr("choose the forest to evaluate"));
    return;
  }
  if (!runner_->start(r)) return;  // a bad device: failed() has shown why
  setRunning(true);
  progress_->setValue(0);
  status_->setStyleSheet({});
  status_->setText(tr("Reading the forest…"));
  emit started();
}

void EvaluatePage::cancel() {
  if (!runner_->isRunning()) return;
  runner_->cancel();
  status_->setText(tr("Cancelling…"));
}

bool EvaluatePage::isRunning() const { return runner_->isRunning(); }

QString EvaluatePage::statusText() const { return status_->text(); }

void EvaluatePage::setRunning(bool running) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  export_->setEnabled(!running && result_);
  for (QWidget* w : std::initializer_list<QWidget*>{dataset_, forest_, startDepth_, maxDepth_, frames_, device_})
    w->setEnabled(!running);
}

void EvaluatePage::showResult(const EvaluationResultPtr& result) {
  result_ = result;
  progress_->setValue(kProgressSteps);
  status_->setStyleSheet({});
  const auto& depths = result->outcome.depths;
  status_->setText(tr("Evaluated depths %1..%2 on %3 frames in %4.")
                       .arg(result->request.startDepth)
                       .arg(result->request.maxDepth)
                       .arg(depths.empty() ? 0 : depths.front().frames)
                       .arg(secondsText(result->outcome.seconds)));
  summary_->setResult(result);
  chart_->setResult(result);
  const QSignalBlocker block(depthChoice_);
  depthChoice_->clear();
  for (const eval::DepthEvaluation& d : depths) depthChoice_->addItem(tr("depth %1").arg(d.depth));
  // The deepest depth first: the one a user usually compares.
  const int last = int(depths.size()) - 1;
  depthChoice_->setCurrentIndex(last);
  selectDepth(last);
  export_->setEnabled(true);
}

void EvaluatePage::selectDepth(int index) {
  if (!result_ || index < 0 || index >= int(result_->outcome.depths.size())) {
    confusion_->clearMatrix();
    histogram_->clearErrors();
    return;
  }
  const eval::DepthEvaluation& d = result_->outcome.depths[std::size_t(index)];
  confusion_->setMatrix(d.confusion);
  histogram_->setErrors(d.orientation);
  const QSignalBlocker block(summary_);
  summary_->selectRow(index);
}

void EvaluatePage::showError(ErrorKind kind, const QString& message) {
  status_->setStyleSheet(QStringLiteral("color: #b00020"));
  status_->setText(QStringLiteral("%1 error: %2").arg(QString::fromLatin1(toString(kind)), message));
}

void EvaluatePage::chooseExportFolder() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Export the evaluation files to"));
  if (!folder.isEmpty()) exportTo(folder);
}

bool EvaluatePage::exportTo(const QString& folder) {
  if (!result_) {
    showError(ErrorKind::BadInput, tr("nothing to export: run an evaluation first"));
    return false;
  }
  try {
    // The same engine function hf predict calls, so the files are the same bytes.
    session::writeEvaluationFiles(folder.toStdString(), result_->outcome);
  } catch (const Error& e) {
    showError(e.kind(), QString::fromStdString(e.what()));
    emit failed(e.kind(), QString::fromStdString(e.what()));
    return false;
  }
  status_->setStyleSheet({});
  status_->setText(tr("Wrote performance.data, precision_recall.data, confusion_matrix.data, report.json and "
                      "precision_recall.png to %1").arg(folder));
  emit exported(folder);
  return true;
}

}  // namespace hf::ui
