#include "ui/train/TrainPage.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QThread>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "hf/core/Device.h"
#include "hf/io/DatasetReader.h"
#include "ui/app/Resources.h"
#include "ui/train/TrainingChart.h"
#include "ui/train/TrainingForm.h"
#include "ui/train/TrainingPresets.h"
#include "ui/train/TrainingWorker.h"

namespace hf::ui {

namespace {

constexpr int kBarSteps = 1000;

// A dataset folder, or a folder holding at least one (the engine trains on all of them).
bool isTrainingFolder(const QString& folder) {
  if (folder.isEmpty()) return false;
  const std::filesystem::path path = folder.toStdString();
  if (io::DatasetReader::isDataset(path)) return true;
  for (const QFileInfo& sub : QDir(folder).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot))
    if (io::DatasetReader::isDataset(sub.filePath().toStdString())) return true;
  return false;
}

QString seconds(double s) {
  if (s < 0.0) return QStringLiteral("…");
  if (s < 90.0) return QStringLiteral("%1 s").arg(s, 0, 'f', s < 10.0 ? 1 : 0);
  return QStringLiteral("%1 min %2 s").arg(int(s) / 60).arg(int(s) % 60);
}

}  // namespace

TrainPage::TrainPage(QWidget* parent) : QWidget(parent) {
  initResources();  // the built-in presets may be the compiled-in copy
  registerTrainingTypes();
  presets_ = std::make_unique<TrainingPresets>(TrainingPresets::defaultBuiltInFolder(),
                                               TrainingPresets::defaultUserFolder());

  trainAction_ = new QAction(tr("&Train"), this);
  trainAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  trainAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);  // the page's own, not the window's
  trainAction_->setToolTip(tr("Train a forest on the dataset with these parameters (Ctrl+T)"));
  connect(trainAction_, &QAction::triggered, this, [this] { startTraining(); });
  cancelAction_ = new QAction(tr("&Cancel"), this);
  cancelAction_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancelAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  cancelAction_->setToolTip(tr("Stop training; no forest is written (Esc)"));
  connect(cancelAction_, &QAction::triggered, this, &TrainPage::cancelTraining);
  addAction(trainAction_);
  addAction(cancelAction_);

  // Left: presets and the form; right: what to train on, the buttons and the progress.
  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  auto* presetRow = new QHBoxLayout;
  presetRow->addWidget(new QLabel(tr("Preset"), left));
  presetBox_ = new QComboBox(left);
  presetBox_->setObjectName(QStringLiteral("presets"));
  presetBox_->setToolTip(tr("Fast and Standard are the thesis's forests (Tables 7.2 and 7.1); "
                            "your own presets are kept in %1")
                             .arg(presets_->userFolder()));
  presetRow->addWidget(presetBox_, 1);
  auto* savePreset = new QPushButton(tr("Save as…"), left);
  savePreset->setToolTip(tr("Save these parameters as a preset of your own"));
  connect(savePreset, &QPushButton::clicked, this, &TrainPage::savePresetAsked);
  presetRow->addWidget(savePreset);
  leftLayout->addLayout(presetRow);
  form_ = new TrainingForm;
  auto* scroll = new QScrollArea(left);
  scroll->setWidget(form_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  leftLayout->addWidget(scroll, 1);
  connect(form_, &ParameterFormBase::validityChanged, this, [this] { updateActions(); });
  connect(presetBox_, &QComboBox::activated, this, [this](int i) { applyPreset(presetBox_->itemData(i).toString()); });

  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->addWidget(buildPickers());
  auto* buttons = new QHBoxLayout;
  trainButton_ = new QPushButton(tr("Train"), right);
  trainButton_->setObjectName(QStringLiteral("train"));
  trainButton_->setDefault(true);
  connect(trainButton_, &QPushButton::clicked, trainAction_, &QAction::trigger);
  cancelButton_ = new QPushButton(tr("Cancel"), right);
  cancelButton_->setObjectName(QStringLiteral("cancel"));
  connect(cancelButton_, &QPushButton::clicked, cancelAction_, &QAction::trigger);
  buttons->addWidget(trainButton_);
  buttons->addWidget(cancelButton_);
  buttons->addStretch(1);
  rightLayout->addLayout(buttons);
  message_ = new QLabel(right);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->hide();
  rightLayout->addWidget(message_);
  rightLayout->addWidget(buildProgress(), 1);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(left);
  splitter->addWidget(right);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("training"));
  worker_ = new TrainingWorker;
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &TrainingWorker::progressed, this, &TrainPage::onProgress);
  connect(worker_, &TrainingWorker::stageTimesChanged, this, [this](const StageTimes& stages) {
    if (running_) showStageTimes(stages);
  });
  connect(worker_, &TrainingWorker::finished, this, &TrainPage::onFinished);
  connect(worker_, &TrainingWorker::failed, this, &TrainPage::onFailed);
  connect(worker_, &TrainingWorker::cancelled, this, &TrainPage::onCancelled);
  thread_->start();

  refreshPresets();
  applyPreset(QStringLiteral("fast"));
  updateActions();
}

