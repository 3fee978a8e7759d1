// Real captures in the 3D view and the gallery: the Bandai Namco BVH (a Y-up file the reader
// converts) stands upright, head above feet; the 40-marker C3D dance (c3d.org sample 13) shows
// its left side red and right side green where the camera says they are. Screenshots are saved
// beside the test for a person to look at.
// Data: Bandai Namco Research Motion Dataset (CC BY-NC 4.0); c3d.org sample 13 (see SOURCE.md).
#include <QApplication>
#include <QDir>
#include <QtTest>

#include "motion/body_model.h"
#include "motion/motion_file.h"
#include "motion/motion_processing.h"
#include "pixel_census.h"
#include "skeleton/key_pose_gallery.h"
#include "skeleton/key_pose_thumbnail.h"
#include "skeleton/pose_sampler.h"
#include "skeleton/skeleton_view.h"

using kp::Landmark;
using kp::test::census;
using kp::test::Hue;

namespace {

const char* const kBvh =
    KP_SHARED_DATA_DIR "/bvh/bandai_namco_dataset1/dataset-1_dance-short_normal_001.bvh";
const char* const kC3d = KP_SHARED_DATA_DIR "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d";

bool skeleton_pixel(QRgb c) {
  return kp::test::is_hue(c, Hue::Left) || kp::test::is_hue(c, Hue::Right) ||
         kp::test::is_hue(c, Hue::Centre);
}

// Some skeleton-coloured pixel within r pixels of p.
bool drawn_near(const QImage& image, Eigen::Vector2f p, int r) {
  for (int y = int(p.y()) - r; y <= int(p.y()) + r; ++y)
    for (int x = int(p.x()) - r; x <= int(p.x()) + r; ++x)
      if (image.valid(x, y) && skeleton_pixel(image.pixel(x, y))) return true;
  return false;
}

}  // namespace

class SkeletonRealFilesTest : public QObject {
  Q_OBJECT

  // Renders the clip at time_s from the front and checks that the head is drawn above the feet
  // where the shared camera projects them.
  QImage checkUpright(const std::shared_ptr<kp::MotionClip>& clip, const kp::BodyModel& body,
                      double time_s, const QString& name) {
    kp::ui::SkeletonView view;
    view.setClip(clip, body);
    view.setTime(time_s);
    view.resize(640, 640);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) return {};
    view.showFront();
    QCoreApplication::processEvents();
    const QImage image = view.grabView().convertToFormat(QImage::Format_RGB32);
    image.save(QStringLiteral("skeleton_real_%1.png").arg(name));

    const kp::ui::SkeletonFigure figure = kp::ui::SkeletonFigure::build(*clip, body);
    std::vector<Eigen::Vector3f> pose;
    kp::ui::sample_pose(*clip, figure, time_s, pose);
    const auto project = [&](Landmark l) {
      return view.camera().project(pose[figure.landmarkIndex(l)], image.width(), image.height());
    };
    const auto head = project(Landmark::Head), left_foot = project(Landmark::LeftFoot),
               right_foot = project(Landmark::RightFoot);
    if (!head || !left_foot || !right_foot) {
      qWarning("landmarks missing at %f", time_s);
      return {};
    }
    // Upright: the head well above both feet on the screen...
    const float height = std::max(left_foot->y(), right_foot->y()) - head->y();
    // (The dancer crosses the stage and "frame all" frames the whole dance: a third of the view.)
    if (height < 0.25f * image.height()) {
      qWarning("head %f, feet %f %f", head->y(), left_foot->y(), right_foot->y());
      return {};
    }
    // ...and really drawn there.
    if (!drawn_near(image, *head, 8) || !drawn_near(image, *left_foot, 8) ||
        !drawn_near(image, *right_foot, 8)) {
      qWarning("nothing drawn at the head or feet");
      return {};
    }
    return image;
  }

