#include "app/studio/distance_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPainter>
#include <QPainterPath>

namespace styleirl::studio {

namespace {

constexpr double kLogFloor = 1e-6;

// Okabe & Ito (2008), without black (the axes) and yellow (too light on white).
const QColor kPalette[] = {QColor(0, 114, 178),   QColor(213, 94, 0),   QColor(0, 158, 115),
                           QColor(204, 121, 167), QColor(86, 180, 233), QColor(230, 159, 0)};

void draw_marker(QPainter& p, int shape, QPointF c, double r) {
  switch (shape % 4) {
    case 0:
      p.drawEllipse(c, r, r);
      break;
    case 1:
      p.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
      break;
    case 2: {
      const QPointF tri[3] = {{c.x(), c.y() - r * 1.2},
                              {c.x() - r * 1.1, c.y() + r * 0.8},
                              {c.x() + r * 1.1, c.y() + r * 0.8}};
      p.drawPolygon(tri, 3);
      break;
    }
    default: {
      const QPointF dia[4] = {{c.x(), c.y() - r * 1.3},
                              {c.x() + r * 1.3, c.y()},
                              {c.x(), c.y() + r * 1.3},
                              {c.x() - r * 1.3, c.y()}};
      p.drawPolygon(dia, 4);
    }
  }
}

QString tick_text(double v, bool log) {
  if (log) {
    const double x = std::pow(10.0, v);
    return QString::number(x, 'g', 3);
  }
  return QString::number(v, 'g', 4);
}

}  // namespace

QVector<double> nice_ticks(double lo, double hi, int n) {
  QVector<double> out;
  if (!(hi > lo) || n < 1) return {lo};
  const double raw = (hi - lo) / n;
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  const double mag = std::pow(10.0, e);
  double m = 10;
  for (double c : {1.0, 2.0, 5.0}) {
    if (c * mag >= raw) {
      m = c;
      break;
    }
  }
  // k * m * 10^e, computed so that decimal ticks come out as the nearest double (0.6, not
  // 0.6000000000000001): exact integers divided by an exact power of ten.
  const double inv = e < 0 ? std::pow(10.0, -e) : 1.0;
  const double scale = e < 0 ? 1.0 : mag;
  auto value = [&](double k) { return k * m * scale / inv; };
  for (double k = std::ceil(lo / (m * mag) - 1e-9); value(k) <= hi + m * mag * 1e-9; k += 1) {
    out.push_back(value(k) == 0 ? 0.0 : value(k));
  }
  return out;
}

DistancePlot::DistancePlot(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("DistancePlot"));
  setAttribute(Qt::WA_OpaquePaintEvent);
  x_label_ = tr("iteration");
  y_label_ = tr("best distance");
}

QColor DistancePlot::colour(int curve) {
  constexpr int n = static_cast<int>(std::size(kPalette));
  return kPalette[((curve % n) + n) % n];
}

int DistancePlot::add_curve(const QString& label) {
  curves_.push_back({label, {}});
  update();
  return static_cast<int>(curves_.size()) - 1;
}

void DistancePlot::add_point(int curve, double x, double y) {
  if (curve < 0 || curve >= curves_.size() || !std::isfinite(x) || !std::isfinite(y)) return;
  curves_[curve].points.push_back({x, y});
  update();
}

void DistancePlot::clear() {
  curves_.clear();
  update();
}

void DistancePlot::set_log_scale(bool on) {
  if (on == log_) return;
  log_ = on;
  update();
}

void DistancePlot::set_axis_labels(const QString& x, const QString& y) {
  x_label_ = x;
  y_label_ = y;
  update();
}

double DistancePlot::plotted(double y) const {
  return log_ ? std::log10(std::max(y, kLogFloor)) : y;
}

DistancePlot::Range DistancePlot::range() const {
  Range r;
  double x1 = 1, y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  for (const Curve& c : curves_) {
    for (const QPointF& p : c.points) {
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, plotted(p.y()));
      y1 = std::max(y1, plotted(p.y()));
    }
  }
  if (!std::isfinite(y0)) y0 = 0, y1 = log_ ? 0 : 1;
  if (log_) {
    r.y0 = std::floor(y0);
    r.y1 = std::max(std::ceil(y1), r.y0 + 1);
  } else {
    const double pad = std::max((y1 - y0) * 0.08, std::abs(y1) * 0.02 + 1e-12);
    r.y0 = std::max(0.0, y0 - pad);
    r.y1 = y1 + pad;
  }
  r.x0 = 0;
  r.x1 = x1;
  return r;
}

void DistancePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QFontMetrics fm(font());
  const QRectF area(fm.horizontalAdvance(QStringLiteral("0.0000")) + fm.height() + 14,
                    fm.height() * 0.6, 0, 0);
  const QRectF plot(area.left(), area.top(), width() - area.left() - 14,
                    height() - area.top() - fm.height() * 2 - 14);
  if (plot.width() < 20 || plot.height() < 20) return;
  const Range r = range();
  auto to_px = [&](double x, double y) {
    return QPointF(plot.left() + (x - r.x0) / (r.x1 - r.x0) * plot.width(),
                   plot.bottom() - (y - r.y0) / (r.y1 - r.y0) * plot.height());
  };
  const QColor ink = palette().text().color();
  QColor grid = ink;
  grid.setAlpha(40);
  // Grid, ticks and their labels.
  const QVector<double> xt =
      nice_ticks(r.x0, r.x1, std::max(2, static_cast<int>(plot.width() / 70)));
  QVector<double> yt;
  if (log_) {
    for (double v = r.y0; v <= r.y1 + 1e-9; v += 1) yt.push_back(v);
  } else {
    yt = nice_ticks(r.y0, r.y1, std::max(2, static_cast<int>(plot.height() / 40)));
  }
  p.setPen(QPen(grid, 1));
  for (double v : xt) p.drawLine(to_px(v, r.y0), to_px(v, r.y1));
  for (double v : yt) p.drawLine(to_px(r.x0, v), to_px(r.x1, v));
  p.setPen(ink);
  for (double v : xt) {
    const QPointF at = to_px(v, r.y0);
    p.drawText(QRectF(at.x() - 30, plot.bottom() + 3, 60, fm.height()), Qt::AlignHCenter,
               QString::number(v, 'g', 4));
  }
  for (double v : yt) {
    const QPointF at = to_px(r.x0, v);
    p.drawText(QRectF(0, at.y() - fm.height() / 2.0, plot.left() - 5, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, tick_text(v, log_));
  }
  p.drawRect(plot);
  // Axis labels.
  p.drawText(QRectF(plot.left(), height() - fm.height() - 4, plot.width(), fm.height()),
             Qt::AlignHCenter, x_label_);
  p.save();
  p.translate(fm.height() * 0.2, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, 0, plot.height(), fm.height() + 2), Qt::AlignHCenter,
             log_ ? tr("%1 (log scale)").arg(y_label_) : y_label_);
  p.restore();
  // The curves.
  p.setClipRect(plot.adjusted(-6, -6, 6, 6));
  for (int c = 0; c < curves_.size(); ++c) {
    const QColor col = colour(c);
    QPainterPath path;
    const QVector<QPointF>& pts = curves_[c].points;
    for (int i = 0; i < pts.size(); ++i) {
      const QPointF at = to_px(pts[i].x(), plotted(pts[i].y()));
      if (i == 0) {
        path.moveTo(at);
      } else {
        path.lineTo(at);
      }
    }
    p.setPen(QPen(col, 2));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    p.setBrush(col);
    p.setPen(QPen(col.darker(130), 1));
    for (const QPointF& pt : pts) draw_marker(p, c, to_px(pt.x(), plotted(pt.y())), 3.2);
  }
  p.setClipping(false);
  // The legend, top right.
  if (curves_.isEmpty()) {
    p.setPen(ink);
    p.drawText(plot, Qt::AlignCenter, tr("No learning run yet"));
    return;
  }
  int text_w = 0;
  for (const Curve& c : curves_) text_w = std::max(text_w, fm.horizontalAdvance(c.label));
  const double row = fm.height() + 2;
  const QRectF box(plot.right() - text_w - 44, plot.top() + 6, text_w + 38,
                   row * static_cast<double>(curves_.size()) + 6);
  QColor bg = palette().base().color();
  bg.setAlpha(225);
  p.setBrush(bg);
  p.setPen(QPen(grid, 1));
  p.drawRect(box);
  for (int c = 0; c < curves_.size(); ++c) {
    const double y = box.top() + 3 + row * c + row / 2;
    const QColor col = colour(c);
    p.setPen(QPen(col, 2));
    p.drawLine(QPointF(box.left() + 5, y), QPointF(box.left() + 25, y));
    p.setBrush(col);
    p.setPen(QPen(col.darker(130), 1));
    draw_marker(p, c, QPointF(box.left() + 15, y), 3.2);
    p.setPen(ink);
    p.drawText(QRectF(box.left() + 31, y - row / 2, text_w + 4, row), Qt::AlignVCenter,
               curves_[c].label);
  }
}

}  // namespace styleirl::studio
