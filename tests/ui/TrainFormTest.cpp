// The Train page's parameter form and presets: every training parameter round-trips
// between the form and the schema, values the schema refuses are refused in place with a
// message, and presets (built-in and the user's) load and save through the schema.

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QtTest>
#include <cmath>

#include "UiTestSupport.h"
#include "hf/forest/TrainingSchema.h"
#include "ui/app/Resources.h"
#include "ui/train/TrainPage.h"
#include "ui/train/TrainingForm.h"
#include "ui/train/TrainingPresets.h"

using namespace hf;
using namespace hf::ui;

namespace {

const ParameterSchema<forest::TrainingParameters>& schema() { return forest::trainingSchema(); }

// A value of the spec's type, in range, different from `current`.
ParameterValue otherValue(const ParameterSpec& spec, const ParameterValue& current) {
  switch (spec.type) {
    case ParameterType::Boolean: return !std::get<bool>(current);
    case ParameterType::Choice:
      for (const std::string& c : spec.choices)
        if (c != std::get<std::string>(current)) return c;
      return current;
    case ParameterType::Integer: {
      const std::int64_t v = std::get<std::int64_t>(current);
      return v + 1 <= std::int64_t(std::min(spec.maximum, 9e18)) ? v + 1 : v - 1;
    }
    case ParameterType::Real: {
      const double v = std::get<double>(current);
      const double next = v + 0.25 * std::min(1.0, std::isfinite(spec.maximum) ? spec.maximum - spec.minimum : 1.0);
      return next <= spec.maximum ? next : v - 0.25 * (v - spec.minimum);
    }
    case ParameterType::Text: return std::get<std::string>(current) + "x";
  }
  return current;
}

void compareAllFields(const forest::TrainingParameters& got, const forest::TrainingParameters& want) {
  for (const auto& p : schema().parameters())
    QVERIFY2(p.get(got) == p.get(want), p.spec.name.c_str());
}

}  // namespace

class TrainFormTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { initResources(); }

  void everyParameterHasARowWithTheWidgetOfItsType() {
    TrainingForm form;
    for (const auto& p : schema().parameters()) {
      const QString name = QString::fromStdString(p.spec.name);
      QWidget* field = form.field(name);
      QVERIFY2(field, p.spec.name.c_str());
      switch (p.spec.type) {
        case ParameterType::Boolean: QVERIFY(qobject_cast<QCheckBox*>(field)); break;
        case ParameterType::Choice: QVERIFY(qobject_cast<QComboBox*>(field)); break;
        case ParameterType::Integer:
          QVERIFY(qobject_cast<QSpinBox*>(field) || qobject_cast<QLineEdit*>(field));
          if (auto* spin = qobject_cast<QSpinBox*>(field)) {
            QCOMPARE(double(spin->minimum()), p.spec.minimum);
            QCOMPARE(double(spin->maximum()), p.spec.maximum);
          }
          break;
        default: QVERIFY(qobject_cast<QLineEdit*>(field));
      }
      // The tooltip tells the meaning and the default; the unit is shown beside the field.
      QVERIFY(field->toolTip().contains(QString::fromStdString(p.spec.meaning).toHtmlEscaped().left(30)));
      QVERIFY(field->toolTip().contains(
          QStringLiteral("Default: %1").arg(QString::fromStdString(parameterValueText(p.get(schema().defaults()))))));
      if (!p.spec.unit.empty()) {
        bool shown = false;
        for (QLabel* label : field->parentWidget()->findChildren<QLabel*>())
          shown = shown || label->text() == QString::fromStdString(p.spec.unit);
        QVERIFY2(shown, p.spec.name.c_str());
      }
    }
    // The 64-bit seed cannot be a spin box: it is a checked line edit.
    QVERIFY(qobject_cast<QLineEdit*>(form.field("randomSeed")));
  }

  void formAndSchemaRoundTripEveryField() {
    TrainingForm form;
    const forest::TrainingParameters fast = schema().preset("fast");
    form.setValues(fast);
    QVERIFY(form.values() == fast);
    forest::TrainingParameters want = fast;
    QSignalSpy changed(&form, &ParameterFormBase::changed);
    for (const auto& p : schema().parameters()) {
      const ParameterValue value = otherValue(p.spec, p.get(want));
      QVERIFY2(value != p.get(want), p.spec.name.c_str());
      schema().set(want, p.spec.name, value);
      // Typed as text, the way a user enters it.
      const QString why = form.enterText(QString::fromStdString(p.spec.name),
                                         QString::fromStdString(parameterValueText(value)));
      QVERIFY2(why.isEmpty(), qPrintable(why));
      QVERIFY2(p.get(form.values()) == value, p.spec.name.c_str());
    }
    QCOMPARE(changed.count(), int(schema().parameters().size()));
    compareAllFields(form.values(), want);
    QVERIFY(form.values() == want);
    QVERIFY(form.isValid());

    // And back: a form shown the values gives them back unchanged.
    TrainingForm other;
    other.setValues(want);
    QVERIFY(other.values() == want);
  }

  void widgetsEditedDirectlyChangeTheValues() {
    TrainingForm form;
    form.setValues(schema().preset("fast"));
    auto* trees = qobject_cast<QSpinBox*>(form.field("trees"));
    QVERIFY(trees);
    trees->setValue(5);
    QCOMPARE(form.values().trees, 5);
    auto* lab = qobject_cast<QCheckBox*>(form.field("useCIELab"));
    lab->setChecked(!lab->isChecked());
    QCOMPARE(form.values().useCIELab, lab->isChecked());
    auto* subsampling = qobject_cast<QComboBox*>(form.field("subsamplingType"));
    subsampling->setCurrentText("pixelUniform");
    QCOMPARE(QString::fromStdString(std::get<std::string>(schema().get(form.values(), "subsamplingType"))),
             QStringLiteral("pixelUniform"));
    auto* cube = qobject_cast<QLineEdit*>(form.field("voteCubeSize"));
    cube->selectAll();
    QTest::keyClicks(cube, "0.5");
    QCOMPARE(std::get<double>(schema().get(form.values(), "voteCubeSize")), 0.5);
  }

  void invalidValuesAreRefusedInPlaceWithAMessage() {
    TrainingForm form;
    form.setValues(schema().preset("fast"));
    const forest::TrainingParameters before = form.values();
    QSignalSpy validity(&form, &ParameterFormBase::validityChanged);

    // A real out of range: the text stays, a message names the field, the value does not change.
    QString why = form.enterText("percentageUsageOfDispersion", "150");
    QVERIFY(!why.isEmpty());
    QVERIFY2(why.contains("percentageUsageOfDispersion"), qPrintable(why));
    QCOMPARE(form.fieldMessage("percentageUsageOfDispersion"), why);
    QCOMPARE(qobject_cast<QLineEdit*>(form.field("percentageUsageOfDispersion"))->text(), QStringLiteral("150"));
    auto* message = form.findChild<QLabel*>("message-percentageUsageOfDispersion");
    QVERIFY(message && !message->isHidden() && message->text() == why);
    QVERIFY(!form.isValid());
    QCOMPARE(form.problem(), why);
    QCOMPARE(validity.count(), 1);
    QVERIFY(form.values() == before);

    // Not a number at all.
    QVERIFY(!form.enterText("voteCubeSize", "abc").isEmpty());
    QVERIFY(form.values() == before);
    // An integer out of range, a choice not offered, a flag that is none.
    QVERIFY(!form.enterText("featureCount", "0").isEmpty());
    QVERIFY(!form.enterText("subsamplingType", "everything").isEmpty());
    QVERIFY(!form.enterText("useCIELab", "maybe").isEmpty());
    QVERIFY(!form.enterText("randomSeed", "-1").isEmpty());
    QVERIFY(!form.enterText("noSuchParameter", "1").isEmpty());
    QVERIFY(form.values() == before);

    // Fixing each one makes the form valid again.
    QVERIFY(form.enterText("percentageUsageOfDispersion", "60").isEmpty());
    QVERIFY(form.enterText("voteCubeSize", "1").isEmpty());
    QVERIFY(form.enterText("featureCount", "100").isEmpty());
    QVERIFY(form.enterText("subsamplingType", "classUniform").isEmpty());
    QVERIFY(form.enterText("useCIELab", "true").isEmpty());
    QVERIFY(!form.isValid());  // randomSeed is still refused
    QVERIFY(form.enterText("randomSeed", "12345").isEmpty());
    QVERIFY(form.isValid());
    QVERIFY(message->isHidden());
    QCOMPARE(form.values().featureCount, 100);
  }

  void aSpinBoxRefusesAnOutOfRangeKeystrokeWithAMessage() {
    TrainingForm form;
    form.show();
    auto* trees = qobject_cast<QSpinBox*>(form.field("trees"));  // 1 to 1000
    QVERIFY(trees);
    trees->setFocus();
    trees->selectAll();
    QTest::keyClicks(trees, "999");
    QCOMPARE(form.values().trees, 999);
    QTest::keyClick(trees, Qt::Key_End);
    QTest::keyClicks(trees, "9");  // 9999: past the maximum, the keystroke is dropped
    QCOMPARE(trees->value(), 999);
    QCOMPARE(form.values().trees, 999);
    QVERIFY2(form.fieldMessage("trees").contains("trees"), qPrintable(form.fieldMessage("trees")));
    QTest::keyClick(trees, Qt::Key_Backspace);  // a valid edit clears it once editing ends
    QTest::keyClick(trees, Qt::Key_Return);
    QVERIFY(form.fieldMessage("trees").isEmpty());
    QVERIFY(form.isValid());
  }

  void builtInPresetsAreTheSchemasPresets() {
    TrainingPresets presets(TrainingPresets::defaultBuiltInFolder(), QString());
    const std::vector<PresetEntry> list = presets.list();
    QVERIFY(list.size() >= 2);
    QCOMPARE(list[0].name, QStringLiteral("fast"));
    QCOMPARE(list[1].name, QStringLiteral("standard"));
    QVERIFY(list[0].builtIn && list[1].builtIn);
    compareAllFields(presets.load("fast"), schema().preset("fast"));
    compareAllFields(presets.load("standard"), schema().preset("standard"));
    // The compiled-in copy and the source tree's files are the same.
    TrainingPresets source(QFileInfo(QStringLiteral(__FILE__)).absolutePath() + "/../../resources/presets", QString());
    QVERIFY(source.load("fast") == presets.load("fast"));
    QVERIFY(source.load("standard") == presets.load("standard"));
    QVERIFY_THROWS_EXCEPTION(Error, presets.load("nonesuch"));
  }

  void userPresetsRoundTripAndBadOnesAreRefused() {
    const QString user = QString::fromStdString(test::freshTempDir("presets").string());
    TrainingPresets presets(TrainingPresets::defaultBuiltInFolder(), user);
    forest::TrainingParameters mine = schema().preset("fast");
    mine.trees = 7;
    mine.featureCount = 123;
    mine.useCIELab = true;
    const QString path = presets.save("my forest_1", mine);
    QVERIFY(QFile::exists(path));
    QVERIFY(presets.load("my forest_1") == mine);
    bool listed = false;
    for (const PresetEntry& e : presets.list()) listed = listed || (e.name == "my forest_1" && !e.builtIn);
    QVERIFY(listed);

    QVERIFY_THROWS_EXCEPTION(Error, presets.save("../escape", mine));
    QVERIFY_THROWS_EXCEPTION(Error, presets.save("Fast", mine));  // a built-in's name
    QVERIFY_THROWS_EXCEPTION(Error, presets.save("", mine));

    // A file with an unknown key is refused, naming the file and the key.
    QFile broken(user + "/broken.json");
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write(R"({"trees": 2, "treez": 3})");
    broken.close();
    try {
      presets.load("broken");
      QFAIL("a preset with an unknown key was read");
    } catch (const Error& e) {
      QVERIFY2(QString(e.what()).contains("treez") && QString(e.what()).contains("broken.json"), e.what());
    }
    QVERIFY(presets.remove("broken"));
    QVERIFY(!presets.remove("broken"));
  }

  void thePageSavesAndLoadsPresetsThroughTheForm() {
    const QString user = QString::fromStdString(test::freshTempDir("page-presets").string());
    TrainPage page;
    page.setPresetFolders(TrainingPresets::defaultBuiltInFolder(), user);
    QVERIFY(page.applyPreset("standard"));
    QCOMPARE(page.form()->values().trees, 10);
    QVERIFY(page.form()->enterText("trees", "4").isEmpty());
    QVERIFY(page.savePreset("four"));
    QVERIFY(page.applyPreset("fast"));
    QCOMPARE(page.form()->values().trees, 3);
    QVERIFY(page.applyPreset("four"));
    forest::TrainingParameters want = schema().preset("standard");
    want.trees = 4;
    QVERIFY(page.form()->values() == want);
    auto* box = page.findChild<QComboBox*>("presets");
    QVERIFY(box->findData("four") >= 0 && box->findData("fast") >= 0 && box->findData("standard") >= 0);
    // An invalid form is not saved.
    QVERIFY(!page.form()->enterText("maxDepth", "99").isEmpty());
    QVERIFY(!page.savePreset("bad"));
    QVERIFY(page.messageText().contains("maxDepth"));
    QVERIFY(!QFile::exists(user + "/bad.json"));
    QVERIFY(!page.trainAction()->isEnabled());
  }
};

QTEST_MAIN(TrainFormTest)
#include "TrainFormTest.moc"