TrainPage::~TrainPage() {
  // A run stops at its next check (every level and image batch); the thread then quits.
  worker_->cancel();
  thread_->quit();
  thread_->wait();
}

QWidget* TrainPage::buildPickers() {
  auto* box = new QGroupBox(tr("Data and device"), this);
  auto* form = new QFormLayout(box);
  datasetBox_ = new QComboBox(box);
  datasetBox_->setObjectName(QStringLiteral("dataset"));
  datasetBox_->setEditable(true);
  datasetBox_->setInsertPolicy(QComboBox::NoInsert);
  datasetBox_->setToolTip(tr("A dataset folder (images, masks, poses) or a folder of them; "
                             "the one the annotation just wrote is offered here"));
  connect(datasetBox_, &QComboBox::currentTextChanged, this, [this] { updateActions(); });
  auto* datasetRow = new QHBoxLayout;
  datasetRow->addWidget(datasetBox_, 1);
  auto* browseData = new QPushButton(tr("Browse…"), box);
  connect(browseData, &QPushButton::clicked, this, &TrainPage::browseDataset);
  datasetRow->addWidget(browseData);
  form->addRow(tr("Dataset"), datasetRow);

  outputEdit_ = new QLineEdit(box);
  outputEdit_->setObjectName(QStringLiteral("output"));
  outputEdit_->setToolTip(tr("The forest folder: tree-<n>.json.gz are written here once all trees are trained; "
                             "a forest already there stays until then"));
  connect(outputEdit_, &QLineEdit::textChanged, this, [this] { updateActions(); });
  auto* outputRow = new QHBoxLayout;
  outputRow->addWidget(outputEdit_, 1);
  auto* browseOut = new QPushButton(tr("Browse…"), box);
  connect(browseOut, &QPushButton::clicked, this, &TrainPage::browseOutput);
  outputRow->addWidget(browseOut);
  form->addRow(tr("Forest folder"), outputRow);

  deviceBox_ = new QComboBox(box);
  deviceBox_->setObjectName(QStringLiteral("device"));
  deviceBox_->addItem(tr("CPU"), QStringLiteral("cpu"));
  for (int i = 0; i < cudaDeviceCount(); ++i)
    deviceBox_->addItem(tr("GPU %1 (CUDA)").arg(i), QStringLiteral("cuda:%1").arg(i));
  if (deviceBox_->count() > 1) deviceBox_->setCurrentIndex(1);  // training is what the GPU is for
  form->addRow(tr("Device"), deviceBox_);
  return box;
}

