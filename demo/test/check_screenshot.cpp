// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// check_screenshot FILE.png MIN_COLOURS MIN_DRAWN_FRACTION [red|no-red] [blue|no-blue] [problems]
// Exits 0 when the picture is not blank: at least MIN_COLOURS distinct
// colors, and at least MIN_DRAWN_FRACTION of its pixels not background
// (white), of which most are the complex's shaded green (unless `problems`:
// the marked simplices framed or the rest faded under them); and when the red of the marked simplices
// and the blue of the boundary facets are there (at least 20 pixels) or not
// (fewer than 5) as asked. Else prints why.

#include <QColor>
#include <QGuiApplication>
#include <QImage>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>

int main(int argc, char** argv)
{
  if(argc < 4) {
    std::fprintf(stderr, "usage: check_screenshot FILE.png MIN_COLOURS MIN_DRAWN_FRACTION [red|no-red] [blue|no-blue] [problems]\n");
    return 2;
  }
  const QImage image(argv[1]);
  if(image.isNull()) {
    std::fprintf(stderr, "check_screenshot: error: cannot read %s\n", argv[1]);
    return 1;
  }
  const long min_colors = std::atol(argv[2]);
  const double min_drawn = std::atof(argv[3]);
  int want_red = -1, want_blue = -1;  // -1: not checked
  bool problems = false;
  for(int a = 4; a < argc; ++a) {
    const char* w = argv[a];
    if(!std::strcmp(w, "red") || !std::strcmp(w, "no-red")) want_red = w[0] == 'r';
    else if(!std::strcmp(w, "blue") || !std::strcmp(w, "no-blue")) want_blue = w[0] == 'b';
    else if(!std::strcmp(w, "problems")) problems = true;
    else {
      std::fprintf(stderr, "check_screenshot: error: unknown check '%s'\n", w);
      return 2;
    }
  }
  std::set<QRgb> colors;
  long drawn = 0, green = 0, red = 0, blue = 0;
  for(int y = 0; y < image.height(); ++y)
    for(int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      colors.insert(c.rgb());
      if(c.rgb() == qRgb(255, 255, 255)) continue;
      ++drawn;
      if(c.green() > c.red() + 20 && c.green() > c.blue() + 20) ++green;
      // The marked red (220, 30, 30) and the boundary blue (30, 90, 220), however shaded.
      if(c.red() > 2 * c.green() + 40 && c.red() > 2 * c.blue() + 40) ++red;
      if(c.blue() > c.red() + 80 && c.blue() > c.green() + 50) ++blue;
    }
  const double pixels = double(image.width()) * image.height();
  std::printf("%s: %dx%d, %zu colors, %.1f%% drawn, %.1f%% of it green, %ld red pixels, %ld blue\n", argv[1],
              image.width(), image.height(), colors.size(), 100. * drawn / pixels, drawn ? 100. * green / drawn : 0.,
              red, blue);
  if(long(colors.size()) < min_colors) {
    std::fprintf(stderr, "check_screenshot: error: %zu colors, expected at least %ld\n", colors.size(), min_colors);
    return 1;
  }
  if(drawn < min_drawn * pixels || (!problems && green < drawn / 2)) {
    std::fprintf(stderr, "check_screenshot: error: the complex is not drawn (%.1f%% drawn, %ld green pixels)\n",
                 100. * drawn / pixels, green);
    return 1;
  }
  auto check = [](int want, long count, const char* what) {
    if(want == 1 && count < 20) {
      std::fprintf(stderr, "check_screenshot: error: %ld %s pixels, expected the %s drawn\n", count, what, what);
      return false;
    }
    if(want == 0 && count >= 5) {
      std::fprintf(stderr, "check_screenshot: error: %ld %s pixels, expected none\n", count, what);
      return false;
    }
    return true;
  };
  return check(want_red, red, "red") && check(want_blue, blue, "blue") ? 0 : 1;
}
