// The key pose gallery and note editor in the workspace window (View > Key poses), on a generated
// performance: the gallery shows the review model's key poses and follows every edit (reject,
// accept, add, undo) and the imported reference; a click on a thumbnail moves the shared cursor
// there and selects that key pose (the A/R keys and the note editor act on it); the selected
// thumbnail is highlighted and scrolled into view; a note typed for it is one undo step, is saved
// in the session and exported.
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QScrollArea>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "analysed_window.h"
#include "annotation/session_file.h"
#include "main_window.h"
#include "review/key_pose_model.h"
#include "review_session.h"
#include "skeleton/key_pose_gallery.h"
#include "skeleton/key_pose_thumbnail.h"
#include "skeleton/pixel_census.h"  // tests/ui/skeleton/, next to this file
#include "time_cursor.h"
#include "workspace/key_pose_note_editor.h"
#include "workspace/key_pose_panel.h"
#include "workspace/session_recovery.h"
#include "workspace/workspace_actions.h"

using namespace kp::ui;
using kp::KeyPoseStatus;

namespace {

// The share of the image's pixels that are (nearly) this colour.
double share_of(const QImage& image, const QColor& colour) {
  return double(kp::test::count_colour(image, colour)) / (image.width() * image.height());
}

QAction* action_named(QWidget* window, const QString& text) {
  for (QAction* a : window->findChildren<QAction*>())
    if (a->text().remove('&') == text) return a;
  return nullptr;
}

}  // namespace

class KeyPosePanelTest : public QObject {
  Q_OBJECT
  SyntheticPerformance* perf_ = nullptr;
  MainWindow* window_ = nullptr;
  QTemporaryDir dir_;

