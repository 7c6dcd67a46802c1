// BoxDocument: every edit is one undo command, drags merge, undo/redo restore exactly,
// and only ready boxes reach the session.
#include <QSignalSpy>
#include <QtTest>

#include "AnnotationTestSupport.h"
#include "ui/annotation/BoxDocument.h"

using namespace hf;
using namespace hf::ui;
using hf::ui::test::makeBox;
using hf::ui::test::sameBox;


class BoxDocumentTest : public QObject {
  Q_OBJECT
 private slots:
  void addGivesTheNextIdAndTheCurrentClassAndSelectsTheBox() {
    BoxDocument document;
    document.incrementClass();
    document.incrementClass();
    annotate::WorldBox box = makeBox(0);
    box.classId = 0;
    const int first = document.addBox(box, false);
    const int second = document.addBox(box, false);
    QCOMPARE(first, 1);
    QCOMPARE(second, 2);
    QCOMPARE(document.find(first)->box.classId, 3);
    QCOMPARE(document.selectedId(), second);
    QCOMPARE(document.undoStack()->count(), 2);
  }

  void classStaysInItsRange() {
    BoxDocument document;
    document.decrementClass();
    QCOMPARE(document.currentClass(), 1);
    document.setCurrentClass(70000);
    QCOMPARE(document.currentClass(), 65535);
  }

  void reservedIdsAreNotReused() {
    BoxDocument document;
    document.reserveIdsBelow(7);
    QCOMPARE(document.addBox(makeBox(0), true), 7);
  }

  void cyclingWrapsInIdOrder() {
    BoxDocument document;
    for (int id : {4, 2, 9}) document.addBox(makeBox(id), true);
    document.select(2);
    document.selectNext();
    QCOMPARE(document.selectedId(), 4);
    document.selectNext();
    QCOMPARE(document.selectedId(), 9);
    document.selectNext();
    QCOMPARE(document.selectedId(), 2);
    document.selectPrevious();
    QCOMPARE(document.selectedId(), 9);
    document.select(0);
    document.selectPrevious();
    QCOMPARE(document.selectedId(), 9);
  }