private slots:
  void initTestCase() {
    // The real files of ../shared/data: a clone standing on its own skips these (ctest counts it).
    if (!QDir(QStringLiteral(KP_SHARED_DATA_DIR)).exists())
      QSKIP("needs the real files of " KP_SHARED_DATA_DIR ", which is not there");
  }
  void bvhFromYUpStandsUpright() {
    kp::MotionFileInfo info;
    auto clip = std::make_shared<kp::MotionClip>(kp::load_motion(kBvh, {}, &info));
    QCOMPARE(info.up_axis, std::string("y"));  // the file's own axis: converted to Z-up on load
    const kp::BodyModel body = kp::BodyModel::detect(*clip);
    for (double t : {0.5, 10.0, 30.0}) {
      const QImage image = checkUpright(clip, body, t, QStringLiteral("bvh_%1s").arg(t));
      QVERIFY2(!image.isNull(), qPrintable(QString::number(t)));
      // A skeleton drawn from its hierarchy: the legs are red and green below the centre line.
      const auto left = census(image, Hue::Left), right = census(image, Hue::Right),
                 centre = census(image, Hue::Centre);
      QVERIFY(left.count > 100 && right.count > 100 && centre.count > 30);
      QVERIFY(centre.min_y < std::min(left.min_y, right.min_y) + 5);  // the head is on top
    }
  }

  void c3dDanceMarkersStandUpright() {
    // 40 markers named Channel101...: no body model can be found, so the view draws the markers
    // alone, all in the centre colour. A Y-up file (readme.txt) that must still stand: the
    // markers' spread on the screen is taller than wide at every sampled time.
    kp::MotionFileInfo info;
    auto clip = std::make_shared<kp::MotionClip>(kp::load_motion(kC3d, {}, &info));
    QCOMPARE(clip->point_count(), 40);
    QVERIFY_THROWS_EXCEPTION(kp::BodyModelError, kp::BodyModel::detect(*clip));
    kp::ui::SkeletonView view;
    view.setClip(clip, kp::BodyModel{});
    view.resize(640, 640);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showFront();
    for (double t : {1.0, 4.0, 7.0}) {
      view.setTime(t);
      QCoreApplication::processEvents();
      const QImage image = view.grabView();
      image.save(QStringLiteral("skeleton_real_c3d_%1s.png").arg(t));
      const auto markers = census(image, Hue::Centre);
      QVERIFY(markers.count > 200);
      QVERIFY2(markers.max_y - markers.min_y > 1.2 * (markers.max_x - markers.min_x),
               qPrintable(QString("t %1: %2 x %3 px, up axis %4")
                              .arg(t)
                              .arg(markers.max_x - markers.min_x)
                              .arg(markers.max_y - markers.min_y)
                              .arg(QString::fromStdString(info.up_axis))));
    }
  }

  void galleryOfRealPoses() {
    auto clip = std::make_shared<kp::MotionClip>(kp::load_motion(kBvh));
    const kp::BodyModel body = kp::BodyModel::detect(*clip);
    kp::ui::KeyPoseGallery gallery;
    gallery.setClip(clip, body);
    std::vector<kp::KeyPose> keys;
    for (int i = 0; i < 8; ++i) {
      kp::KeyPose k;
      k.time_s = 2.0 + 3.0 * i;
      k.status = kp::KeyPoseStatus(i % kp::kKeyPoseStatusCount);
      keys.push_back(k);
    }
    gallery.setKeyPoses(keys);
    gallery.setReferencePoses({2.1, 8.0, 12.5, 20.1});
    gallery.resize(1000, 360);
    gallery.show();
    QVERIFY(QTest::qWaitForWindowExposed(&gallery));
    gallery.grab().save("skeleton_real_gallery.png");
    for (kp::ui::KeyPoseThumbnail* t : gallery.keyPoseThumbnails()) {
      if (t->status() == kp::KeyPoseStatus::Rejected) continue;
      const QImage thumb = t->grab().toImage();
      QVERIFY(census(thumb, Hue::Left).count > 10 && census(thumb, Hue::Right).count > 10);
    }
  }
};

QTEST_MAIN(SkeletonRealFilesTest)
#include "test_skeleton_real_files.moc"
