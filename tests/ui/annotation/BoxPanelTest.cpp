// BoxPanel: bad numbers are refused with a message in place and change nothing; a good
// number is one undo command on the document.
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QtTest>

#include "AnnotationTestSupport.h"
#include "ui/annotation/BoxPanel.h"

using namespace hf;
using namespace hf::ui;
using Field = BoxPanel::Field;

namespace {
void type(QLineEdit* edit, const QString& text) {
  edit->setFocus();
  edit->clear();
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
}

// What the panel's number fields stand for, in Field order.
std::array<double, 9> shown(const annotate::WorldBox& box) {
  const Eigen::Vector3f t = box.worldFromObject.translation();
  const Eigen::Vector3f a = yawPitchRollDegrees(box.worldFromObject.linear());
  return {t.x(), t.y(), t.z(), a.x(), a.y(), a.z(), box.size.x(), box.size.y(), box.size.z()};
}
}  // namespace

class BoxPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void showsTheSelectedBox() {
    BoxDocument document;
    BoxPanel panel(&document);
    QVERIFY(!panel.isEnabled());
    annotate::WorldBox box = test::makeBox(0, {1.5f, -2, 0});
    box.worldFromObject.linear() = rotationFromYawPitchRoll(30, 0, 0);
    document.addBox(box, true);
    QVERIFY(panel.isEnabled());
    QCOMPARE(panel.field(Field::X)->text(), QString("1.5000"));
    QCOMPARE(panel.field(Field::Y)->text(), QString("-2.0000"));
    QCOMPARE(panel.field(Field::Yaw)->text(), QString("30.0000"));
    QCOMPARE(panel.field(Field::SizeZ)->text(), QString("0.8000"));
    QCOMPARE(panel.field(Field::Name)->text(), QString("chair"));
    QCOMPARE(panel.classBox()->value(), 2);
  }

  void badNumbersAreRefusedWithAMessage_data() {
    QTest::addColumn<int>("field");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("says");
    QTest::newRow("letters") << int(Field::X) << "abc" << "position x: must be a number of metres";
    QTest::newRow("comma decimal") << int(Field::Y) << "1,5" << "position y: must be a number of metres";
    QTest::newRow("zero size") << int(Field::SizeX) << "0" << "size x: must be > 0";
    QTest::newRow("negative size") << int(Field::SizeZ) << "-0.2" << "size z: must be > 0";
    QTest::newRow("infinite") << int(Field::Z) << "inf" << "position z: must be a number of metres";
    QTest::newRow("far away") << int(Field::Z) << "5000" << "position z: must be within";
    QTest::newRow("angle") << int(Field::Pitch) << "400" << "pitch: must be within";
    QTest::newRow("empty") << int(Field::Yaw) << "" << "yaw: must be a number of degrees";
  }
  void badNumbersAreRefusedWithAMessage() {
    QFETCH(int, field);
    QFETCH(QString, text);
    QFETCH(QString, says);
    BoxDocument document;
    BoxPanel panel(&document);
    panel.show();
    const int id = document.addBox(test::makeBox(0), true);
    const annotate::WorldBox before = document.find(id)->box;
    QLineEdit* edit = panel.field(Field(field));
    type(edit, text);
    QVERIFY2(panel.message().startsWith(says), qPrintable(panel.message()));
    QCOMPARE(edit->toolTip(), panel.message());
    QVERIFY(edit->styleSheet().contains("background"));
    QCOMPARE(document.undoStack()->count(), 1);  // only the add
    QVERIFY(test::sameBox(document.find(id)->box, before));
  }

  void aGoodNumberIsOneUndoCommand_data() {
    QTest::addColumn<int>("field");
    QTest::addColumn<QString>("text");
    QTest::newRow("x") << int(Field::X) << "0.25";
    QTest::newRow("z") << int(Field::Z) << "-1";
    QTest::newRow("yaw") << int(Field::Yaw) << "45";
    QTest::newRow("roll") << int(Field::Roll) << "-10.5";
    QTest::newRow("size y") << int(Field::SizeY) << "1.2";
  }
  void aGoodNumberIsOneUndoCommand() {
    QFETCH(int, field);
    QFETCH(QString, text);
    BoxDocument document;
    BoxPanel panel(&document);
    panel.show();
    const int id = document.addBox(test::makeBox(0), true);
    const annotate::WorldBox before = document.find(id)->box;
    type(panel.field(Field(field)), text);
    QCOMPARE(panel.message(), QString());
    QCOMPARE(document.undoStack()->count(), 2);
    QVERIFY(std::abs(shown(document.find(id)->box)[field] - text.toDouble()) < 1e-4);
    // Focus leaving the field again (nothing typed) adds nothing.
    QMetaObject::invokeMethod(panel.field(Field(field)), "editingFinished");
    QCOMPARE(document.undoStack()->count(), 2);
    document.undoStack()->undo();
    QVERIFY(test::sameBox(document.find(id)->box, before));
    QCOMPARE(panel.field(Field(field))->text(), QString::number(shown(before)[field], 'f', 4));
  }

  void aRefusedFieldRecoversOnAGoodNumber() {
    BoxDocument document;
    BoxPanel panel(&document);
    panel.show();
    document.addBox(test::makeBox(0), true);
    type(panel.field(Field::SizeX), "big");
    QVERIFY(!panel.message().isEmpty());
    type(panel.field(Field::SizeX), "0.7");
    QCOMPARE(panel.message(), QString());
    QCOMPARE(panel.field(Field::SizeX)->toolTip(), QString());
    QCOMPARE(document.selected()->box.size.x(), 0.7f);
  }

  void classAndNameAreUndoableEdits() {
    BoxDocument document;
    BoxPanel panel(&document);
    panel.show();
    const int id = document.addBox(test::makeBox(0), true);
    panel.classBox()->setValue(7);
    type(panel.field(Field::Name), "office chair");
    QCOMPARE(document.find(id)->box.classId, 7);
    QCOMPARE(document.find(id)->box.model, std::string("office chair"));
    QCOMPARE(document.undoStack()->count(), 3);
    document.undoStack()->undo();
    document.undoStack()->undo();
    QCOMPARE(panel.classBox()->value(), 2);
    QCOMPARE(panel.field(Field::Name)->text(), QString("chair"));
  }
};

QTEST_MAIN(BoxPanelTest)
#include "BoxPanelTest.moc"
