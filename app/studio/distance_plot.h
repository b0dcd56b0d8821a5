#pragma once
// DistancePlot: the learner's best distance ||mu_E - mu|| per iteration, drawn with QPainter
// (the project's own: Qt Charts is GPL-3 only), one curve per learning run, so that comparing
// algorithms draws their curves together as the paper's Figure 5 does. Curves grow live as
// points arrive. Colours are the Okabe-Ito palette (told apart with any colour vision), and
// each curve also has its own marker shape. The y axis can be logarithmic (non-positive
// values are then drawn at the axis' floor).

#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>

namespace styleirl::studio {

class DistancePlot : public QWidget {
  Q_OBJECT

 public:
  explicit DistancePlot(QWidget* parent = nullptr);

  // A new, empty curve; returns its index.
  int add_curve(const QString& label);
  void add_point(int curve, double x, double y);
  void clear();
  void set_log_scale(bool on);
  bool log_scale() const { return log_; }
  void set_axis_labels(const QString& x, const QString& y);

  int num_curves() const { return static_cast<int>(curves_.size()); }
  const QVector<QPointF>& points(int curve) const { return curves_[curve].points; }
  QString label(int curve) const { return curves_[curve].label; }
  static QColor colour(int curve);  // the palette, cycling

  QSize sizeHint() const override { return {420, 260}; }
  QSize minimumSizeHint() const override { return {220, 150}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Curve {
    QString label;
    QVector<QPointF> points;
  };
  struct Range {
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // y in plotted units (log10 when log_)
  };
  Range range() const;
  double plotted(double y) const;

  QVector<Curve> curves_;
  bool log_ = false;
  QString x_label_, y_label_;
};

// "Nice" tick values covering [lo, hi] (1, 2 or 5 times a power of ten apart), at most about n.
QVector<double> nice_ticks(double lo, double hi, int n);

}  // namespace styleirl::studio
