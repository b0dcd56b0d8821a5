#include "app/studio/clip_browser_dock.h"

#include <cmath>

#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace styleirl::studio {

ClipBrowserDock::ClipBrowserDock(QWidget* parent) : QDockWidget(tr("Clips"), parent) {
  setObjectName(QStringLiteral("ClipBrowserDock"));
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  filter_ = new QLineEdit(body);
  filter_->setPlaceholderText(tr("Filter by name or tag"));
  filter_->setClearButtonEnabled(true);
  clips_ = new QTreeWidget(body);
  clips_->setHeaderLabels({tr("Clip"), tr("Tags"), tr("Speed"), tr("Turn")});
  clips_->setRootIsDecorated(false);
  clips_->setUniformRowHeights(true);
  graph_label_ = new QLabel(tr("Select a clip to see its connections"), body);
  graph_label_->setWordWrap(true);
  connections_ = new QTreeWidget(body);
  connections_->setHeaderLabels({tr("Connection"), tr("Clip"), tr("Distance")});
  connections_->setRootIsDecorated(false);
  auto* split = new QSplitter(Qt::Vertical, body);
  split->addWidget(clips_);
  auto* lower = new QWidget(split);
  auto* lower_layout = new QVBoxLayout(lower);
  lower_layout->setContentsMargins(0, 0, 0, 0);
  lower_layout->addWidget(graph_label_);
  lower_layout->addWidget(connections_);
  split->addWidget(lower);
  layout->addWidget(filter_);
  layout->addWidget(split, 1);
  setWidget(body);
  connect(filter_, &QLineEdit::textChanged, this, [this] { fill(); });
  connect(clips_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    const int clip = item->data(0, Qt::UserRole).toInt();
    show_connections(clip);
    emit play_clip(clip);
  });
  connect(connections_, &QTreeWidget::itemActivated, this,
          [this](QTreeWidgetItem* item) { select_clip(item->data(0, Qt::UserRole).toInt()); });
}

void ClipBrowserDock::set_motion(const LoadedMotionPtr& motion) {
  motion_ = motion;
  fill();
}

void ClipBrowserDock::fill() {
  const QSignalBlocker block(clips_);
  clips_->clear();
  if (!motion_) return;
  const QString filter = filter_->text().trimmed();
  for (int c = 0; c < motion_->num_clips(); ++c) {
    const ClipTags& t = motion_->library.clips[c].tags;
    const QString name = motion_->clip_names[c];
    const QString tags = QString::fromStdString(t.tag_list());
    if (!filter.isEmpty() && !name.contains(filter, Qt::CaseInsensitive) &&
        !tags.contains(filter, Qt::CaseInsensitive)) {
      continue;
    }
    auto* item = new QTreeWidgetItem(clips_, {name, tags, tr("%1 m/s").arg(t.speed_mps, 0, 'f', 2),
                                              tr("%1°").arg(qRound(t.dtheta * 180.0 / M_PI))});
    item->setData(0, Qt::UserRole, c);
  }
  clips_->header()->resizeSections(QHeaderView::ResizeToContents);
}

void ClipBrowserDock::select_clip(int clip) {
  for (int i = 0; i < clips_->topLevelItemCount(); ++i) {
    if (clips_->topLevelItem(i)->data(0, Qt::UserRole).toInt() == clip) {
      clips_->setCurrentItem(clips_->topLevelItem(i));
      return;
    }
  }
}

void ClipBrowserDock::show_connections(int clip) {
  connections_->clear();
  const MotionGraph& g = motion_->graph;
  auto add = [&](const QString& kind, int other, double cost) {
    auto* item = new QTreeWidgetItem(
        connections_, {kind, motion_->clip_names[other], tr("%1 m").arg(cost, 0, 'f', 3)});
    item->setData(0, Qt::UserRole, other);
  };
  const auto to = g.successors(clip);
  for (size_t e = 0; e < to.size(); ++e) add(tr("then"), to[e], g.costs(clip)[e]);
  int from = 0;
  for (int c = 0; c < g.num_clips(); ++c) {
    const auto s = g.successors(c);
    for (size_t e = 0; e < s.size(); ++e) {
      if (s[e] == clip) add(tr("after"), c, g.costs(c)[e]), ++from;
    }
  }
  connections_->header()->resizeSections(QHeaderView::ResizeToContents);
  const int component = g.component(clip);
  graph_label_->setText(tr("%1: %2 clip(s) may follow, it may follow %3; %4")
                            .arg(motion_->clip_names[clip])
                            .arg(to.size())
                            .arg(from)
                            .arg(component < 0 ? tr("on no cycle of the graph")
                                               : tr("in component %1 (%2 clips)")
                                                     .arg(component)
                                                     .arg(g.component_size(component))));
}

int ClipBrowserDock::num_rows() const { return clips_->topLevelItemCount(); }
int ClipBrowserDock::num_connections() const { return connections_->topLevelItemCount(); }

}  // namespace styleirl::studio
