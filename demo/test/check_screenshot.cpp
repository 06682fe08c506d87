// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// check_screenshot FILE.png MIN_COLOURS MIN_DRAWN_FRACTION
// Exits 0 when the picture is not blank: at least MIN_COLOURS distinct
// colors, and at least MIN_DRAWN_FRACTION of its pixels not background
// (white), of which most are the complex's shaded green; else prints why.

#include <QColor>
#include <QGuiApplication>
#include <QImage>

#include <cstdio>
#include <cstdlib>
#include <set>

int main(int argc, char** argv)
{
  if(argc != 4) {
    std::fprintf(stderr, "usage: check_screenshot FILE.png MIN_COLOURS MIN_DRAWN_FRACTION\n");
    return 2;
  }
  const QImage image(argv[1]);
  if(image.isNull()) {
    std::fprintf(stderr, "check_screenshot: error: cannot read %s\n", argv[1]);
    return 1;
  }
  const long min_colors = std::atol(argv[2]);
  const double min_drawn = std::atof(argv[3]);
  std::set<QRgb> colors;
  long drawn = 0, green = 0;
  for(int y = 0; y < image.height(); ++y)
    for(int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      colors.insert(c.rgb());
      if(c.rgb() == qRgb(255, 255, 255)) continue;
      ++drawn;
      if(c.green() > c.red() + 20 && c.green() > c.blue() + 20) ++green;
    }
  const double pixels = double(image.width()) * image.height();
  std::printf("%s: %dx%d, %zu colors, %.1f%% drawn, %.1f%% of it green\n", argv[1], image.width(), image.height(),
              colors.size(), 100. * drawn / pixels, drawn ? 100. * green / drawn : 0.);
  if(long(colors.size()) < min_colors) {
    std::fprintf(stderr, "check_screenshot: error: %zu colors, expected at least %ld\n", colors.size(), min_colors);
    return 1;
  }
  if(drawn < min_drawn * pixels || green < drawn / 2) {
    std::fprintf(stderr, "check_screenshot: error: the complex is not drawn (%.1f%% drawn, %ld green pixels)\n",
                 100. * drawn / pixels, green);
    return 1;
  }
  return 0;
}
