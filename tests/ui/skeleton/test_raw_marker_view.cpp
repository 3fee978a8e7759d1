// The raw marker view: a capture no body model maps (the Phoenix dance's Channel101...) is drawn
// as labelled points that play with the time; a label shows for the marker under the mouse and
// for all of them when toggled; a marker in a gap is listed as such; the markers a mapping
// selects are ringed; and once a body model maps the file the skeleton's lines appear.
// Data: c3d.org sample 13 (see its SOURCE.md).
#include <QApplication>
#include <algorithm>

#include <QDir>
#include <QMouseEvent>
#include <QtTest>

#include "motion/body_mapping.h"
#include "motion/motion_file.h"
#include "pixel_census.h"
#include "skeleton/skeleton_gl_widget.h"
#include "skeleton/skeleton_view.h"

using kp::test::census;
using kp::test::Hue;

namespace {
const char* const kDance = KP_SHARED_DATA_DIR "/c3d/c3d_org_sample13_phoenix_dance/Dance1.c3d";

std::shared_ptr<kp::MotionClip> dance() {
  return std::make_shared<kp::MotionClip>(kp::load_motion(kDance));
}
}  // namespace

class RawMarkerViewTest : public QObject {
  Q_OBJECT

private slots:
  void initTestCase() {
    // The real files of ../shared/data: a clone standing on its own skips these (ctest counts it).
    if (!QDir(QStringLiteral(KP_SHARED_DATA_DIR)).exists())
      QSKIP("needs the real files of " KP_SHARED_DATA_DIR ", which is not there");
  }
  void markersPlayWithTheTime() {
    auto clip = dance();
    kp::ui::SkeletonView view;
    view.setClip(clip, kp::BodyModel());
    view.resize(640, 640);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setTime(1.0);
    QCoreApplication::processEvents();
    const auto a = census(view.grabView(), Hue::Centre);
    view.setTime(4.0);
    QCoreApplication::processEvents();
    const auto b = census(view.grabView(), Hue::Centre);
    QVERIFY(a.count > 200 && b.count > 200);
    // The dancer moved between the two times: the markers are elsewhere on the screen.
    QVERIFY2(std::abs(a.mean_x - b.mean_x) + std::abs(a.mean_y - b.mean_y) > 5.0,
             qPrintable(QStringLiteral("%1,%2 -> %3,%4")
                            .arg(a.mean_x)
                            .arg(a.mean_y)
                            .arg(b.mean_x)
                            .arg(b.mean_y)));
  }

  void labelsOnHoverAndToggled() {
    auto clip = dance();
    kp::ui::SkeletonView view;
    view.setClip(clip, kp::BodyModel());
    view.resize(640, 640);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setTime(2.0);
    QCoreApplication::processEvents();
    QVERIFY(view.overlay().labels.empty());  // none until asked
    view.labelsAction()->setChecked(true);
    const kp::ui::MarkerOverlay all = view.overlay();
    QCOMPARE(int(all.labels.size() + all.in_gap.size()), 40);
    view.labelsAction()->setChecked(false);
    // The mouse over one marker: its label alone.
    auto* gl = view.findChild<kp::ui::SkeletonGlWidget*>();
    QVERIFY(gl);
    const kp::ui::MarkerLabel target = all.labels[all.labels.size() / 2];
    // (The overlay's positions are the GL widget's own pixels.)
    QMouseEvent move(QEvent::MouseMove, target.position, gl->mapToGlobal(target.position),
                     Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(gl, &move);
    QVERIFY(gl->hoveredMarker().has_value());
    const kp::ui::MarkerOverlay hovered = view.overlay();
    QCOMPARE(int(hovered.labels.size()), 1);
    // Nearest marker within 10 px: the target or one drawn on top of it.
    QVERIFY((hovered.labels[0].position - target.position).manhattanLength() < 20);
    // The label is written in the picture the user sees.
    const QImage shown = gl->grab().toImage();
    const QImage bare = gl->grabFramebuffer();
    QVERIFY(shown.convertToFormat(QImage::Format_RGB32) !=
            bare.convertToFormat(QImage::Format_RGB32));
  }

  void gapsAreListed() {
    auto clip = dance();
    // Marker 5 is in a gap from 1.5 s to 2.5 s.
    clip->unpack();
    const int f0 = int(1.5 * clip->frame_rate), f1 = int(2.5 * clip->frame_rate);
    for (int f = f0; f <= f1; ++f)
      for (int a = 0; a < 3; ++a)
        clip->xyz[(std::size_t(f) * std::size_t(clip->point_count()) + 5) * 3 + std::size_t(a)] =
            NAN;
    kp::ui::SkeletonView view;
    view.setClip(clip, kp::BodyModel());
    view.resize(480, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QString name = QString::fromStdString(clip->point_names[5]);
    view.setTime(2.0);
    QVERIFY(view.overlay().in_gap.size() >= 1);
    QVERIFY(std::find(view.overlay().in_gap.begin(), view.overlay().in_gap.end(), name) !=
            view.overlay().in_gap.end());
    view.setTime(3.5);
    QVERIFY(std::find(view.overlay().in_gap.begin(), view.overlay().in_gap.end(), name) ==
            view.overlay().in_gap.end());
  }

  void selectionIsRingedAndMappedFileGetsLines() {
    auto clip = dance();
    kp::ui::SkeletonView view;
    view.setClip(clip, kp::BodyModel());
    view.resize(640, 640);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setTime(2.0);
    view.setHighlighted({0, 1});
    QCOMPARE(int(view.overlay().highlights.size()), 2);
    QCoreApplication::processEvents();
    const int raw = census(view.grabView(), Hue::Centre).count;
    // Any mapping of the eight landmarks gives the stick figure's lines between them.
    kp::BodyMapping m;
    for (int l = 0; l < kp::kRequiredLandmarkCount; ++l)
      m.labels[std::size_t(l)] = {clip->point_names[std::size_t(l * 4)]};
    view.setClip(clip, kp::body_from_mapping(m, *clip));
    view.setTime(2.0);
    QCoreApplication::processEvents();
    const QImage mapped = view.grabView();
    const int lines = census(mapped, Hue::Centre).count + census(mapped, Hue::Left).count +
                      census(mapped, Hue::Right).count;
    QVERIFY2(lines > raw + 100, qPrintable(QStringLiteral("%1 -> %2").arg(raw).arg(lines)));
  }
};

QTEST_MAIN(RawMarkerViewTest)
#include "test_raw_marker_view.moc"
