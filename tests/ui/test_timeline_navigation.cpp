// The pure parts of the timeline: the shared viewport (zoom round an anchor, pan, clamping, page
// turns while playing), the cursor navigation rules, and the spectrogram pyramid's level of detail
// (max-pooling keeps a one-frame click visible at every zoom).
#include <QtTest>

#include <cmath>
#include <random>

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
    // The full level and the pooled ones (a quarter of the one below each): 4/3 of the full one.
    QVERIFY(p.memory_bytes() < std::size_t(s.frames) * s.bins * 4 / 3 + 64 * s.bins);
    QVERIFY(p.memory_bytes() > std::size_t(s.frames) * s.bins * 13 / 10);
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

  // The pyramid made from the STFT's chunks (SpectrogramPyramid::Builder, as the analysis job
  // makes it) is the one made from the whole power at once, and a level within a step (0.625 dB)
  // of its true one.
  void pyramidFromChunksIsTheWholeOnes() {
    kp::Spectrogram s;
    s.frames = 5000;
    s.bins = 40;
    s.frame_rate = 172.265625;
    s.bin_hz = 75.0;
    std::mt19937 random(7);
    std::uniform_real_distribution<float> db(-110.0f, -20.0f);
    s.power.resize(std::size_t(s.frames) * s.bins);
    for (float& v : s.power) v = std::pow(10.0f, db(random) / 10.0f);
    s.power[123] = 1e-2f;           // the loudest cell: -20 dB
    s.power[4567] = 1e-2f * 1e-3f;  // 30 dB below it
    const SpectrogramPyramid whole = SpectrogramPyramid::build(s);
    SpectrogramPyramid::Builder builder;
    kp::Spectrogram shape = s;
    shape.power.clear();
    for (long first = 0, count = 1; first < s.frames; first += count, count = count * 3 + 1) {
      count = std::min<long>(count, s.frames - first);
      builder.add(shape, {first, count, s.power.data() + std::size_t(first) * s.bins});
    }
    const SpectrogramPyramid chunked = builder.finish();
    QCOMPARE(chunked.frames(), whole.frames());
    QCOMPARE(chunked.memory_bytes(), whole.memory_bytes());
    QCOMPARE(chunked.db_ceiling(), whole.db_ceiling());
    QVERIFY(std::abs(whole.db_ceiling() - (-20.0)) <= SpectrogramPyramid::kStepDb);
    const auto rows = whole.rows(s.bins, false);
    std::vector<std::uint8_t> a, b;
    for (double span : {1.0, 10.0, 29.0}) {
      whole.sample(0.0, span, 300, rows, a);
      chunked.sample(0.0, span, 300, rows, b);
      QVERIFY(a == b);
    }
    // Cell 4567 (frame 114, bin 7), 30 dB down: 255 * 50 / 80 = 159.4, within one step's worth.
    whole.sample(s.frame_time(114) - 0.5 / s.frame_rate, s.frame_time(114) + 0.5 / s.frame_rate, 1,
                 rows, a);
    QVERIFY(std::abs(int(a[7]) - 159) <= 3);
    QVERIFY(SpectrogramPyramid::Builder().finish().empty());  // nothing added: no pyramid
  }
};

QTEST_MAIN(TimelineNavigationTest)
#include "test_timeline_navigation.moc"
