// The Train page's command-line script (ui/train/TrainHeadless): its options are checked
// before anything runs, a value the form refuses ends the run with the form's message,
// and a run over a tiny dataset trains, prints its summary and exits with 0.

#include <QCommandLineParser>
#include <QtTest>
#include <filesystem>

#include "UiTestSupport.h"
#include "ui/app/Resources.h"
#include "ui/train/TrainHeadless.h"
#include "ui/train/TrainPage.h"
#include "ui/train/TrainingForm.h"

using namespace hf;
using namespace hf::ui;
namespace fs = std::filesystem;

namespace {

std::optional<QString> parse(const QStringList& arguments, TrainCommandLine& options) {
  QCommandLineParser parser;
  addTrainOptions(parser);
  if (!parser.parse(QStringList{"houghfusion"} + arguments)) return parser.errorText();
  return readTrainOptions(parser, options);
}

}  // namespace

class TrainHeadlessTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { initResources(); }

  void optionsAreReadAndBadOnesRefused() {
    TrainCommandLine options;
    QVERIFY(!parse({"--train", "data", "--train-out", "trees", "--train-set", "trees=2", "--train-set",
                    "maxDepth=5", "--train-screenshot-at", "0.25"},
                   options));
    QCOMPARE(options.dataset, QStringLiteral("data"));
    QCOMPARE(options.output, QStringLiteral("trees"));
    QCOMPARE(options.preset, QStringLiteral("fast"));
    QCOMPARE(options.sets, (QStringList{"trees=2", "maxDepth=5"}));
    QCOMPARE(options.screenshotAt, 0.25);
    QVERIFY(options.requested());

    TrainCommandLine other;
    QVERIFY(!parse({}, other));
    QVERIFY(!other.requested());
    QVERIFY(parse({"--train", "data", "--train-set", "trees"}, other)->contains("NAME=VALUE"));
    QVERIFY(parse({"--train-out", "trees"}, other)->contains("--train DATASET"));
    QVERIFY(parse({"--train", "data", "--train-screenshot-at", "1.5"}, other)->contains("between 0 and 1"));
  }

  void aRefusedValueEndsTheRunWithTheFormsMessage() {
    const test::TinySynthetic data = test::writeTinySynthetic("headless-refused", 3, 80, 60);
    TrainPage page;
    TrainCommandLine options;
    options.dataset = QString::fromStdString(data.dataset.string());
    options.preset = "fast";
    options.sets = {"maxDepth=99"};
    QString outText, errText;
    QTextStream out(&outText), err(&errText);
    TrainHeadless run(page, options, out, err);
    QSignalSpy finished(&run, &TrainHeadless::finished);
    run.start();
    QVERIFY(test::waitForCount(finished, 1, 10000));
    QCOMPARE(finished.first().first().toInt(), 1);
    QVERIFY2(errText.contains("maxDepth=99") && errText.contains("maxDepth"), qPrintable(errText));
    QVERIFY(!page.running());
  }

  void aScriptedRunTrainsAndExitsWithZero() {
    const test::TinySynthetic data = test::writeTinySynthetic("headless-run", 6, 160, 120);
    const fs::path out = test::freshTempDir("headless-run-out") / "forest";
    TrainPage page;
    TrainCommandLine options;
    options.dataset = QString::fromStdString(data.dataset.string());
    options.output = QString::fromStdString(out.string());
    options.preset = "fast";
    options.device = "cpu";
    options.sets = {"trees=2", "maxDepth=5", "featureCount=30", "samplesPerImage=200", "minSampleCount=5"};
    QString outText, errText;
    QTextStream outStream(&outText), errStream(&errText);
    TrainHeadless run(page, options, outStream, errStream);
    QSignalSpy finished(&run, &TrainHeadless::finished);
    QSignalSpy ready(&page, &TrainPage::forestReady);
    run.start();
    QVERIFY(test::waitForCount(finished, 1, 120000));
    QCOMPARE(finished.first().first().toInt(), 0);
    QCOMPARE(ready.count(), 1);
    QCOMPARE(page.form()->values().trees, 2);
    QVERIFY2(outText.contains("training tree 2 of 2") && outText.contains("Trained 2 trees"), qPrintable(outText));
    QVERIFY(fs::exists(out / "tree-0.json.gz") && fs::exists(out / "tree-1.json.gz"));
  }
};

QTEST_MAIN(TrainHeadlessTest)
#include "TrainHeadlessTest.moc"
