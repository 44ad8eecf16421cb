// SPDX-License-Identifier: GPL-3.0-or-later
// Design-landscape view: mesh topology, projection and the OSMesa image.
#include "landscape/colormap.hpp"
#include "landscape/landscape_camera.hpp"
#include "landscape/landscape_data.hpp"
#include "landscape/landscape_renderer.hpp"
#include "landscape/osmesa_render.hpp"
#include "landscape/surface_mesh.hpp"

#include <QtCore/QSet>
#include <QtGui/QGuiApplication>
#include <QtGui/QImage>
#include <QtTest/QTest>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>

using namespace resetlab::ui;

namespace {

constexpr std::size_t kNx = 21;
constexpr std::size_t kNy = 17;
constexpr double kHalfPi = 0.5 * std::numbers::pi;
constexpr int kWidth = 400;
constexpr int kHeight = 300;
constexpr int kTolerance = 8;

double closedForm(double x, double y) { return std::sin(x) * std::cos(y); }

// z = sin(x)·cos(y) on x, y ∈ [−π/2, π/2]: the grid holds x = ±π/2 and y = 0, so z spans [−1, 1].
LandscapeGrid syntheticGrid() {
  LandscapeGrid g;
  for (std::size_t i = 0; i < kNx; ++i) {
    g.xs.push_back(-kHalfPi + std::numbers::pi * static_cast<double>(i) / (kNx - 1));
  }
  for (std::size_t i = 0; i < kNy; ++i) {
    g.ys.push_back(-kHalfPi + std::numbers::pi * static_cast<double>(i) / (kNy - 1));
  }
  for (double y : g.ys) {
    for (double x : g.xs) {
      g.z.push_back(closedForm(x, y));
    }
  }
  g.xLabel = "γ";
  g.yLabel = "α";
  g.zLabel = "phase margin [°]";
  g.markerX = 0.3;
  g.markerY = 0.2;
  g.markerZ = closedForm(0.3, 0.2);
  g.hasMarker = true;
  return g;
}

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

bool isMarkerColour(QRgb c) {
  return std::abs(qRed(c) - kMarkerColour[0]) <= kTolerance &&
         std::abs(qGreen(c) - kMarkerColour[1]) <= kTolerance &&
         std::abs(qBlue(c) - kMarkerColour[2]) <= kTolerance;
}

ScreenPoint markerPixel(const LandscapeGrid& g, const Camera& camera) {
  const LandscapeFrame frame = landscapeFrame(g);
  return projectPoint(camera, kWidth, kHeight, frame.toModel(g.markerX, g.markerY, g.markerZ));
}

}  // namespace

