// The key pose gallery: one thumbnail per key pose showing its status colour and the skeleton in
// side colours, a second row for the reference aligned under the matching detections, clicks
// moving the shared cursor, and the cursor's pose highlighted.
#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

#include <set>

#include "pixel_census.h"
#include "skeleton/key_pose_gallery.h"
#include "skeleton/key_pose_thumbnail.h"
#include "skeleton_test_poses.h"
#include "time_cursor.h"

using kp::KeyPose;
using kp::KeyPoseStatus;
using kp::ui::KeyPoseThumbnail;

namespace {

KeyPose key(double t, KeyPoseStatus s) {
  KeyPose k;
  k.time_s = t;
  k.status = s;
  return k;
}

}  // namespace

class KeyPoseGalleryTest : public QObject {
  Q_OBJECT
private slots:
  void eachThumbnailShowsItsStatusAndThePose() {
    const auto dancer = kp::test::t_pose(true);
    kp::ui::KeyPoseGallery gallery;
    gallery.setClip(dancer.clip, dancer.body);
    const KeyPoseStatus all[] = {KeyPoseStatus::Detected, KeyPoseStatus::Accepted,
                                 KeyPoseStatus::Moved, KeyPoseStatus::Rejected,
                                 KeyPoseStatus::Added};
    std::vector<KeyPose> keys;
    for (int i = 0; i < 5; ++i)
      keys.push_back(key(0.2 * (4 - i), all[i]));  // out of order on purpose
    gallery.setKeyPoses(keys);
    gallery.resize(700, 220);
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    gallery.grab().save("key_pose_gallery.png");
    const auto& thumbs = gallery.keyPoseThumbnails();
    QCOMPARE(int(thumbs.size()), 5);
    QVERIFY(gallery.referenceThumbnails().empty());
    for (std::size_t i = 1; i < thumbs.size(); ++i)
      QVERIFY(thumbs[i - 1]->time() < thumbs[i]->time());
    std::set<QRgb> seen;
    for (KeyPoseThumbnail* t : thumbs) {
      const QImage image = t->grab().toImage();
      const QColor status = KeyPoseThumbnail::statusColour(t->status());
      // The frame round the thumbnail (at least its perimeter x 4 px, less the badge) is the
      // status colour...
      const int frame = kp::test::count_colour(image, status);
      QVERIFY2(
          frame > 2 * (image.width() + image.height()) * 3,
          qPrintable(
              QString("%1: %2 px").arg(KeyPoseThumbnail::statusName(*t->status())).arg(frame)));
      seen.insert(status.rgb());
      // ...and the skeleton shows its left arm red on the right and its right arm green on the
      // left (front view), except when rejected, when it is greyed out.
      const auto left = kp::test::census(image, kp::test::Hue::Left);
      const auto right = kp::test::census(image, kp::test::Hue::Right);
      if (t->status() == KeyPoseStatus::Rejected) {
        QCOMPARE(left.count, 0);
      } else {
        QVERIFY(left.count > 20 && right.count > 20);
        QVERIFY(left.mean_x > right.mean_x + 15);
      }
      QVERIFY(t->accessibleName().contains(KeyPoseThumbnail::statusName(*t->status())));
    }
    QCOMPARE(int(seen.size()), 5);  // five distinct status colours
  }

  void clickMovesTheCursorAndHighlights() {
    const auto dancer = kp::test::t_pose(true, 31, 10.0);
    kp::ui::KeyPoseGallery gallery;
    kp::ui::TimeCursor cursor;
    cursor.setDuration(3.0);
    gallery.setClip(dancer.clip, dancer.body);
    gallery.setTimeCursor(&cursor);
    gallery.setKeyPoses({key(0.5, KeyPoseStatus::Detected), key(1.7, KeyPoseStatus::Accepted)});
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    QSignalSpy clicked(&gallery, &kp::ui::KeyPoseGallery::poseClicked);
    KeyPoseThumbnail* second = gallery.keyPoseThumbnails()[1];
    QTest::mouseClick(second, Qt::LeftButton);
    QCOMPARE(clicked.count(), 1);
    QCOMPARE(clicked.first().first().toDouble(), 1.7);
    QCOMPARE(cursor.time(), 1.7);
    QVERIFY(second->isCurrent());
    QVERIFY(!gallery.keyPoseThumbnails()[0]->isCurrent());
    cursor.setTime(1.0);
    QVERIFY(!second->isCurrent());
    // The keyboard too: focus and Space.
    KeyPoseThumbnail* first = gallery.keyPoseThumbnails()[0];
    first->setFocus();
    QTest::keyClick(first, Qt::Key_Space);
    QCOMPARE(cursor.time(), 0.5);
    QVERIFY(first->isCurrent());
  }

  void referenceRowAlignsUnderMatches() {
    const auto dancer = kp::test::t_pose(true, 101, 10.0);
    kp::ui::KeyPoseGallery gallery;
    gallery.setClip(dancer.clip, dancer.body);
    gallery.setKeyPoses({key(1.0, KeyPoseStatus::Detected), key(3.0, KeyPoseStatus::Detected),
                         key(8.0, KeyPoseStatus::Accepted)});
    // 1.1 matches 1.0; 5.0 was missed; 3.0 and 8.0 have no reference (false alarms?).
    gallery.setReferencePoses({5.0, 1.1});
    gallery.resize(900, 360);
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    gallery.grab().save("key_pose_gallery_reference.png");
    const auto& keys = gallery.keyPoseThumbnails();
    const auto& refs = gallery.referenceThumbnails();
    QCOMPARE(int(refs.size()), 2);
    QCOMPARE(refs[0]->time(), 1.1);
    QVERIFY(!refs[0]->status().has_value());
    // Same column as its match, a row below; the missed one has a column of its own between 3 s
    // and 8 s.
    QCOMPARE(refs[0]->x(), keys[0]->x());
    QVERIFY(refs[0]->y() > keys[0]->y() + keys[0]->height() / 2);
    QVERIFY(refs[1]->x() > keys[1]->x() && refs[1]->x() < keys[2]->x());
    gallery.setReferencePoses({});
    QVERIFY(gallery.referenceThumbnails().empty());
  }

