#pragma once
// TrainHeadless: the Train page driven from the window's command line, for scripted runs
// (CI's end-to-end test, screenshots): it fills the page as a user would (preset, then
// each --train-set into the form, dataset, forest folder, device), presses Train, prints
// one line per tree and at the end, grabs a mid-run screenshot when asked, and finishes
// with an exit code (0 trained, 1 an engine error or a refused value, 3 cancelled).
//
//   houghfusion -platform offscreen --train OUT/dataset --train-out OUT/forest
//               --train-preset fast --train-set trees=2 --train-set maxDepth=8
//               --train-screenshot docs/images/window-train.png
//
// Hooks (ui/app): addTrainOptions(parser) beside addCommandLineOptions; after parsing,
// readTrainOptions(parser, train) (a message on a bad value); then, when
// train.requested(), run TrainHeadless over the window's TrainPage after (or instead of)
// the annotation script, with the mode switched to Train for the screenshot.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTextStream>
#include <optional>

#include "ui/train/TrainingTypes.h"

class QCommandLineParser;
class QWidget;

namespace hf::ui {

class TrainPage;

struct TrainCommandLine {
  QString dataset;     ///< --train DATASET: a dataset folder or a folder of them
  QString output;      ///< --train-out DIR: the forest folder
  QString preset;      ///< --train-preset NAME (default: fast)
  QStringList sets;    ///< --train-set name=value, in order, after the preset
  QString device;      ///< --train-device cpu|cuda:N; empty: the page's choice
  QString screenshot;  ///< --train-screenshot PNG: the window, grabbed mid-run
  /// --train-screenshot-at F: the job fraction in (0, 1) the screenshot waits for.
  double screenshotAt = 0.5;

  bool requested() const { return !dataset.isEmpty(); }
};

/// Declares the --train* options on `parser`.
void addTrainOptions(QCommandLineParser& parser);
/// Reads them from a parser that has parsed; a message on a bad value.
std::optional<QString> readTrainOptions(const QCommandLineParser& parser, TrainCommandLine& options);

class TrainHeadless : public QObject {
  Q_OBJECT

 public:
  /// `shotOf`: the widget the screenshot grabs (the window); nullptr: the page's window.
  TrainHeadless(TrainPage& page, TrainCommandLine options, QTextStream& out, QTextStream& err,
                QWidget* shotOf = nullptr, QObject* parent = nullptr);
  /// Fills the page and presses Train; finished() comes when training stops.
  void start();

 signals:
  void finished(int exitCode);

 private:
  void progressed(const session::TrainingProgress& progress);
  void fail(const QString& message);

  TrainPage& page_;
  TrainCommandLine options_;
  QTextStream& out_;
  QTextStream& err_;
  QWidget* shotOf_;
  int lastTree_ = 0;
  bool shot_ = false;
  bool done_ = false;
};

}  // namespace hf::ui
