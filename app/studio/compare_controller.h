#pragma once
// CompareController: the right-hand side (B) of Compare, two styles side by side in the same
// environment (issue 17). The left side (A) is the window's preview; B follows it: whenever
// the preview asks its worker for an environment and start, B asks its own scenario worker
// (a PreviewController of its own, so the two never cancel each other) for the chosen style in
// that environment from that start, with that environment's examples. B is solved, rolled out
// and baked off the UI thread exactly as the preview is; only the newest request is kept.
//
// B's style is a project style or a snapshot of weights that are no longer a project style
// (the style before a refinement, issue 18); snapshots are listed with the project's styles.

#include <optional>

#include <QObject>

#include "app/studio/preview_controller.h"

namespace styleirl::studio {

// The first step at which two rollouts from one start part (a different state or action), or
// the shorter one's length when one is the other's beginning; nullopt when they are equal.
std::optional<int> first_difference(const Trajectory& a, const Trajectory& b);

// A style B can show: its label in the dock and the weights it previews.
struct CompareStyle {
  QString label;  // the project style's name, or "normal (before refinement)"
  StyleEntry style;
  bool snapshot = false;  // not a project style
};

class CompareController : public QObject {
  Q_OBJECT

 public:
  explicit CompareController(QObject* parent = nullptr);

  PreviewController* worker() const { return b_; }
  bool enabled() const { return enabled_; }
  const std::optional<CompareStyle>& style() const { return style_; }
  // B's newest result (null before the first, or after a change of style or environment).
  const PreviewResultPtr& current() const { return current_; }
  // Why B previews nothing; empty when it does or is still solving.
  const QString& last_error() const { return error_; }
  bool busy() const { return b_->busy(); }
  // B shows what A's request asked for: solved, for the same environment and start.
  bool ready_for(const PreviewResultPtr& a) const;

  const QVector<CompareStyle>& snapshots() const { return snapshots_; }
  // Keeps weights to compare against (replacing a snapshot of the same label).
  void add_snapshot(const CompareStyle& s);
  void clear_snapshots() { snapshots_.clear(); }

 public slots:
  void set_library(const ClipLibraryPtr& library) { b_->set_library(library); }
  void set_enabled(bool on);
  void set_style(const styleirl::studio::CompareStyle& style);
  // The preview's request (connected to PreviewController::request_preview).
  void follow(const styleirl::studio::PreviewRequest& a);
  // A project was closed: nothing to follow, no snapshots.
  void clear();

 signals:
  void enabled_changed(bool on);
  void style_changed();
  void busy_changed(bool busy);
  void previewed(const styleirl::studio::PreviewResultPtr& b);
  void failed(const QString& message);

 private:
  void send();

  PreviewController* b_;
  bool enabled_ = false;
  std::optional<CompareStyle> style_;
  std::optional<PreviewRequest> a_;  // the preview's last request
  QByteArray sent_key_;              // what B was last asked (environment, start, weights)
  PreviewResultPtr current_;
  QString error_;
  QVector<CompareStyle> snapshots_;
};

}  // namespace styleirl::studio

Q_DECLARE_METATYPE(styleirl::studio::CompareStyle)
