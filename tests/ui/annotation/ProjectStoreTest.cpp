// ProjectStore: the project round-trips through its file, is autosaved after changes,
// asks before unsaved changes are lost, and a save killed or failing half way leaves
// the previous file intact.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>
#include <csignal>
#include <filesystem>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "AnnotationTestSupport.h"
#include "hf/io/AtomicFile.h"
#include "ui/annotation/ProjectStore.h"

using namespace hf;
using namespace hf::ui;
namespace fs = std::filesystem;

namespace {
fs::path freshFolder(const char* name) {
  const fs::path folder = fs::path(HF_TEST_TMP) / "project-store" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

annotate::AnnotationProject smallProject() {
  annotate::AnnotationProject project;
  // An existing folder, so the store writes it relative to the project file.
  project.source = (fs::path(HF_TEST_TMP) / "project-store" / "source").string();
  fs::create_directories(project.source);
  project.setBox(0, test::makeBox(1));
  return project;
}

// A project of `edits` box edits: megabytes of JSON, so writing it takes a while.
annotate::AnnotationProject largeProject(int edits) {
  annotate::AnnotationProject project = smallProject();
  for (int i = 0; i < edits; ++i) project.setBox(i, test::makeBox(1 + i % 50, Eigen::Vector3f(0.001f * i, 0, 0)));
  return project;
}

SessionEdit setEdit(const annotate::WorldBox& box) { return SessionEdit{SessionEdit::Kind::Set, box}; }
}  // namespace

class ProjectStoreTest : public QObject {
  Q_OBJECT
 private slots:
  void aSavedProjectReopensTheSame() {
    const fs::path file = freshFolder("round-trip") / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QVERIFY(store.isDirty());
    QString error;
    QVERIFY2(store.saveAs(file, &error), qPrintable(error));
    QVERIFY(!store.isDirty());
    ProjectStore reopened;
    QVERIFY2(reopened.open(file, &error), qPrintable(error));
    // The source is written relative to the file's folder and read back resolved.
    annotate::AnnotationProject expected = store.project();
    expected.source = fs::absolute(store.project().source).lexically_normal().string();
    QCOMPARE(annotate::projectToJson(reopened.project()), annotate::projectToJson(expected));
    QVERIFY(!reopened.isDirty());
  }

  void openingABadFileSaysWhichFile() {
    const fs::path file = freshFolder("bad") / "project.json";
    io::writeFileAtomic(file, std::string_view("{\"version\":1,"));
    ProjectStore store;
    QString error;
    QVERIFY(!store.open(file, &error));
    QVERIFY2(error.contains("project.json"), qPrintable(error));
  }

  void changesAreAutosavedAfterTheDelay() {
    const fs::path file = freshFolder("autosave") / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QVERIFY(store.saveAs(file));
    store.setAutosaveDelay(100);
    QSignalSpy saved(&store, &ProjectStore::saved);
    annotate::WorldBox moved = test::makeBox(1, {1, 2, 0});
    store.recordEdit(setEdit(moved), 5);
    store.recordEdit(setEdit(test::makeBox(1, {1, 3, 0})), 5);
    QVERIFY(store.isDirty());
    QCOMPARE(saved.count(), 0);  // debounced: not at once
    QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 1, 3000);
    QVERIFY(!store.isDirty());
    const annotate::AnnotationProject onDisk = annotate::readProjectFile(file);
    QCOMPARE(int(onDisk.edits.size()), 2);  // the first edit and one for both changes at frame 5
    QCOMPARE(onDisk.boxesAt(5)[0].worldFromObject.translation(), Eigen::Vector3f(1, 3, 0));
    QCOMPARE(onDisk.boxesAt(4)[0].worldFromObject.translation(), Eigen::Vector3f(0, 0, 0));
  }

  void editsAtOtherFramesOrOfOtherBoxesAreKept() {
    ProjectStore store;
    store.setNew(smallProject());
    store.recordEdit(setEdit(test::makeBox(1)), 3);
    store.recordEdit(setEdit(test::makeBox(2)), 3);
    store.recordEdit(SessionEdit{SessionEdit::Kind::Remove, test::makeBox(2)}, 3);
    store.recordEdit(setEdit(test::makeBox(2)), 4);
    QCOMPARE(int(store.project().edits.size()), 4);
    QCOMPARE(int(store.project().boxesAt(3).size()), 1);
    QCOMPARE(int(store.project().boxesAt(4).size()), 2);
  }

  void closingACleanProjectAsksNothing() {
    const fs::path file = freshFolder("clean") / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QVERIFY(store.saveAs(file));
    int asked = 0;
    store.setPrompt([&](const QString&) { ++asked; return UnsavedChoice::Cancel; });
    QVERIFY(store.maybeClose());
    QCOMPARE(asked, 0);
  }

