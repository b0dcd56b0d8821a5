#pragma once
// CompareView: the window's centre, the viewport alone or, while comparing, split in two: the
// window's viewport on the left (A, the preview) and a second viewport on the right (B, the
// CompareController's result), each under a header strip naming its style in its own colour
// (Okabe-Ito blue for A, vermillion for B: told apart with any colour vision, and by the
// letters). One clock drives both: B's playback never runs on its own but is moved to the
// window playback's time on every change, and the window's clock runs as long as the longer
// of the two takes (the shorter one waits at its end), so play, pause, step, scrub and speed
// move both in step. The two cameras keep one view: an orbit or zoom in either pane turns
// both; each follows its own character (when following is off, both look at one spot). On a map
// each pane also draws the other side's controller path, thin and in the other side's colour.

#include <QWidget>

#include "app/studio/scenario_worker.h"
#include "render/scene.h"

class QLabel;
class QSplitter;

namespace styleirl::studio {

class Playback;
class ViewportWidget;

// The two sides' colours (Okabe-Ito blue and vermillion) as #rrggbb.
inline constexpr const char* kCompareColorA = "#0072b2";
inline constexpr const char* kCompareColorB = "#d55e00";
inline constexpr render::Rgb kCompareRgbA{0.00f, 0.45f, 0.70f};
inline constexpr render::Rgb kCompareRgbB{0.84f, 0.37f, 0.00f};

class CompareView : public QWidget {
  Q_OBJECT

 public:
  // Takes main (the window's viewport, played by main_playback) into its left pane.
  CompareView(ViewportWidget* main, Playback* main_playback, QWidget* parent = nullptr);

  bool comparing() const { return comparing_; }
  bool a_is_preview() const { return a_is_preview_; }
  ViewportWidget* viewport_b() const { return b_view_; }
  Playback* playback_b() const { return b_playback_; }
  QString header_a() const;
  QString header_b() const;
  QSplitter* splitter() const { return splitter_; }
  // Moves both cameras onto their characters at once (a seek, a screenshot).
  void snap_cameras();

 public slots:
  void set_comparing(bool on);
  void set_header_a(const QString& text);
  void set_header_b(const QString& text);
  // B's take (null: nothing to show, with the header saying why); the window's clock is
  // stretched to cover it.
  void show_b(const styleirl::studio::PreviewResultPtr& b);
  // Whether the window's playback shows the preview (B only plays beside a preview, not beside
  // a recording or a clip from the browser).
  void set_a_is_preview(bool on);
  // A's result (the preview's): on a map each pane also draws the other side's controller path,
  // thinner and in the other side's colour, so where the two part shows in both.
  void show_a(const styleirl::studio::PreviewResultPtr& a);

 private:
  // B's take in B's playback (and its hazards in B's viewport), or nothing when !shown.
  void show_b_take(bool shown);
  void sync_time();
  void sync_cameras(bool from_a);
  // B shows the overlays and the state label as the window's viewport does.
  void sync_toggles();
  void update_duration();
  void update_cross_paths();

  ViewportWidget* a_view_;
  Playback* a_playback_;
  Playback* b_playback_;
  ViewportWidget* b_view_;
  QSplitter* splitter_;
  QWidget* b_pane_;
  QLabel *a_header_, *b_header_;
  PreviewResultPtr a_, b_;
  bool comparing_ = false, a_is_preview_ = false;
  // The view both cameras were last given.
  float yaw_ = 0, pitch_ = 0, distance_ = 0;
  Eigen::Vector3f target_ = Eigen::Vector3f::Zero();
};

}  // namespace styleirl::studio
