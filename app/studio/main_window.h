#pragma once
// MainWindow: the studio's window (after Tiled's): the viewport in the centre, docks for the
// project's environments, examples and styles, an inspector, the clip browser, the undo
// history and the log around it, a playback bar under it. It holds one ProjectDocument at a
// time and rebinds the docks when it changes; the docks only observe the document.
//
// The dock layout is saved in QSettings when the window closes and restored when it opens;
// View > Reset Layout brings back the built-in one. File errors show in a message box (not
// modal, so nothing waits on it), the log and the status bar.

#include <memory>

#include <QMainWindow>
#include <QMessageBox>
#include <QPointer>

#include "app/studio/project_document.h"

class QLabel;
class QMenu;

class QProgressBar;

namespace styleirl::studio {

class ClipBrowserDock;
class CompareController;
class CompareDock;
class CompareView;
class RefinementTracker;
struct BeforeAfter;
class DriveController;
class EnvironmentEditor;
class EnvironmentsDock;
class ExampleEditPanel;
class ExamplesDock;
class InspectorDock;
class LearningDock;
class LogDock;
class MotionController;
class Playback;
class BlendDock;
class PreviewController;
class PreviewDock;
class PlaybackBar;
class SectionDock;
class StudioLog;
class StylesDock;
class UndoDock;
class ViewportWidget;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a project file; as_copy keeps no file name (the read-only demo). False when it could
  // not be opened: the message is shown and the current project stays.
  bool open_project(const QString& path, bool as_copy = false);
  bool open_demo();
  void new_project();
  // Saves to path; false (with the message shown) when the save failed.
  bool save_project_as(const QString& path);
  // Shows the project's environment called name in the viewport; false when there is none.
  bool select_environment(const QString& name);
  // Without prompts (for --screenshot, --bench-frames and tests): unsaved changes are kept in
  // memory and closing does not ask.
  void set_interactive(bool on) { interactive_ = on; }

  ProjectDocument* document() const { return doc_.get(); }
  ViewportWidget* viewport() const { return viewport_; }
  Playback* playback() const { return playback_; }
  MotionController* motion() const { return motion_; }
  PreviewController* preview() const { return preview_; }
  PreviewDock* preview_dock() const { return preview_dock_; }
  BlendDock* blend_dock() const { return blend_dock_; }
  StudioLog* log() const { return log_; }
  ClipBrowserDock* clip_browser() const { return clips_dock_; }
  DriveController* drive() const { return drive_; }
  LearningDock* learning() const { return learning_dock_; }
  EnvironmentEditor* environment_editor() const { return env_editor_; }
  CompareController* compare() const { return compare_; }
  CompareDock* compare_dock() const { return compare_dock_; }
  CompareView* compare_view() const { return compare_view_; }
  ExampleEditPanel* example_panel() const { return example_panel_; }
  QString last_error() const { return last_error_; }
  QMessageBox* error_box() const { return error_box_; }
  void reset_layout();
  // Every action of the menus (the shortcut sheet lists them).
  QList<QAction*> menu_actions() const;

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void create_actions();
  void create_menus();
  void create_docks();
  // The scenario preview's controller and dock, and their connections (main_window_preview.cpp).
  void create_preview();
  // The environment editor and its inspector panel (main_window_environment.cpp).
  void create_environment_editor();
  void add_overlay_actions(QMenu* view);
  void bind_preview(ProjectDocument* doc);
  void update_busy();
  // Compare and the before/after of a refinement (main_window_compare.cpp).
  void create_compare();
  void bind_compare(ProjectDocument* doc);
  void update_compare();
  void show_before_after(const BeforeAfter& pair);
  // Trim and split under the examples list (main_window_examples.cpp).
  void create_example_panel();
  void set_document(std::unique_ptr<ProjectDocument> doc);
  void update_title();
  void show_error(const QString& title, const QString& text);
  void on_item_selected(int section, int row);
  void apply_settings(const ProjectSettings& s);
  // File menu (main_window_file.cpp).
  bool maybe_save();
  void open_dialog();
  bool save();
  bool save_as_dialog();
  void add_recent(const QString& path);
  void update_recent_menu();

  std::unique_ptr<ProjectDocument> doc_;
  StudioLog* log_;
  Playback* playback_;
  MotionController* motion_;
  PreviewController* preview_ = nullptr;
  PreviewDock* preview_dock_ = nullptr;
  BlendDock* blend_dock_ = nullptr;
  ViewportWidget* viewport_;
  DriveController* drive_ = nullptr;
  PlaybackBar* playback_bar_ = nullptr;
  EnvironmentsDock* environments_dock_ = nullptr;
  ExamplesDock* examples_dock_ = nullptr;
  StylesDock* styles_dock_ = nullptr;
  InspectorDock* inspector_dock_ = nullptr;
  ClipBrowserDock* clips_dock_ = nullptr;
  UndoDock* undo_dock_ = nullptr;
  LearningDock* learning_dock_ = nullptr;
  CompareController* compare_ = nullptr;
  CompareDock* compare_dock_ = nullptr;
  CompareView* compare_view_ = nullptr;
  RefinementTracker* refinement_ = nullptr;
  ExampleEditPanel* example_panel_ = nullptr;
  LogDock* log_dock_ = nullptr;
  EnvironmentEditor* env_editor_ = nullptr;
  QLabel* status_label_ = nullptr;
  QProgressBar* busy_ = nullptr;
  QByteArray default_state_;
  QString last_error_;
  QPointer<QMessageBox> error_box_;
  bool interactive_ = true;
  ProjectSettings applied_;  // the settings the views show
  struct Actions;
  std::unique_ptr<Actions> actions_;
};

// The recent projects, newest first (QSettings).
QStringList recent_projects();

}  // namespace styleirl::studio