QWidget* TrainPage::buildProgress() {
  auto* box = new QGroupBox(tr("Progress"), this);
  auto* layout = new QVBoxLayout(box);
  stageLine_ = new QLabel(tr("Not started."), box);
  stageLine_->setObjectName(QStringLiteral("stage"));
  layout->addWidget(stageLine_);
  bar_ = new QProgressBar(box);
  bar_->setRange(0, kBarSteps);
  bar_->setValue(0);
  layout->addWidget(bar_);
  etaLine_ = new QLabel(box);
  etaLine_->setObjectName(QStringLiteral("eta"));
  layout->addWidget(etaLine_);
  chart_ = new TrainingChart(box);
  layout->addWidget(chart_, 1);
  stages_ = new QTreeWidget(box);
  stages_->setObjectName(QStringLiteral("stages"));
  stages_->setRootIsDecorated(false);
  stages_->setHeaderLabels({tr("Stage"), tr("Calls"), tr("Seconds"), tr("Share")});
  stages_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  stages_->setMaximumHeight(150);
  layout->addWidget(stages_);
  summary_ = new QLabel(box);
  summary_->setObjectName(QStringLiteral("summary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);
  return box;
}

const TrainingPresets& TrainPage::presets() const { return *presets_; }

QString TrainPage::summaryText() const { return summary_->text(); }

QString TrainPage::messageText() const { return message_->isHidden() ? QString() : message_->text(); }

QString TrainPage::dataset() const { return datasetBox_->currentText().trimmed(); }

QString TrainPage::outputFolder() const { return outputEdit_->text().trimmed(); }

QString TrainPage::device() const { return deviceBox_->currentData().toString(); }

void TrainPage::setSuggestedDataset(const QString& folder) {
  if (folder.isEmpty()) return;
  if (datasetBox_->findText(folder) < 0) datasetBox_->addItem(folder);
  if (dataset().isEmpty()) setDataset(folder);
}

void TrainPage::setDataset(const QString& folder) {
  if (!isTrainingFolder(folder)) {
    showMessage(tr("%1 is not a dataset folder, nor a folder of them (it needs images/, masks/ and poses).")
                    .arg(folder),
                true);
    return;
  }
  if (datasetBox_->findText(folder) < 0) datasetBox_->addItem(folder);
  datasetBox_->setCurrentText(folder);
  // A forest beside the data is where `hf train` users put it too; only a suggestion.
  if (outputFolder().isEmpty())
    outputEdit_->setText(QDir::cleanPath(QFileInfo(folder).absoluteDir().filePath(QStringLiteral("forest"))));
  message_->hide();
  updateActions();
}

void TrainPage::setOutputFolder(const QString& folder) { outputEdit_->setText(folder); }

bool TrainPage::setDevice(const QString& device) {
  const int index = deviceBox_->findData(device);
  if (index < 0) return false;
  deviceBox_->setCurrentIndex(index);
  return true;
}

void TrainPage::setPresetFolders(const QString& builtInFolder, const QString& userFolder) {
  presets_ = std::make_unique<TrainingPresets>(builtInFolder, userFolder);
  refreshPresets();
}

void TrainPage::refreshPresets() {
  presetBox_->clear();
  for (const PresetEntry& entry : presets_->list()) {
    const QString label = entry.builtIn ? entry.name.left(1).toUpper() + entry.name.mid(1) : entry.name;
    presetBox_->addItem(entry.builtIn ? label : tr("%1 (yours)").arg(label), entry.name);
    presetBox_->setItemData(presetBox_->count() - 1, entry.path, Qt::ToolTipRole);
  }
  const int index = presetBox_->findData(lastPreset_);
  if (index >= 0) presetBox_->setCurrentIndex(index);
}

bool TrainPage::applyPreset(const QString& name) {
  try {
    form_->setValues(presets_->load(name));
  } catch (const Error& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  lastPreset_ = name;
  const int index = presetBox_->findData(name);
  if (index >= 0) presetBox_->setCurrentIndex(index);
  return true;
}

bool TrainPage::savePreset(const QString& name) {
  if (!form_->isValid()) {
    showMessage(tr("Not saved: %1").arg(form_->problem()), true);
    return false;
  }
  try {
    const QString path = presets_->save(name.trimmed(), form_->values());
    lastPreset_ = name.trimmed();
    refreshPresets();
    showMessage(tr("Saved the preset %1 to %2.").arg(name.trimmed(), path), false);
    return true;
  } catch (const Error& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
}

void TrainPage::savePresetAsked() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("Save preset"), tr("Preset name:"), QLineEdit::Normal,
                                             lastPreset_ == QLatin1String("fast") ||
                                                     lastPreset_ == QLatin1String("standard")
                                                 ? QString()
                                                 : lastPreset_,
                                             &ok);
  if (ok && !name.trimmed().isEmpty()) savePreset(name);
}

void TrainPage::browseDataset() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Dataset folder"), dataset());
  if (!folder.isEmpty()) setDataset(folder);
}

void TrainPage::browseOutput() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Forest folder"), outputFolder());
  if (!folder.isEmpty()) setOutputFolder(folder);
}

