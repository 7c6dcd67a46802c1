#include "ui/train/TrainHeadless.h"

#include <QCommandLineParser>
#include <QPixmap>
#include <QTimer>
#include <QWidget>

#include "ui/train/TrainPage.h"
#include "ui/train/TrainingForm.h"

namespace hf::ui {

void addTrainOptions(QCommandLineParser& parser) {
  parser.addOptions({
      {"train", "Train a forest on the dataset folder (or folder of datasets) DATASET from the Train page.",
       "DATASET"},
      {"train-out", "The forest folder --train writes (default: DATASET/../forest).", "DIR"},
      {"train-preset", "The training preset --train starts from: fast, standard or one of yours (default fast).",
       "NAME"},
      {"train-set", "Sets a training parameter in the form after the preset (repeatable), e.g. trees=2.",
       "NAME=VALUE"},
      {"train-device", "The device --train uses: cpu or cuda:N (default: the first GPU, else cpu).", "DEVICE"},
      {"train-screenshot", "Write a PNG of the window while --train runs.", "PNG"},
      {"train-screenshot-at", "The share of the training, in (0, 1), the screenshot waits for (default 0.5).",
       "F"},
  });
}

std::optional<QString> readTrainOptions(const QCommandLineParser& parser, TrainCommandLine& options) {
  options.dataset = parser.value("train");
  options.output = parser.value("train-out");
  options.preset = parser.isSet("train-preset") ? parser.value("train-preset") : QStringLiteral("fast");
  options.sets = parser.values("train-set");
  options.device = parser.value("train-device");
  options.screenshot = parser.value("train-screenshot");
  if (parser.isSet("train-screenshot-at")) {
    bool ok = false;
    options.screenshotAt = parser.value("train-screenshot-at").toDouble(&ok);
    if (!ok || options.screenshotAt <= 0.0 || options.screenshotAt >= 1.0)
      return QStringLiteral("--train-screenshot-at: a number between 0 and 1, not '%1'")
          .arg(parser.value("train-screenshot-at"));
  }
  for (const QString& set : options.sets)
    if (!set.contains(QLatin1Char('=')))
      return QStringLiteral("--train-set: NAME=VALUE, not '%1'").arg(set);
  const bool any = parser.isSet("train-out") || parser.isSet("train-preset") || parser.isSet("train-set") ||
                   parser.isSet("train-device") || parser.isSet("train-screenshot");
  if (any && options.dataset.isEmpty()) return QStringLiteral("the --train-* options need --train DATASET");
  return std::nullopt;
}

TrainHeadless::TrainHeadless(TrainPage& page, TrainCommandLine options, QTextStream& out, QTextStream& err,
                             QWidget* shotOf, QObject* parent)
    : QObject(parent), page_(page), options_(std::move(options)), out_(out), err_(err), shotOf_(shotOf) {}

void TrainHeadless::start() {
  if (!page_.applyPreset(options_.preset)) return fail(page_.messageText());
  for (const QString& set : options_.sets) {
    const int eq = set.indexOf(QLatin1Char('='));
    const QString why = page_.form()->enterText(set.left(eq).trimmed(), set.mid(eq + 1).trimmed());
    if (!why.isEmpty()) return fail(QStringLiteral("--train-set %1: %2").arg(set, why));
  }
  page_.setDataset(options_.dataset);
  if (page_.dataset() != options_.dataset) return fail(page_.messageText());
  if (!options_.output.isEmpty()) page_.setOutputFolder(options_.output);
  if (!options_.device.isEmpty() && !page_.setDevice(options_.device))
    return fail(QStringLiteral("--train-device %1: not a device of this machine").arg(options_.device));

  connect(&page_, &TrainPage::progressed, this, &TrainHeadless::progressed);
  connect(&page_, &TrainPage::forestReady, this, [this](const QString& folder) {
    out_ << page_.summaryText() << "\n";
    out_.flush();
    if (!options_.screenshot.isEmpty() && !shot_)
      err_ << "houghfusion: the training ended before the screenshot's share; none written\n";
    done_ = true;
    Q_UNUSED(folder);
    emit finished(options_.screenshot.isEmpty() || shot_ ? 0 : 1);
  });
  connect(&page_, &TrainPage::failed, this, [this](ErrorKind kind, const QString& message) {
    fail(QStringLiteral("%1 error: %2").arg(QLatin1String(toString(kind)), message));
  });
  connect(&page_, &TrainPage::cancelled, this, [this] {
    out_ << "training cancelled\n";
    out_.flush();
    done_ = true;
    emit finished(3);
  });
  out_ << "training on " << page_.dataset() << " into " << page_.outputFolder() << " (" << page_.device()
       << ", preset " << options_.preset << (options_.sets.isEmpty() ? "" : " with ") << options_.sets.join(", ")
       << ")\n";
  out_.flush();
  if (!page_.startTraining()) fail(page_.messageText());
}

void TrainHeadless::progressed(const session::TrainingProgress& p) {
  if (p.tree != lastTree_ && p.tree > 0) {
    lastTree_ = p.tree;
    out_ << "training tree " << p.tree << " of " << p.trees << ", " << QString::number(p.elapsedSeconds, 'f', 1)
         << " s\n";
    out_.flush();
  }
  if (!options_.screenshot.isEmpty() && !shot_ && p.fraction >= options_.screenshotAt) {
    shot_ = true;
    QWidget* target = shotOf_ ? shotOf_ : page_.window();
    if (!target->grab().save(options_.screenshot))
      err_ << "houghfusion: cannot write " << options_.screenshot << "\n";
    else
      out_ << "wrote " << options_.screenshot << " at " << QString::number(100.0 * p.fraction, 'f', 0) << " %\n";
    out_.flush();
  }
}

void TrainHeadless::fail(const QString& message) {
  if (done_) return;
  done_ = true;
  err_ << "houghfusion: " << message << "\n";
  err_.flush();
  // Queued: start() may fail before the caller has connected to finished().
  QTimer::singleShot(0, this, [this] { emit finished(1); });
}

}  // namespace hf::ui