  void closingAPendingAutosaveSavesIt() {
    const fs::path file = freshFolder("pending") / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QVERIFY(store.saveAs(file));
    store.recordEdit(setEdit(test::makeBox(3)), 0);
    int asked = 0;
    store.setPrompt([&](const QString&) { ++asked; return UnsavedChoice::Cancel; });
    QVERIFY(store.maybeClose());
    QCOMPARE(asked, 0);
    QCOMPARE(int(annotate::readProjectFile(file).boxesAt(0).size()), 2);
  }

  void anUnsavedProjectAsks_data() {
    QTest::addColumn<int>("choice");
    QTest::addColumn<bool>("closes");
    QTest::addColumn<bool>("written");
    QTest::newRow("save") << int(UnsavedChoice::Save) << true << true;
    QTest::newRow("discard") << int(UnsavedChoice::Discard) << true << false;
    QTest::newRow("cancel") << int(UnsavedChoice::Cancel) << false << false;
  }
  void anUnsavedProjectAsks() {
    QFETCH(int, choice);
    QFETCH(bool, closes);
    QFETCH(bool, written);
    const fs::path file = freshFolder("ask") / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QString question;
    store.setPrompt([&](const QString& message) {
      question = message;
      return UnsavedChoice(choice);
    });
    store.setPathPrompt([&] { return std::optional<fs::path>(file); });
    QCOMPARE(store.maybeClose(), closes);
    QVERIFY(question.contains("not been saved"));
    QCOMPARE(fs::exists(file), written);
    QCOMPARE(store.isDirty(), !closes);
  }

  void cancellingThePathDialogKeepsTheProjectOpen() {
    ProjectStore store;
    store.setNew(smallProject());
    store.setPrompt([](const QString&) { return UnsavedChoice::Save; });
    store.setPathPrompt([] { return std::optional<fs::path>(); });
    QVERIFY(!store.maybeClose());
    QVERIFY(store.isDirty());
  }

  void aSaveKilledHalfWayLeavesThePreviousFile() {
    const fs::path folder = freshFolder("killed");
    const fs::path file = folder / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QVERIFY(store.saveAs(file));
    const std::string previous = io::readFileText(file);
    const annotate::AnnotationProject large = largeProject(60000);
    annotate::AnnotationProject largeOnDisk = large;
    largeOnDisk.source = "../source";
    // The child saves the large project over and over; the parent kills it the moment
    // a temporary file appears beside the project, that is, in the middle of a save.
    auto temporaries = [&] {
      std::vector<fs::path> found;
      for (const auto& entry : fs::directory_iterator(folder))
        if (entry.path().filename() != "project.json") found.push_back(entry.path());
      return found;
    };
    bool killedMidSave = false;
    for (int attempt = 0; attempt < 20 && !killedMidSave; ++attempt) {
      const pid_t child = fork();
      QVERIFY(child >= 0);
      if (child == 0) {
        ProjectStore writer;
        writer.setNew(large);
        for (;;) writer.saveAs(file);
      }
      QElapsedTimer waited;
      waited.start();
      while (temporaries().empty() && waited.elapsed() < 10000) {
      }
      kill(child, SIGKILL);
      int status = 0;
      waitpid(child, &status, 0);
      QVERIFY(WIFSIGNALED(status));
      // Either the previous file or a complete new one, never a part.
      const std::string now = io::readFileText(file);
      if (now != previous) QCOMPARE(now, annotate::projectToJson(largeOnDisk));
      const std::vector<fs::path> left = temporaries();
      killedMidSave = !left.empty();
      for (const fs::path& temporary : left) fs::remove(temporary);
    }
    QVERIFY2(killedMidSave, "no save was killed while writing");
  }

  void aSaveFailingHalfWayLeavesThePreviousFileAndStaysDirty() {
    const fs::path file = freshFolder("failing") / "project.json";
    ProjectStore store;
    store.setNew(smallProject());
    QVERIFY(store.saveAs(file));
    const std::string previous = io::readFileText(file);
    const pid_t child = fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      // A "full disk": writes beyond 4 KiB fail (EFBIG), half way through the file.
      signal(SIGXFSZ, SIG_IGN);
      rlimit limit{4096, 4096};
      setrlimit(RLIMIT_FSIZE, &limit);
      ProjectStore writer;
      QString error;
      if (!writer.open(file, &error)) _exit(2);
      writer.modify([](annotate::AnnotationProject& p) { p = largeProject(200); });
      const bool failed = !writer.save(&error);
      _exit(failed && writer.isDirty() && error.contains("project.json") ? 0 : 1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    QVERIFY(WIFEXITED(status));
    QCOMPARE(WEXITSTATUS(status), 0);
    QCOMPARE(io::readFileText(file), previous);
  }
};

QTEST_GUILESS_MAIN(ProjectStoreTest)
#include "ProjectStoreTest.moc"
