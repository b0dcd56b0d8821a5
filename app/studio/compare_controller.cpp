#include "app/studio/compare_controller.h"

#include <algorithm>

#include <QJsonDocument>

namespace styleirl::studio {

std::optional<int> first_difference(const Trajectory& a, const Trajectory& b) {
  const size_t n = std::min(a.steps.size(), b.steps.size());
  for (size_t k = 0; k < n; ++k) {
    if (a.steps[k].state != b.steps[k].state || a.steps[k].action != b.steps[k].action) {
      return static_cast<int>(k);
    }
  }
  if (a.steps.size() == b.steps.size()) return std::nullopt;
  return static_cast<int>(n);
}

CompareController::CompareController(QObject* parent)
    : QObject(parent), b_(new PreviewController(this)) {
  qRegisterMetaType<CompareStyle>();
  b_->worker_thread()->setObjectName(QStringLiteral("compare worker"));
  connect(b_, &PreviewController::busy_changed, this, &CompareController::busy_changed);
  connect(b_, &PreviewController::previewed, this, [this](const PreviewResultPtr& r) {
    current_ = r;
    error_.clear();
    emit previewed(r);
  });
  connect(b_, &PreviewController::failed, this, [this](const QString& message) {
    if (message == QLatin1String("cancelled")) return;
    error_ = message;
    emit failed(message);
  });
}

bool CompareController::ready_for(const PreviewResultPtr& a) const {
  return a && current_ && !busy() && error_.isEmpty() && current_->environment == a->environment;
}

void CompareController::add_snapshot(const CompareStyle& s) {
  CompareStyle copy = s;
  copy.snapshot = true;
  for (CompareStyle& old : snapshots_) {
    if (old.label == copy.label) {
      old = copy;
      return;
    }
  }
  snapshots_.push_back(copy);
}

void CompareController::set_enabled(bool on) {
  if (on == enabled_) return;
  enabled_ = on;
  if (on) {
    send();
  } else {
    b_->clear();
  }
  emit enabled_changed(on);
}

void CompareController::set_style(const CompareStyle& style) {
  style_ = style;
  current_.reset();
  error_.clear();
  emit style_changed();
  send();
}

void CompareController::follow(const PreviewRequest& a) {
  a_ = a;
  send();
}

void CompareController::clear() {
  set_enabled(false);
  b_->clear();
  a_.reset();
  style_.reset();
  current_.reset();
  error_.clear();
  sent_key_.clear();
  snapshots_.clear();
  emit style_changed();
}

void CompareController::send() {
  if (!enabled_ || !a_ || !style_) return;
  QByteArray key = QJsonDocument(a_->environment.json).toJson(QJsonDocument::Compact);
  key += '|' + QByteArray::number(a_->start) + '|' + style_->label.toUtf8();
  for (double w : style_->style.weights) key += '|' + QByteArray::number(w, 'g', 17);
  // The same environment, start and weights: what B shows (or is solving) already fits.
  if (key == sent_key_ && (current_ || busy())) return;
  sent_key_ = key;
  if (current_ && current_->environment != a_->environment.name) current_.reset();
  PreviewSpec spec;
  spec.environment = a_->environment;
  spec.styles = {style_->style};
  spec.coefficients = {1.0};
  spec.start = a_->start;
  spec.examples = a_->examples;
  spec.style = QString::fromStdString(style_->style.name);  // whose example paths B draws
  spec.label = tr("%1 in %2").arg(style_->label, a_->environment.name);
  error_.clear();
  b_->request(spec);
}

}  // namespace styleirl::studio
