#include "app/studio/main_window.h"

#include <QCloseEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>

#include "app/studio/change_settings.h"
#include "app/studio/clip_browser_dock.h"
#include "app/studio/drive_controller.h"
#include "app/studio/environment_editor.h"
#include "app/studio/environments_dock.h"
#include "app/studio/examples_dock.h"
#include "app/studio/inspector_dock.h"
#include "app/studio/learning_dock.h"
#include "app/studio/log_dock.h"
#include "app/studio/main_window_actions.h"
#include "app/studio/motion_controller.h"
#include "app/studio/playback.h"
#include "app/studio/playback_bar.h"
#include "app/studio/preview_dock.h"
#include "app/studio/scenario_items.h"
#include "app/studio/studio_log.h"
#include "app/studio/styles_dock.h"
#include "app/studio/undo_dock.h"
#include "app/studio/viewport_widget.h"

namespace styleirl::studio {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      log_(new StudioLog(this)),
      playback_(new Playback(this)),
      motion_(new MotionController(this)),
      viewport_(new ViewportWidget(playback_, this)),
      actions_(std::make_unique<Actions>()) {
  setObjectName(QStringLiteral("MainWindow"));
  setCentralWidget(viewport_);
  setDockNestingEnabled(true);
  drive_ = new DriveController(this, viewport_, playback_, motion_, log_);
  create_actions();
  create_docks();
  create_preview();
  create_environment_editor();
  create_compare();
  create_example_panel();
  create_menus();
  status_label_ = new QLabel(this);
  busy_ = new QProgressBar(this);
  busy_->setRange(0, 0);
  busy_->setMaximumWidth(120);
  busy_->setToolTip(tr("Working…"));
  busy_->hide();
  statusBar()->addWidget(status_label_, 1);
  statusBar()->addPermanentWidget(busy_);
  auto* input_label = new QLabel(this);
  input_label->setObjectName(QStringLiteral("InputLabel"));
  statusBar()->addPermanentWidget(input_label);
  connect(drive_, &DriveController::status, input_label, &QLabel::setText);

  connect(motion_, &MotionController::warning, log_, &StudioLog::warning);
  connect(motion_, &MotionController::busy_changed, this, &MainWindow::update_busy);
  connect(motion_, &MotionController::import_progress, this, [this](int done, int n, QString f) {
    status_label_->setText(tr("Importing motion, file %1 of %2: %3")
                               .arg(done + 1)
                               .arg(n)
                               .arg(QFileInfo(f).fileName()));
  });
  connect(motion_, &MotionController::library_changed, clips_dock_, &ClipBrowserDock::set_motion);
  connect(motion_, &MotionController::library_changed, this, [this](const LoadedMotionPtr& m) {
    playback_->set_library_names(m ? m->clip_names : QStringList());
    status_label_->clear();  // the import's progress
    if (!m) return;
    log_->info(tr("Motion library %1: %2 clips, %3 connections")
                   .arg(m->path)
                   .arg(m->num_clips())
                   .arg(m->graph.num_edges()));
  });
  connect(motion_, &MotionController::path_ready, playback_, &Playback::set_path);
  connect(motion_, &MotionController::path_ready, playback_, &Playback::play);
  connect(clips_dock_, &ClipBrowserDock::play_clip, motion_, &MotionController::play_clip);
  connect(viewport_, &ViewportWidget::picked, status_label_, &QLabel::setText);
  connect(viewport_, &ViewportWidget::gl_failed, this,
          [this](const QString& m) { show_error(tr("The viewport cannot draw"), m); });
  connect(log_, &StudioLog::message, this, [this](LogLevel level, const QString& text) {
    if (level != LogLevel::info) statusBar()->showMessage(text, 8000);
  });

  resize(1500, 920);
  default_state_ = saveState();
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  update_recent_menu();
}

MainWindow::~MainWindow() = default;

void MainWindow::create_docks() {
  environments_dock_ = new EnvironmentsDock(this);
  examples_dock_ = new ExamplesDock(this);
  styles_dock_ = new StylesDock(this);
  inspector_dock_ = new InspectorDock(this);
  clips_dock_ = new ClipBrowserDock(this);
  undo_dock_ = new UndoDock(this);
  log_dock_ = new LogDock(log_, this);
  addDockWidget(Qt::LeftDockWidgetArea, environments_dock_);
  addDockWidget(Qt::LeftDockWidgetArea, examples_dock_);
  addDockWidget(Qt::LeftDockWidgetArea, styles_dock_);
  addDockWidget(Qt::RightDockWidgetArea, clips_dock_);
  addDockWidget(Qt::RightDockWidgetArea, inspector_dock_);
  tabifyDockWidget(inspector_dock_, undo_dock_);
  learning_dock_ = new LearningDock(this);
  tabifyDockWidget(undo_dock_, learning_dock_);
  inspector_dock_->raise();
  addDockWidget(Qt::BottomDockWidgetArea, log_dock_);
  resizeDocks({environments_dock_, clips_dock_}, {260, 400}, Qt::Horizontal);
  resizeDocks({log_dock_}, {110}, Qt::Vertical);
  for (SectionDock* d :
       {static_cast<SectionDock*>(environments_dock_), static_cast<SectionDock*>(examples_dock_),
        static_cast<SectionDock*>(styles_dock_)}) {
    connect(d, &SectionDock::item_selected, this,
            [this](Section s, int row) { on_item_selected(static_cast<int>(s), row); });
  }
  playback_bar_ = new PlaybackBar(playback_, actions_->play, actions_->step, this);
  addToolBar(Qt::BottomToolBarArea, playback_bar_);
  connect(playback_bar_, &PlaybackBar::speed_edited, this, [this](double v) {
    if (!doc_) return;
    ProjectSettings s = doc_->data().settings;
    s.playback_speed = v;
    if (s == doc_->data().settings) return;
    doc_->undo_stack()->push(
        new ChangeSettings(doc_.get(), s, kSpeed, tr("Change playback speed")));
  });
}

void MainWindow::set_document(std::unique_ptr<ProjectDocument> doc) {
  // The old document lives until every view has let go of it.
  const std::unique_ptr<ProjectDocument> old = std::move(doc_);
  doc_ = std::move(doc);
  ProjectDocument* d = doc_.get();
  drive_->set_document(d);
  undo_dock_->set_stack(d->undo_stack());
  inspector_dock_->set_document(d);
  environments_dock_->show_items(d->data().environments);
  examples_dock_->show_items(d->data().examples);
  styles_dock_->show_items(d->data().styles);
  bind_preview(d);
  learning_dock_->set_document(d);
  actions_->bind_undo(d->undo_stack());
  connect(d, &ProjectDocument::modified_changed, this, &MainWindow::update_title);
  connect(d, &ProjectDocument::file_path_changed, this, &MainWindow::update_title);
  connect(d, &ProjectDocument::section_changed, this, [this, d](Section s) {
    SectionDock* docks[] = {environments_dock_, examples_dock_, styles_dock_};
    docks[static_cast<int>(s)]->show_items(d->data().section(s));
  });
  env_editor_->set_document(d);  // after the docks' refill: it shows its row again
  connect(d, &ProjectDocument::settings_changed, this, [this](const ProjectSettings& s) {
    const bool wander_changed =
        s.wander_seed != applied_.wander_seed || s.wander_clips != applied_.wander_clips;
    apply_settings(s);
    if (wander_changed) motion_->play_wander(s);
  });
  apply_settings(d->data().settings);
  viewport_->set_environment({});
  if (!d->data().environments.isEmpty()) environments_dock_->select(0);
  motion_->load_library(d->data());
  log_->info(tr("Opened %1").arg(d->display_name()));
  update_title();
}

void MainWindow::apply_settings(const ProjectSettings& s) {
  applied_ = s;
  viewport_->set_grid_cell(s.grid_cell_m);
  viewport_->set_shadows(s.shadows);
  playback_->set_speed(s.playback_speed);
  playback_bar_->show_speed(s.playback_speed);
}

void MainWindow::on_item_selected(int section, int row) {
  const Section s = static_cast<Section>(section);
  const QVector<ProjectItem>& items = doc_->data().section(s);
  if (row < 0 || row >= items.size()) return;
  inspector_dock_->show_item(items[row].name, items[row].json);
  if (s == Section::examples) drive_->set_example(row);
  if (s == Section::environments) {
    drive_->set_environment(row);
    env_editor_->set_environment(row);
    QStringList problems;
    Result<Environment> env = environment_of(items[row]);
    viewport_->set_environment(env ? shapes_of(*env)
                                   : environment_shapes(items[row].json, &problems));
    for (const QString& p : problems) log_->warning(p);
    preview_dock_->set_environment(row);
  } else if (s == Section::styles) {
    preview_dock_->select_style(items[row].name);
  }
}

bool MainWindow::select_environment(const QString& name) {
  const QVector<ProjectItem>& envs = doc_->data().environments;
  for (qsizetype i = 0; i < envs.size(); ++i) {
    if (envs[i].name == name) {
      environments_dock_->select(static_cast<int>(i));
      return true;
    }
  }
  return false;
}

void MainWindow::update_title() {
  if (!doc_) return;
  setWindowTitle(tr("%1[*] — StyleIRL Studio").arg(doc_->display_name()));
  setWindowModified(doc_->is_modified());
}

void MainWindow::show_error(const QString& title, const QString& text) {
  last_error_ = text;
  log_->error(text);
  if (error_box_) error_box_->close();
  error_box_ = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  error_box_->setAttribute(Qt::WA_DeleteOnClose);
  error_box_->setWindowModality(Qt::WindowModal);
  error_box_->show();
}

void MainWindow::reset_layout() { restoreState(default_state_); }

void MainWindow::closeEvent(QCloseEvent* event) {
  drive_->stop_recording();  // a recording still running becomes an example before the save
  if (interactive_ && !maybe_save()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

}  // namespace styleirl::studio