class LandscapeTest : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void fullGridHasTwoTrianglesPerCell() {
    const SurfaceMesh mesh = buildSurfaceMesh(syntheticGrid());
    QCOMPARE(mesh.surfaceTriangleCount, std::size_t{2 * 20 * 16});  // 640
    QCOMPARE(mesh.holeTriangleCount, std::size_t{0});
    QCOMPARE(mesh.litTriangles.size(), std::size_t{640 * 3 * kLitStride});
    QCOMPARE(mesh.markerTriangles.size(), std::size_t{8 * 3 * kUnlitStride});  // octahedron
  }

  void interiorNanRemovesSixTriangles() {
    // With every cell split along its (ix, iy)–(ix+1, iy+1) diagonal, an interior vertex is a
    // corner of both triangles of cells (ix, iy) and (ix−1, iy−1) and of one triangle of cells
    // (ix−1, iy) and (ix, iy−1): 6 triangles.
    LandscapeGrid g = syntheticGrid();
    g.z[8 * kNx + 10] = nan();
    const SurfaceMesh mesh = buildSurfaceMesh(g);
    QCOMPARE(mesh.surfaceTriangleCount, std::size_t{640 - 6});
    QCOMPARE(mesh.holeTriangleCount, std::size_t{6});
    QCOMPARE(mesh.litTriangles.size(), std::size_t{640 * 3 * kLitStride});  // holes → floor
  }

  void cornerNanRemovesTrianglesOfThatCorner() {
    LandscapeGrid g = syntheticGrid();
    g.z[0] = nan();  // (0, 0): both triangles of cell (0, 0)
    QCOMPARE(buildSurfaceMesh(g).surfaceTriangleCount, std::size_t{638});
    g = syntheticGrid();
    g.z[kNx - 1] = nan();  // (nx−1, 0): only the lower-right triangle of cell (nx−2, 0)
    QCOMPARE(buildSurfaceMesh(g).surfaceTriangleCount, std::size_t{639});
  }

  void frameSpansTheValues() {
    const LandscapeGrid g = syntheticGrid();
    const LandscapeFrame f = landscapeFrame(g);
    QVERIFY(std::abs(f.zMin + 1.0) < 1e-12);
    QVERIFY(std::abs(f.zMax - 1.0) < 1e-12);
    const auto low = f.toModel(-kHalfPi, -kHalfPi, -1.0);
    const auto high = f.toModel(kHalfPi, kHalfPi, 1.0);
    QVERIFY(std::abs(low[0]) < 1e-12 && std::abs(low[1]) < 1e-12 && std::abs(low[2]) < 1e-12);
    QVERIFY(std::abs(high[0] - 1.0) < 1e-12 && std::abs(high[1] - 1.0) < 1e-12);
    QVERIFY(std::abs(high[2] - kBoxHeight) < 1e-12);
    QCOMPARE(f.toModel(0.0, 0.0, nan())[2], 0.0);  // infeasible → floor
  }

  void niceTicksUseOneTwoFiveSteps() {
    const std::vector<double> ticks = niceTicks(-1.0, 1.0, 5);
    QCOMPARE(ticks.size(), std::size_t{5});
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      QVERIFY(std::abs(ticks[i] - (-1.0 + 0.5 * static_cast<double>(i))) < 1e-12);
    }
    const std::vector<double> gamma = niceTicks(-0.95, 0.95, 6);  // step 0.5: −0.5, 0, 0.5
    QCOMPARE(gamma.size(), std::size_t{3});
    QCOMPARE(gamma[1], 0.0);
  }

  void viridisEndsAtThePublishedColours() {
    const Rgb low = viridis(0.0);
    const Rgb high = viridis(1.0);
    QCOMPARE(static_cast<int>(std::lround(low[0] * 255.0F)), 68);
    QCOMPARE(static_cast<int>(std::lround(low[2] * 255.0F)), 84);
    QCOMPARE(static_cast<int>(std::lround(high[0] * 255.0F)), 253);
    QCOMPARE(static_cast<int>(std::lround(high[1] * 255.0F)), 231);
    QCOMPARE(viridis(-3.0), low);
    QCOMPARE(viridis(nan()), low);
  }

  void boxCentreProjectsToViewportCentre() {
    // The camera looks at the box centre, so it lands in the middle of any viewport; with the
    // eye on the +x axis the centre of the x = 1 face lies on the same line of sight.
    Camera camera;
    ScreenPoint p = projectPoint(camera, kWidth, kHeight, {0.5, 0.5, 0.5 * kBoxHeight});
    QVERIFY(p.visible);
    QVERIFY(std::abs(p.x - 200.0) < 1e-9 && std::abs(p.y - 150.0) < 1e-9);
    camera.azimuthDeg = 0.0;
    camera.elevationDeg = 0.0;
    p = projectPoint(camera, kWidth, kHeight, {1.0, 0.5, 0.5 * kBoxHeight});
    QVERIFY(std::abs(p.x - 200.0) < 1e-9 && std::abs(p.y - 150.0) < 1e-9);
    // Higher z is higher on screen (smaller row).
    QVERIFY(projectPoint(camera, kWidth, kHeight, {1.0, 0.5, kBoxHeight}).y < 150.0);
  }

  void offscreenImageShowsSurfaceAndMarker() {
    const LandscapeGrid g = syntheticGrid();
    const Camera camera;
    std::string error;
    const QImage image = renderLandscapeOffscreen(g, camera, kWidth, kHeight, &error);
    QVERIFY2(!image.isNull(), error.c_str());
    QCOMPARE(image.size(), QSize(kWidth, kHeight));

    // Not blank: many distinct colours, and the background is not everywhere.
    QSet<QRgb> colours;
    int background = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QRgb c = image.pixel(x, y);
        colours.insert(c);
        background += c == qRgb(255, 255, 255) ? 1 : 0;
      }
    }
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
    QVERIFY(background < image.width() * image.height() * 9 / 10);
    QVERIFY(background > 0);
    QCOMPARE(image.pixel(0, image.height() - 1), qRgb(255, 255, 255));

    // The projected design point and its 3×3 neighbourhood have the marker's colour.
    const ScreenPoint p = markerPixel(g, camera);
    QVERIFY(p.visible);
    const int px = static_cast<int>(std::floor(p.x));
    const int py = static_cast<int>(std::floor(p.y));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const QRgb c = image.pixel(px + dx, py + dy);
        QVERIFY2(isMarkerColour(c),
                 qPrintable(QStringLiteral("pixel (%1, %2) = #%3")
                                .arg(px + dx)
                                .arg(py + dy)
                                .arg(c & 0xFFFFFFU, 6, 16, QLatin1Char('0'))));
      }
    }

    // Without the marker that pixel shows the surface, not magenta.
    LandscapeGrid unmarked = g;
    unmarked.hasMarker = false;
    const QImage plain = renderLandscapeOffscreen(unmarked, camera, kWidth, kHeight, &error);
    QVERIFY2(!plain.isNull(), error.c_str());
    QVERIFY(!isMarkerColour(plain.pixel(px, py)));
  }

  void markerStaysOnTopAndExactWithoutSupersampling() {
    // From below, the surface hides the design point; the marker is still drawn, unlit.
    const LandscapeGrid g = syntheticGrid();
    Camera camera;
    camera.elevationDeg = -35.0;
    std::string error;
    OffscreenOptions options;
    options.supersample = 1;
    options.labels = false;
    const QImage image = renderLandscapeOffscreen(g, camera, kWidth, kHeight, &error, options);
    QVERIFY2(!image.isNull(), error.c_str());
    const ScreenPoint p = markerPixel(g, camera);
    QCOMPARE(image.pixel(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))),
             qRgb(kMarkerColour[0], kMarkerColour[1], kMarkerColour[2]));
  }

  void gridWithNansRenders() {
    LandscapeGrid g = syntheticGrid();
    for (std::size_t iy = 0; iy < 6; ++iy) {
      for (std::size_t ix = 0; ix < 7; ++ix) {
        g.z[iy * kNx + ix] = nan();
      }
    }
    g.z[12 * kNx + 15] = nan();
    std::string error;
    QVERIFY2(!renderLandscapeOffscreen(g, Camera{}, kWidth, kHeight, &error).isNull(),
             error.c_str());
    // Nothing feasible at all, and an infeasible current design: still an image.
    for (double& z : g.z) {
      z = nan();
    }
    g.markerZ = nan();
    QVERIFY2(!renderLandscapeOffscreen(g, Camera{}, kWidth, kHeight, &error).isNull(),
             error.c_str());
  }

  void badInputGivesAMessage() {
    std::string error;
    QVERIFY(renderLandscapeOffscreen(LandscapeGrid{}, Camera{}, kWidth, kHeight, &error).isNull());
    QVERIFY2(error.find("at least 2") != std::string::npos, error.c_str());

    LandscapeGrid g = syntheticGrid();
    g.z.pop_back();
    error.clear();
    QVERIFY(renderLandscapeOffscreen(g, Camera{}, kWidth, kHeight, &error).isNull());
    QVERIFY2(error.find("357") != std::string::npos, error.c_str());  // 21 × 17 expected

    g = syntheticGrid();
    std::swap(g.xs[0], g.xs[1]);
    error.clear();
    QVERIFY(renderLandscapeOffscreen(g, Camera{}, kWidth, kHeight, &error).isNull());
    QVERIFY2(error.find("increasing") != std::string::npos, error.c_str());

    error.clear();
    QVERIFY(renderLandscapeOffscreen(syntheticGrid(), Camera{}, 0, kHeight, &error).isNull());
    QVERIFY2(error.find("size") != std::string::npos, error.c_str());
    QVERIFY(renderLandscapeOffscreen(LandscapeGrid{}, Camera{}, 1, 1, nullptr).isNull());
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QGuiApplication app(argc, argv);
  LandscapeTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "landscape_test.moc"