void TrainPage::updateActions() {
  const bool ready = !running_ && form_->isValid() && !dataset().isEmpty() && !outputFolder().isEmpty();
  trainAction_->setEnabled(ready);
  trainButton_->setEnabled(ready);
  cancelAction_->setEnabled(running_);
  cancelButton_->setEnabled(running_);
  form_->setEnabled(!running_);
  presetBox_->setEnabled(!running_);
  datasetBox_->setEnabled(!running_);
  outputEdit_->setEnabled(!running_);
  deviceBox_->setEnabled(!running_);
  QString why;
  if (running_) why = tr("Training…");
  else if (!form_->isValid()) why = form_->problem();
  else if (dataset().isEmpty()) why = tr("Choose a dataset folder first");
  else if (outputFolder().isEmpty()) why = tr("Choose a forest folder first");
  else why = tr("Train a forest on %1 into %2").arg(dataset(), outputFolder());
  trainButton_->setToolTip(why);
}

void TrainPage::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #c0392b;") : QString());
  message_->show();
}

bool TrainPage::startTraining() {
  if (running_) return false;
  if (!form_->isValid()) {
    showMessage(tr("Cannot train: %1").arg(form_->problem()), true);
    return false;
  }
  if (!isTrainingFolder(dataset())) {
    showMessage(tr("Cannot train: %1 is not a dataset folder, nor a folder of them.").arg(dataset()), true);
    return false;
  }
  if (outputFolder().isEmpty()) {
    showMessage(tr("Cannot train: choose a forest folder."), true);
    return false;
  }
  session::TrainingJobSettings settings;
  settings.trainingFolder = dataset().toStdString();
  settings.outputFolder = outputFolder().toStdString();
  settings.parameters = form_->values();
  try {
    forest::trainingSchema().validate(settings.parameters);
    settings.device = Device::parse(device().toStdString());
  } catch (const Error& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  running_ = true;
  runOutput_ = outputFolder();
  levelLog_.clear();
  chart_->setLevels({});
  stages_->clear();
  summary_->clear();
  bar_->setValue(0);
  stageLine_->setText(tr("Starting…"));
  etaLine_->clear();
  message_->hide();
  updateActions();
  worker_->arm();
  TrainingWorker* worker = worker_;
  QMetaObject::invokeMethod(worker, [worker, settings] { worker->train(settings); }, Qt::QueuedConnection);
  emit trainingStarted();
  return true;
}

void TrainPage::cancelTraining() {
  if (!running_) return;
  worker_->cancel();  // thread-safe; the worker is busy in train(), so not a queued call
  cancelAction_->setEnabled(false);
  cancelButton_->setEnabled(false);
  stageLine_->setText(tr("Cancelling…"));
}

void TrainPage::onProgress(const session::TrainingProgress& p) {
  if (!running_) return;
  bar_->setValue(int(p.fraction * kBarSteps));
  QString line;
  if (p.level > 0)
    line = tr("Tree %1 of %2 · level %3 of %4 · %5 nodes open · %6 samples")
               .arg(p.tree)
               .arg(p.trees)
               .arg(p.level)
               .arg(p.maxDepth)
               .arg(QLocale().toString(qlonglong(p.nodesOpen)))
               .arg(QLocale().toString(qlonglong(p.samples)));
  else if (p.stage == "writing" || p.stage == "done")
    line = p.stage == "writing" ? tr("Writing the forest…") : tr("Done.");
  else
    line = tr("Tree %1 of %2 · %3").arg(p.tree).arg(p.trees).arg(QString::fromStdString(p.stage));
  if (cancelButton_->isEnabled()) stageLine_->setText(line);  // else it says "Cancelling…"
  etaLine_->setText(tr("%1 elapsed · %2 left · %3 %")
                        .arg(seconds(p.elapsedSeconds), seconds(p.etaSeconds))
                        .arg(p.fraction * 100.0, 0, 'f', 1));
  if (levelLog_.add(p)) chart_->setLevels(levelLog_.levels());
  emit progressed(p);
}

void TrainPage::showStageTimes(const StageTimes& stages) {
  // Rows are kept and updated, so the table does not flicker at each report.
  double total = 0.0;
  for (const StageTiming& s : stages) total += s.totalSeconds;
  while (stages_->topLevelItemCount() > int(stages.size()))
    delete stages_->takeTopLevelItem(stages_->topLevelItemCount() - 1);
  for (int i = 0; i < int(stages.size()); ++i) {
    const StageTiming& s = stages[std::size_t(i)];
    QTreeWidgetItem* item = stages_->topLevelItem(i);
    if (!item) {
      item = new QTreeWidgetItem(stages_);
      for (int c = 1; c < 4; ++c) item->setTextAlignment(c, Qt::AlignRight);
    }
    item->setText(0, QString::fromStdString(s.name));
    item->setText(1, QString::number(s.calls));
    item->setText(2, QString::number(s.totalSeconds, 'f', 2));
    item->setText(3, QStringLiteral("%1 %").arg(total > 0.0 ? 100.0 * s.totalSeconds / total : 0.0, 0, 'f', 1));
  }
}

void TrainPage::onFinished(const session::TrainingSummary& summary, const QString& folder) {
  bar_->setValue(kBarSteps);
  stageLine_->setText(tr("Done."));
  showStageTimes(summary.stages);
  summary_->setText(tr("Trained %1 trees in %2: %3 nodes, depth %4, %5 classes (background included); "
                       "%6 written to %7.")
                        .arg(summary.trees)
                        .arg(seconds(summary.seconds))
                        .arg(QLocale().toString(qlonglong(summary.nodes)))
                        .arg(summary.depth)
                        .arg(summary.classCount)
                        .arg(QLocale().formattedDataSize(qint64(summary.fileBytes)))
                        .arg(folder));
  stopped();
  emit forestReady(folder);
  emit trainingStopped(true);
}

void TrainPage::onFailed(ErrorKind kind, const QString& text) {
  stageLine_->setText(tr("Failed."));
  showMessage(tr("Training failed (%1 error): %2").arg(QLatin1String(toString(kind)), text), true);
  stopped();
  emit failed(kind, text);
  emit trainingStopped(false);
}

void TrainPage::onCancelled() {
  stageLine_->setText(tr("Cancelled."));
  showMessage(tr("Training cancelled; %1 is as it was.").arg(runOutput_), false);
  stopped();
  emit cancelled();
  emit trainingStopped(false);
}

void TrainPage::stopped() {
  running_ = false;
  updateActions();
}

}  // namespace hf::ui
