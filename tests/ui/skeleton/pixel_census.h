#pragma once
// Where the skeleton's colours are in a rendered image: counts, centroids and extents of the red
// (left), green (right), near-white (centre) and yellow (centre of mass) pixels. Thresholds sit
// well inside the colours of skeleton_style.h and well away from the grey floor grid.
#include <QColor>
#include <QImage>
#include <algorithm>
#include <functional>

namespace kp::test {

enum class Hue { Left, Right, Centre, Com };

inline bool is_hue(QRgb c, Hue hue) {
  const int r = qRed(c), g = qGreen(c), b = qBlue(c);
  switch (hue) {
    case Hue::Left:
      return r > 150 && g < 110 && b < 110;
    case Hue::Right:
      return g > 140 && r < 120 && b < 120;
    case Hue::Centre:
      return r > 170 && g > 170 && b > 170;
    case Hue::Com:
      return r > 180 && g > 130 && b < 90 && r - g < 90;
  }
  return false;
}

struct Census {
  int count = 0;
  double mean_x = 0, mean_y = 0;
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
};

// How many pixels of the image are (nearly) this colour: channel differences summing below 12.
inline int count_colour(const QImage& image, const QColor& colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
               std::abs(c.blue() - colour.blue()) <
           12;
    }
  return n;
}

inline Census census(const QImage& image, Hue hue) {
  Census c;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      if (!is_hue(img.pixel(x, y), hue)) continue;
      ++c.count;
      c.mean_x += x;
      c.mean_y += y;
      c.min_x = std::min(c.min_x, x);
      c.max_x = std::max(c.max_x, x);
      c.min_y = std::min(c.min_y, y);
      c.max_y = std::max(c.max_y, y);
    }
  if (c.count > 0) {
    c.mean_x /= c.count;
    c.mean_y /= c.count;
  }
  return c;
}

}  // namespace kp::test
