// The pure parts of the timeline: the shared viewport (zoom round an anchor, pan, clamping, page
// turns while playing), the cursor navigation rules, and the spectrogram pyramid's level of detail
// (max-pooling keeps a one-frame click visible at every zoom).
#include <QtTest>

#include "runner/spectrogram_pyramid.h"
#include "timeline/timeline_viewport.h"
#include "workspace/cursor_navigation.h"

using namespace kp::ui;

class TimelineNavigationTest : public QObject {
  Q_OBJECT
private slots:
  void viewportZoomKeepsTheAnchor() {
    TimelineViewport v;
    v.setDuration(600.0);
    v.zoomToFit();
    QCOMPARE(v.start(), 0.0);
    QCOMPARE(v.end(), 600.0);
    v.zoom(4.0, 150.0);  // 150 s stays a quarter of the way across
    QCOMPARE(v.span(), 150.0);
    QVERIFY(std::abs((150.0 - v.start()) / v.span() - 0.25) < 1e-12);
    v.pan(1000.0);  // clamped at the end
    QCOMPARE(v.end(), 600.0);
    v.zoom(1e9, 10.0);  // clamped at the minimum span
    QCOMPARE(v.span(), TimelineViewport::kMinimumSpan);
    v.setRange(100, 110);
    v.follow(111.0);  // a page turn, keeping a little of the old page
    QVERIFY(v.start() < 111.0 && v.end() > 111.0);
    QCOMPARE(v.span(), 10.0);
  }

  void navigationRules() {
    const std::vector<double> beats = {0.5, 1.0, 1.5};
    QCOMPARE(next_time(beats, 0.0), 0.5);
    QCOMPARE(next_time(beats, 0.5), 1.0);  // from a beat: the one after
    QCOMPARE(next_time(beats, 1.5), 1.5);  // none after: stay
    QCOMPARE(previous_time(beats, 1.0), 0.5);
    QCOMPARE(previous_time(beats, 0.2), 0.2);
    QCOMPARE(step_frames(1.0, 1, 120.0), 1.0 + 1.0 / 120.0);
    QCOMPARE(step_frames(1.001, -10, 100.0), 0.9);  // from the nearest frame
    QCOMPARE(step_frames(0.01, -10, 100.0), 0.0);   // never before the start
  }

  void pyramidKeepsShortEventsAtEveryZoom() {
    kp::Spectrogram s;
    s.frames = 100000;  // ~10 minutes at 172 frames/s
    s.bins = 64;
    s.frame_rate = 172.265625;
    s.bin_hz = 344.5;
    s.power.assign(std::size_t(s.frames) * s.bins, 1e-6f);
    const int click = 77777;
    s.power[std::size_t(click) * s.bins + 10] = 1.0f;  // one loud cell
    const SpectrogramPyramid p = SpectrogramPyramid::build(s);
    QCOMPARE(p.frames(), s.frames);
    QVERIFY(p.memory_bytes() < 2 * std::size_t(s.frames) * s.bins + 1);
    const auto rows = p.rows(16, false);
    const double click_t = s.frame_time(click);
    std::vector<std::uint8_t> out;
    for (double span : {2.0, 60.0, 600.0}) {  // zoomed in, medium, the whole piece
      const double t0 = std::max(0.0, click_t - span / 3);
      p.sample(t0, t0 + span, 1000, rows, out);
      const int column = int((click_t - t0) / span * 1000);
      std::uint8_t peak = 0;
      for (int c = std::max(0, column - 1); c <= std::min(999, column + 1); ++c)
        for (std::size_t r = 0; r < rows.size(); ++r)
          peak = std::max(peak, out[c * rows.size() + r]);
      QCOMPARE(int(peak), 255);  // the loudest cell is the ceiling
      // The rest is 60 dB down: 20 dB above the 80 dB floor, 255 * 20 / 80 = 63.75 -> 63.
      QCOMPARE(int(out[0]), 63);
    }
  }
};

QTEST_MAIN(TimelineNavigationTest)
#include "test_timeline_navigation.moc"