  void dragStepsMergeIntoOneCommandAndUndoRestoresExactly() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    const annotate::WorldBox before = document.find(id)->box;
    const int drag = document.beginDrag();
    for (int i = 1; i <= 10; ++i) {
      Pose pose = before.worldFromObject;
      pose.translation().x() += 0.01f * float(i);
      QVERIFY(document.setPose(id, pose, drag));
    }
    document.endDrag(drag);
    QCOMPARE(document.undoStack()->count(), 2);  // add + one drag
    const annotate::WorldBox after = document.find(id)->box;
    QCOMPARE(after.worldFromObject.translation().x(), before.worldFromObject.translation().x() + 0.1f);
    document.undoStack()->undo();
    QVERIFY(sameBox(document.find(id)->box, before));
    document.undoStack()->redo();
    QVERIFY(sameBox(document.find(id)->box, after));
  }

  void aSecondDragIsASecondCommand() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    for (int drag = 0; drag < 2; ++drag) {
      const int dragId = document.beginDrag();
      document.setSize(id, Eigen::Vector3f(1, 1, 1 + drag), dragId);
      document.setSize(id, Eigen::Vector3f(2, 2, 2 + drag), dragId);
      document.endDrag(dragId);
    }
    QCOMPARE(document.undoStack()->count(), 3);
  }

  void editsWithoutDragIdDoNotMerge() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    document.setSize(id, Eigen::Vector3f(1, 1, 1));
    document.setSize(id, Eigen::Vector3f(2, 2, 2));
    QCOMPARE(document.undoStack()->count(), 3);
  }

  void anEditThatChangesNothingMakesNoCommand() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    QVERIFY(!document.setSize(id, document.find(id)->box.size));
    QVERIFY(!document.rename(id, "chair"));
    QCOMPARE(document.undoStack()->count(), 1);
  }

  void everyKindOfEditUndoesAndRedoesExactly() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), false);
    const auto snapshot = [&] { return document.boxes(); };
    std::vector<std::vector<DocumentBox>> states{snapshot()};
    QVERIFY(document.markReady(id));
    states.push_back(snapshot());
    QVERIFY(document.rotate(id, 2, 0.3f));
    states.push_back(snapshot());
    QVERIFY(document.setClass(id, 5));
    states.push_back(snapshot());
    QVERIFY(document.rename(id, "table"));
    states.push_back(snapshot());
    QVERIFY(document.setSize(id, Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
    states.push_back(snapshot());
    QVERIFY(document.removeBox(id));
    states.push_back(snapshot());
    QVERIFY(document.boxes().empty());
    for (int i = int(states.size()) - 2; i >= 0; --i) {
      document.undoStack()->undo();
      QVERIFY(document.boxes() == states[i]);
    }
    for (std::size_t i = 1; i < states.size(); ++i) {
      document.undoStack()->redo();
      QVERIFY(document.boxes() == states[i]);
    }
  }

  void rotationTurnsAboutTheCentre() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    const BoxShape before = BoxShape::of(document.find(id)->box);
    document.rotate(id, 0, 1.0f);
    const BoxShape after = BoxShape::of(document.find(id)->box);
    QVERIFY((shapeCentre(after) - shapeCentre(before)).norm() < 1e-6f);
    QVERIFY(std::abs(after.worldFromObject.linear()(1, 1) - std::cos(1.0f)) < 1e-6f);
  }

  void draftsStayOutOfTheSessionUntilReady() {
    BoxDocument document;
    QSignalSpy edits(&document, &BoxDocument::sessionEdit);
    const int id = document.addBox(makeBox(0), false);
    document.setSize(id, Eigen::Vector3f(1, 1, 1));
    QCOMPARE(edits.count(), 0);
    document.markReady(id);
    QCOMPARE(edits.count(), 1);
    auto edit = edits.takeFirst().at(0).value<SessionEdit>();
    QCOMPARE(edit.kind, SessionEdit::Kind::Set);
    QCOMPARE(edit.box.size, Eigen::Vector3f(1, 1, 1));
    document.undoStack()->undo();  // not ready again: out of the session
    QCOMPARE(edits.count(), 1);
    edit = edits.takeFirst().at(0).value<SessionEdit>();
    QCOMPARE(edit.kind, SessionEdit::Kind::Remove);
    QCOMPARE(edit.box.id, id);
  }

  void dragStepsAreInterimAndTheEndIsFinal() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    QSignalSpy edits(&document, &BoxDocument::sessionEdit);
    const int drag = document.beginDrag();
    document.setSize(id, Eigen::Vector3f(1, 1, 1), drag);
    document.setSize(id, Eigen::Vector3f(2, 2, 2), drag);
    QCOMPARE(edits.count(), 2);
    QVERIFY(edits.at(0).at(1).toBool());
    QVERIFY(edits.at(1).at(1).toBool());
    document.endDrag(drag);
    QCOMPARE(edits.count(), 3);
    QVERIFY(!edits.at(2).at(1).toBool());
    QCOMPARE(edits.at(2).at(0).value<SessionEdit>().box.size, Eigen::Vector3f(2, 2, 2));
  }

  void projectEditsReproduceTheDocument() {
    BoxDocument document;
    annotate::AnnotationProject project;
    connect(&document, &BoxDocument::sessionEdit, &document, [&](const SessionEdit& edit, bool interim) {
      if (!interim) project.edits.push_back(toProjectEdit(edit, 10));
    });
    const int a = document.addBox(makeBox(0), true);
    const int b = document.addBox(makeBox(0, Eigen::Vector3f(1, 0, 0)), true);
    document.rotate(a, 2, 0.5f);
    document.removeBox(b);
    std::vector<annotate::WorldBox> expected;
    for (const DocumentBox& box : document.boxes()) expected.push_back(box.box);
    const std::vector<DocumentBox> fromProject = documentBoxesAt(project, 10);
    QCOMPARE(int(fromProject.size()), 1);
    QVERIFY(sameBox(fromProject[0].box, expected[0]));
    QVERIFY(fromProject[0].ready);
    QVERIFY(documentBoxesAt(project, 9).empty());  // edits hold from their frame on
  }

  void syncTakesTheSessionsBoxesAndKeepsDrafts() {
    BoxDocument document;
    const int draft = document.addBox(makeBox(0), false);
    document.addBox(makeBox(0), true);
    const int undoCount = document.undoStack()->count();
    QSignalSpy changed(&document, &BoxDocument::changed);
    document.syncReadyBoxes({makeBox(5)});
    QCOMPARE(int(document.boxes().size()), 2);
    QVERIFY(document.find(draft) && !document.find(draft)->ready);
    QVERIFY(document.find(5) && document.find(5)->ready);
    QVERIFY(!document.find(2));
    QCOMPARE(document.undoStack()->count(), undoCount);
    QCOMPARE(changed.count(), 2);  // box 2 went, box 5 came
    QVERIFY(document.nextFreeId() >= 6);
  }
};

QTEST_GUILESS_MAIN(BoxDocumentTest)
#include "BoxDocumentTest.moc"
