#pragma once
// The timeline as a picture (PNG, SVG or PDF) at a chosen size and resolution, as it would be
// drawn at that size, without the play cursor (a picture is of the analysis and the review, not
// of where playback happens to be). Written atomically (QSaveFile); FileError on failure.
#include <QString>

namespace kp::ui {

class TimelineWidget;

enum class TimelinePictureFormat { Png, Svg, Pdf };

struct TimelinePictureSize {
  int width = 0;  // layout size in pixels (1/96 in; PDF points are 1/72 in); 0 = as on screen
  int height = 0;
  int dpi = 96;  // PNG only: pixels = size * dpi / 96, and the resolution the file states
};

// The size a picture has with `size` (zeros replaced by the timeline's on-screen size).
TimelinePictureSize resolved_picture_size(const TimelineWidget& timeline, TimelinePictureSize size);

void write_timeline_picture(TimelinePictureFormat format, const QString& path,
                            TimelineWidget& timeline, TimelinePictureSize size);

}  // namespace kp::ui