  void figuresAreDrawnWhenShownAndOnlyOnce() {
    // 200 key poses, far more than fit: only those on screen are drawn, each once.
    const auto dancer = kp::test::t_pose(true, 2001, 10.0);
    kp::ui::KeyPoseGallery gallery;
    gallery.setClip(dancer.clip, dancer.body);
    std::vector<KeyPose> keys;
    for (int i = 0; i < 200; ++i) keys.push_back(key(0.5 + i, KeyPoseStatus::Detected));
    gallery.setKeyPoses(keys);
    QCOMPARE(gallery.figures().renderCount(), 0);  // nothing drawn before it shows
    gallery.resize(600, 220);
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    const auto& thumbs = gallery.keyPoseThumbnails();
    int on_screen = 0;
    for (KeyPoseThumbnail* t : thumbs) on_screen += !t->visibleRegion().isEmpty();
    QVERIFY(on_screen >= 3 && on_screen < 10);
    QTRY_COMPARE(gallery.figures().renderCount(), on_screen);
    gallery.repaint();
    QCOMPARE(gallery.figures().renderCount(), on_screen);  // cached

    // A review decision updates the thumbnail in place; its figure (greyed) is drawn once.
    const int rebuilds = gallery.rebuildCount();
    KeyPoseThumbnail* second = thumbs[1];
    keys[1].status = KeyPoseStatus::Rejected;
    gallery.setKeyPoses(keys);
    QCOMPARE(gallery.rebuildCount(), rebuilds);
    QCOMPARE(gallery.keyPoseThumbnails()[1], second);
    QCOMPARE(*second->status(), KeyPoseStatus::Rejected);
    QCOMPARE(kp::test::census(second->grab().toImage(), kp::test::Hue::Left).count, 0);
    QCOMPARE(gallery.figures().renderCount(), on_screen + 1);

    // Adding one builds the strip again, but the figures already drawn are reused.
    keys.push_back(key(0.75, KeyPoseStatus::Added));
    gallery.setKeyPoses(keys);
    QCOMPARE(gallery.rebuildCount(), rebuilds + 1);
    QCOMPARE(int(gallery.keyPoseThumbnails().size()), 201);
    QCOMPARE(*gallery.keyPoseThumbnails()[1]->status(), KeyPoseStatus::Added);
    QCoreApplication::processEvents();
    gallery.repaint();
    QVERIFY(gallery.figures().renderCount() <= on_screen + 3);
  }

  void rebuildingKeepsTheViewWhereItWas() {
    const auto dancer = kp::test::t_pose(true, 2001, 10.0);
    kp::ui::KeyPoseGallery gallery;
    kp::ui::TimeCursor cursor;
    cursor.setDuration(200.0);
    gallery.setClip(dancer.clip, dancer.body);
    gallery.setTimeCursor(&cursor);
    std::vector<KeyPose> keys;
    for (int i = 0; i < 200; ++i) keys.push_back(key(0.5 + i, KeyPoseStatus::Detected));
    gallery.setKeyPoses(keys);
    gallery.resize(600, 220);
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    cursor.setTime(keys[150].time_s);  // far along the strip
    QTRY_VERIFY(!gallery.keyPoseThumbnails()[150]->visibleRegion().isEmpty());
    // Adding one next to it builds the strip again: the view must not jump back to the start.
    keys.push_back(key(keys[150].time_s + 0.3, KeyPoseStatus::Added));
    gallery.setKeyPoses(keys);
    QCoreApplication::processEvents();
    const auto& thumbs = gallery.keyPoseThumbnails();
    QVERIFY(thumbs[150]->isCurrent());
    QVERIFY(!thumbs[150]->visibleRegion().isEmpty());
    QVERIFY(!thumbs[151]->visibleRegion().isEmpty());  // the one added
    QVERIFY(thumbs[0]->visibleRegion().isEmpty());
    // With the cursor on no key pose, the strip stays where it was too.
    cursor.setTime(keys[150].time_s + 0.6);
    keys.erase(keys.begin() + 10);
    gallery.setKeyPoses(keys);
    QCoreApplication::processEvents();
    QVERIFY(!gallery.keyPoseThumbnails()[149]->visibleRegion().isEmpty());
  }

  void emptyGallerySaysSo() {
    kp::ui::KeyPoseGallery gallery;
    gallery.setKeyPoses(
        {key(1.0, KeyPoseStatus::Detected)});  // no clip: thumbnails without a figure
    QCOMPARE(int(gallery.keyPoseThumbnails().size()), 1);
    gallery.setKeyPoses({});
    QVERIFY(gallery.keyPoseThumbnails().empty());
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    const auto labels = gallery.findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(),
                        [](QLabel* l) { return l->isVisible() && !l->text().isEmpty(); }));
  }
};

QTEST_MAIN(KeyPoseGalleryTest)
#include "test_key_pose_gallery.moc"