  KeyPoseGallery* gallery() const { return window_->keyPosePanel()->gallery(); }
  const kp::AnnotationDocument& document() const { return window_->review()->document(); }
  // The thumbnail showing the key pose with this id (by time: the gallery is in time order).
  KeyPoseThumbnail* thumbnailOf(int id) const {
    const kp::KeyPose* k = document().key_pose(id);
    for (KeyPoseThumbnail* t : gallery()->keyPoseThumbnails())
      if (k && t->time() == k->time_s) return t;
    return nullptr;
  }
  void checkGalleryMatchesTheModel() const {
    const auto& keys = document().key_poses();
    const auto& thumbs = gallery()->keyPoseThumbnails();
    QCOMPARE(thumbs.size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      QCOMPARE(thumbs[i]->time(), keys[i].time_s);
      QCOMPARE(*thumbs[i]->status(), keys[i].status);
    }
  }

private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("KeyposeTests"));
    // A minute: more key poses than the window is wide, so scrolling into view is needed.
    perf_ = new SyntheticPerformance(60.0, 100.0);
    window_ = new MainWindow;
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QVERIFY2(open_analysed(*window_, *perf_, dir_.filePath(QStringLiteral("recovery"))),
             "the analysis never finished");
    QVERIFY(window_->review()->keyPoseCount() >= 20);
    window_->activateWindow();
  }
  void cleanupTestCase() {
    delete window_;
    delete perf_;
  }

  void galleryIsDockedAndShowsTheKeyPoses() {
    auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("key_poses"));
    QVERIFY(dock);
    QVERIFY(dock->isVisible());
    QVERIFY(gallery()->isVisible());
    checkGalleryMatchesTheModel();
    QVERIFY(gallery()->figures().hasFigure());
    // Figures are drawn lazily: only thumbnails that were shown have one, and never more than
    // one per thumbnail shown.
    QTRY_VERIFY(gallery()->figures().renderCount() > 0);
    QVERIFY(gallery()->figures().renderCount() < int(gallery()->keyPoseThumbnails().size()));
    // View > Key poses hides and shows it.
    QAction* toggle = action_named(window_, QStringLiteral("Key poses"));
    QVERIFY(toggle);
    QCOMPARE(toggle, dock->toggleViewAction());
    toggle->trigger();
    QVERIFY(!dock->isVisible());
    toggle->trigger();
    QVERIFY(dock->isVisible());
  }

  void clickMovesTheCursorAndSelectsTheKeyPose() {
    const auto& thumbs = gallery()->keyPoseThumbnails();
    KeyPoseThumbnail* third = thumbs[2];
    QTRY_VERIFY(!third->visibleRegion().isEmpty());
    QTest::mouseClick(third, Qt::LeftButton);
    QCOMPARE(window_->cursor()->time(), third->time());
    QVERIFY(third->isCurrent());
    QVERIFY(!thumbs[1]->isCurrent() && !thumbs[3]->isCurrent());
    const int id = window_->workspaceActions()->keyPoseAtCursor();
    QCOMPARE(id, document().key_poses()[2].id);  // the A and R keys act on it now
    QCOMPARE(window_->keyPosePanel()->noteEditor()->keyPoseId(), id);
  }

  void selectedKeyPoseIsScrolledIntoView() {
    const auto& thumbs = gallery()->keyPoseThumbnails();
    KeyPoseThumbnail* last = thumbs.back();
    QVERIFY(last->visibleRegion().isEmpty());  // a minute of key poses is wider than the window
    window_->cursor()->setTime(last->time());  // e.g. Ctrl+Right or playback reached it
    QVERIFY(last->isCurrent());
    QTRY_VERIFY(!last->visibleRegion().isEmpty());
    QVERIFY(thumbs.front()->visibleRegion().isEmpty());
  }

  // The frame and the mark carry the status's colour (the detected mark is a ring, white inside:
  // core/annotation/key_pose_status_style.h), so a status is a few per cent of the picture.
  void rejectingChangesItsThumbnailInPlace() {
    const kp::KeyPose key = document().key_poses()[4];
    QCOMPARE(key.status, KeyPoseStatus::Detected);
    window_->cursor()->setTime(key.time_s);
    const int rebuilds = gallery()->rebuildCount();
    KeyPoseThumbnail* thumb = thumbnailOf(key.id);
    QVERIFY(thumb);
    QTRY_VERIFY(!thumb->visibleRegion().isEmpty());
    const QColor detected = KeyPoseThumbnail::statusColour(KeyPoseStatus::Detected);
    const QColor rejected = KeyPoseThumbnail::statusColour(KeyPoseStatus::Rejected);
    QVERIFY(share_of(thumb->grab().toImage(), detected) > 0.05);

    // R, as the user presses it: reject and go on to the next one to review.
    QTest::keyClick(window_, Qt::Key_R);
    QCOMPARE(document().key_pose(key.id)->status, KeyPoseStatus::Rejected);
    QCOMPARE(*thumb->status(), KeyPoseStatus::Rejected);
    QVERIFY(
        thumb->accessibleName().contains(KeyPoseThumbnail::statusName(KeyPoseStatus::Rejected)));
    const QImage image = thumb->grab().toImage();
    QVERIFY(share_of(image, rejected) > 0.05);
    QVERIFY(share_of(image, detected) < 0.01);
    QCOMPARE(gallery()->rebuildCount(), rebuilds);    // updated in place, not rebuilt
    QVERIFY(window_->cursor()->time() > key.time_s);  // on to the next
    checkGalleryMatchesTheModel();

    window_->review()->undoStack()->undo();
    QCOMPARE(*thumb->status(), KeyPoseStatus::Detected);
    QVERIFY(share_of(thumb->grab().toImage(), detected) > 0.05);
    window_->review()->undoStack()->redo();
    QCOMPARE(*thumb->status(), KeyPoseStatus::Rejected);
    window_->review()->undoStack()->undo();
    checkGalleryMatchesTheModel();
  }

  void acceptMoveAddAndDeleteFollowTheModel() {
    KeyPoseModel* model = window_->review();
    const kp::KeyPose key = document().key_poses()[6];
    QVERIFY(model->acceptKeyPose(key.id));
    checkGalleryMatchesTheModel();
    // A small move keeps the column: the same thumbnail shows the new time and a new figure.
    const int renders = gallery()->figures().renderCount();
    QVERIFY(model->moveKeyPose(key.id, key.time_s + 0.05));
    checkGalleryMatchesTheModel();
    KeyPoseThumbnail* moved = thumbnailOf(key.id);
    QCOMPARE(*moved->status(), KeyPoseStatus::Moved);
    moved->grab();
    QCOMPARE(gallery()->figures().renderCount(), renders + 1);
    // Adding makes a new column; undoing it removes the column again.
    const std::size_t before = gallery()->keyPoseThumbnails().size();
    const double free_time =
        0.5 * (document().key_poses()[10].time_s + document().key_poses()[11].time_s);
    const int added = model->addKeyPose(free_time);
    QVERIFY(added > 0);
    QCOMPARE(gallery()->keyPoseThumbnails().size(), before + 1);
    QCOMPARE(*thumbnailOf(added)->status(), KeyPoseStatus::Added);
    checkGalleryMatchesTheModel();
    model->undoStack()->undo();
    QCOMPARE(gallery()->keyPoseThumbnails().size(), before);
    QVERIFY(model->deleteKeyPose(key.id));
    QCOMPARE(gallery()->keyPoseThumbnails().size(), before - 1);
    checkGalleryMatchesTheModel();
    for (int i = 0; i < 3; ++i) model->undoStack()->undo();  // delete, move, accept
    QCOMPARE(document().key_pose(key.id)->status, KeyPoseStatus::Detected);
    checkGalleryMatchesTheModel();
  }

  void referenceIsTheSecondRow() {
    const auto& keys = document().key_poses();
    // Every other detection has a reference 20 ms late; one reference far from any detection.
    std::vector<double> reference;
    for (std::size_t i = 0; i < keys.size(); i += 2) reference.push_back(keys[i].time_s + 0.020);
    reference.push_back(keys.back().time_s + 3.0);
    const QString path = dir_.filePath(QStringLiteral("reference.csv"));
    {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("time_s\n");
      for (double t : reference) file.write(QByteArray::number(t, 'f', 6) + "\n");
    }
    QVERIFY(window_->importReference(path));
    const auto& refs = gallery()->referenceThumbnails();
    const auto& thumbs = gallery()->keyPoseThumbnails();
    QCOMPARE(refs.size(), reference.size());
    for (std::size_t i = 0; i + 1 < refs.size(); ++i) {
      QVERIFY(std::abs(refs[i]->time() - reference[i]) < 1e-6);
      QVERIFY(!refs[i]->status().has_value());
      // Under the detection it matches, one row down.
      QCOMPARE(refs[i]->x(), thumbs[2 * i]->x());
      QVERIFY(refs[i]->y() > thumbs[2 * i]->y() + thumbs[2 * i]->height() / 2);
    }
    QVERIFY(refs.back()->x() > thumbs.back()->x());  // the miss: a column of its own at the end
    // A click on a reference thumbnail moves the cursor too.
    refs[1]->click();
    QCOMPARE(window_->cursor()->time(), refs[1]->time());
    window_->review()->undoStack()->undo();  // the import is undoable: the row goes
    QVERIFY(gallery()->referenceThumbnails().empty());
  }

  void noteIsUndoableSavedAndExported() {
    const kp::KeyPose key = document().key_poses()[3];
    window_->cursor()->setTime(key.time_s);
    KeyPoseNoteEditor* editor = window_->keyPosePanel()->noteEditor();
    QCOMPARE(editor->keyPoseId(), key.id);
    QVERIFY(editor->summary().contains(QString::number(key.time_s, 'f', 2)));
    QVERIFY(editor->summary().contains(KeyPoseThumbnail::statusName(KeyPoseStatus::Detected)));
    QLineEdit* field = editor->noteField();
    QVERIFY(field->isEnabled());
    const int count = window_->review()->keyPoseCount();
    const int steps = window_->review()->undoStack()->index();
    field->setFocus();
    // Letters that are review keys (A accept, R reject) and Enter (add) go into the note.
    QTest::keyClicks(field, QStringLiteral("rest and arms"));
    QTest::keyClick(field, Qt::Key_Return);
    QCOMPARE(document().key_pose(key.id)->note, std::string("rest and arms"));
    QCOMPARE(document().key_pose(key.id)->status, KeyPoseStatus::Detected);
    QCOMPARE(window_->review()->keyPoseCount(), count);
    QCOMPARE(window_->review()->undoStack()->index(), steps + 1);  // one edit, one undo step

    window_->review()->undoStack()->undo();
    QVERIFY(document().key_pose(key.id)->note.empty());
    QCOMPARE(field->text(), QString());
    window_->review()->undoStack()->redo();
    QCOMPARE(field->text(), QStringLiteral("rest and arms"));

    // Escape forgets what was typed and nothing is pushed.
    QTest::keyClicks(field, QStringLiteral(" xyz"));
    QTest::keyClick(field, Qt::Key_Escape);
    QCOMPARE(field->text(), QStringLiteral("rest and arms"));
    field->clearFocus();
    QCOMPARE(window_->review()->undoStack()->index(), steps + 1);

    // Typing, then going on to the next key pose (Ctrl+Right, a click): the typing is kept for
    // the key pose it was typed for, as one more undo step.
    const kp::KeyPose next = document().key_poses()[4];
    field->setFocus();
    QTest::keyClicks(field, QStringLiteral(", fan"));
    window_->cursor()->setTime(next.time_s);
    QCOMPARE(document().key_pose(key.id)->note, std::string("rest and arms, fan"));
    QCOMPARE(editor->keyPoseId(), next.id);
    QCOMPARE(field->text(), QString());
    QCOMPARE(window_->review()->undoStack()->index(), steps + 2);
    window_->review()->undoStack()->undo();
    QCOMPARE(document().key_pose(key.id)->note, std::string("rest and arms"));

    // Away from any key pose, there is nothing to annotate.
    window_->cursor()->setTime(
        0.5 * (document().key_poses()[0].time_s + document().key_poses()[1].time_s));
    QCOMPARE(editor->keyPoseId(), 0);
    QVERIFY(!field->isEnabled());

    // Saved in the session, and in the CSV export.
    const QString session = dir_.filePath(QStringLiteral("noted.json"));
    window_->session()->save(session);
    const kp::Session loaded = kp::read_session(session.toStdString());
    QCOMPARE(loaded.annotations.key_pose(key.id)->note, std::string("rest and arms"));
    const QString csv = dir_.filePath(QStringLiteral("noted.csv"));
    QVERIFY(window_->exportReview(ReviewExport::Csv, csv));
    QFile file(csv);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().contains("rest and arms"));
  }
};

QTEST_MAIN(KeyPosePanelTest)
#include "test_key_pose_panel.moc"
