#include "app/studio/compare_dock.h"

#include <algorithm>
#include <cmath>

#include <QAction>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>

#include "app/studio/compare_view.h"

namespace styleirl::studio {

namespace {

constexpr int kSnapshotRole = Qt::UserRole + 1;

QString scenario_of(const ProjectDocument* doc, const QString& style) {
  if (!doc) return {};
  for (const ProjectItem& s : doc->data().styles) {
    if (s.name == style) return s.json.value(QLatin1String("scenario")).toString();
  }
  return {};
}

}  // namespace

QString rollout_summary(const PreviewResult& r) {
  const int clips = static_cast<int>(r.steps.size());
  QString text = CompareDock::tr("%n clip(s), %1 s", nullptr, clips)
                     .arg(r.path ? r.path->seconds() : 0.0, 0, 'f', 1);
  if (r.mdp && r.mdp->kind() == ScenarioKind::kMap) {
    bool goal = false;
    for (const Step& s : r.trajectory.steps) goal = goal || r.mdp->is_goal(s.state);
    text +=
        goal ? CompareDock::tr(", reaches the goal") : CompareDock::tr(", does not reach the goal");
  }
  return text;
}

QString comparison_summary(const PreviewResult& a, const PreviewResult& b) {
  if (a.policy_hash == b.policy_hash) {
    return CompareDock::tr("The two styles give the same policy here.");
  }
  const std::optional<int> k = first_difference(a.trajectory, b.trajectory);
  if (!k) {
    return CompareDock::tr("The policies differ, but not along the path from this start.");
  }
  double t = 0;
  if (a.path && *k < a.path->num_clips()) {
    t = a.path->clip_start(*k) / a.path->motion().fps;
  } else if (a.path) {
    t = a.path->seconds();
  }
  return CompareDock::tr("The policies differ; the paths part at clip %1 (%2 s).")
      .arg(*k + 1)
      .arg(t, 0, 'f', 1);
}

namespace {

std::vector<double> discounted_sums(const PreviewResult& r) {
  const Mdp& m = r.mdp->mdp();
  std::vector<double> sums(static_cast<size_t>(m.num_features()), 0.0);
  double g = 1;
  for (const Step& s : r.trajectory.steps) {
    const std::span<const float> phi = m.phi(m.first_edge(s.state) + s.action);
    for (size_t k = 0; k < sums.size(); ++k) sums[k] += g * phi[k];
    g *= m.gamma();
  }
  return sums;
}

}  // namespace

QStringList feature_differences(const PreviewResult& a, const PreviewResult& b, int count) {
  // The two sides' MDPs are built by their own workers: alike when the environment is.
  if (!a.mdp || !b.mdp || a.environment != b.environment ||
      a.mdp->features().size() != b.mdp->features().size()) {
    return {};
  }
  const std::vector<double> sa = discounted_sums(a), sb = discounted_sums(b);
  std::vector<size_t> order(sa.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](size_t i, size_t j) { return std::abs(sa[i] - sb[i]) > std::abs(sa[j] - sb[j]); });
  QStringList lines;
  for (size_t k : order) {
    if (static_cast<int>(lines.size()) >= count || std::abs(sa[k] - sb[k]) < 0.005) break;
    lines << QStringLiteral("%1  %2 | %3")
                 .arg(QString::fromStdString(a.mdp->features()[k].name))
                 .arg(sa[k], 0, 'f', 2)
                 .arg(sb[k], 0, 'f', 2);
  }
  return lines;
}

CompareDock::CompareDock(CompareController* compare, QWidget* parent)
    : QDockWidget(tr("Compare"), parent), compare_(compare) {
  setObjectName(QStringLiteral("CompareDock"));
  toggle_ = new QAction(tr("&Compare Side by Side"), this);
  toggle_->setObjectName(QStringLiteral("CompareSideBySide"));
  toggle_->setCheckable(true);
  toggle_->setShortcut(QKeySequence(Qt::Key_C));
  toggle_->setShortcutContext(Qt::WindowShortcut);
  toggle_->setToolTip(
      tr("Split the viewport: the preview's style on the left, another on the "
         "right, in the same environment and in step"));
  auto* body = new QWidget(this);
  auto* form = new QFormLayout(body);
  auto* on = new QToolButton(body);
  on->setDefaultAction(toggle_);
  on->setToolButtonStyle(Qt::ToolButtonTextOnly);
  a_ = new QComboBox(body);
  a_->setObjectName(QStringLiteral("CompareStyleA"));
  b_ = new QComboBox(body);
  b_->setObjectName(QStringLiteral("CompareStyleB"));
  swap_ = new QPushButton(tr("Swap"), body);
  swap_->setObjectName(QStringLiteral("CompareSwap"));
  status_ = new QLabel(body);
  status_->setObjectName(QStringLiteral("CompareStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* a_label =
      new QLabel(tr("<b style='color:%1'>A</b>, left").arg(QLatin1String(kCompareColorA)), body);
  auto* b_label =
      new QLabel(tr("<b style='color:%1'>B</b>, right").arg(QLatin1String(kCompareColorB)), body);
  form->addRow(on);
  form->addRow(a_label, a_);
  form->addRow(b_label, b_);
  form->addRow(swap_);
  form->addRow(status_);
  setWidget(body);
  connect(toggle_, &QAction::toggled, this, [this](bool checked) {
    if (checked && !compare_->style()) pick_default_b();
    compare_->set_enabled(checked);
  });
  connect(compare_, &CompareController::enabled_changed, toggle_, &QAction::setChecked);
  connect(a_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_ && a_->currentIndex() >= 0) emit style_a_chosen(a_->currentData().toString());
  });
  connect(b_, &QComboBox::currentIndexChanged, this, [this] {
    if (!updating_) choose_b();
  });
  connect(swap_, &QPushButton::clicked, this, &CompareDock::swap);
}

void CompareDock::set_document(ProjectDocument* doc) {
  doc_ = doc;
  compare_->clear();
  fill();
  status_->clear();
}

void CompareDock::fill() {
  const QString a = a_->currentData().toString(), b = b_->currentData().toString();
  updating_ = true;
  a_->clear();
  b_->clear();
  if (doc_) {
    for (const ProjectItem& s : doc_->data().styles) {
      const QString text =
          QStringLiteral("%1 (%2)").arg(s.name, s.json.value(QLatin1String("scenario")).toString());
      a_->addItem(text, s.name);
      b_->addItem(text, s.name);
      b_->setItemData(b_->count() - 1, false, kSnapshotRole);
    }
  }
  for (const CompareStyle& s : compare_->snapshots()) {
    b_->addItem(s.label, s.label);
    b_->setItemData(b_->count() - 1, true, kSnapshotRole);
  }
  a_->setCurrentIndex(a_->findData(a));
  b_->setCurrentIndex(b_->findData(b));
  updating_ = false;
  // The style B showed is gone (deleted, undone): another of A's scenario.
  if (compare_->style() && b_->findData(compare_->style()->label) < 0) pick_default_b();
}

void CompareDock::refresh() { fill(); }

bool CompareDock::select_b(const QString& label) {
  const int i = b_->findData(label);
  if (i < 0) return false;
  if (i == b_->currentIndex() && compare_->style() && compare_->style()->label == label) {
    return true;
  }
  updating_ = true;
  b_->setCurrentIndex(i);
  updating_ = false;
  choose_b();
  return true;
}

void CompareDock::show_a(const QString& style) {
  updating_ = true;
  a_->setCurrentIndex(a_->findData(style));
  updating_ = false;
  if (!compare_->style()) pick_default_b();
}

void CompareDock::fit_scenario(const QString& scenario) {
  const std::optional<CompareStyle>& b = compare_->style();
  if (!doc_ || !b || QString::fromStdString(b->style.scenario) == scenario) return;
  const QString a = a_->currentData().toString();
  QString fallback;
  for (const ProjectItem& s : doc_->data().styles) {
    if (s.json.value(QLatin1String("scenario")).toString() != scenario) continue;
    if (s.name != a) {
      select_b(s.name);
      return;
    }
    fallback = s.name;
  }
  if (!fallback.isEmpty()) select_b(fallback);  // the scenario's only style: the same on both
}

void CompareDock::choose_b() {
  const int i = b_->currentIndex();
  if (i < 0) return;
  const QString label = b_->itemData(i).toString();
  const bool snapshot = b_->itemData(i, kSnapshotRole).toBool();
  swap_->setEnabled(!snapshot);
  if (snapshot) {
    for (const CompareStyle& s : compare_->snapshots()) {
      if (s.label == label) compare_->set_style(s);
    }
    return;
  }
  if (!doc_) return;
  for (const ProjectItem& item : doc_->data().styles) {
    if (item.name != label) continue;
    Result<StyleEntry> style = style_of(item);
    if (!style) {
      show_problem(QString::fromStdString(style.error()));
      return;
    }
    compare_->set_style(CompareStyle{label, *style, false});
  }
}

void CompareDock::pick_default_b() {
  if (!doc_) return;
  const QString a = a_->currentData().toString();
  const QString scenario = scenario_of(doc_, a);
  for (const ProjectItem& s : doc_->data().styles) {
    if (s.name != a && s.json.value(QLatin1String("scenario")).toString() == scenario) {
      select_b(s.name);
      return;
    }
  }
}

void CompareDock::swap() {
  const QString a = a_->currentData().toString();
  const int i = b_->currentIndex();
  if (a.isEmpty() || i < 0 || b_->itemData(i, kSnapshotRole).toBool()) return;
  const QString b = b_->itemData(i).toString();
  select_b(a);
  show_a(b);
  emit style_a_chosen(b);
}

void CompareDock::show_results(const PreviewResultPtr& a, const PreviewResultPtr& b) {
  QStringList lines;
  if (a) lines << tr("A: %1: %2").arg(a->label, rollout_summary(*a));
  if (b) {
    lines << tr("B: %1: %2").arg(b->label, rollout_summary(*b));
  } else if (compare_->busy()) {
    lines << tr("B: solving…");
  }
  if (a && b && a->environment == b->environment) {
    lines << comparison_summary(*a, *b);
    const QStringList features = feature_differences(*a, *b);
    if (!features.isEmpty()) {
      lines << tr("Along the paths (discounted sums, A | B):") << features;
    }
  }
  status_->setStyleSheet(QString());
  status_->setText(lines.join(QLatin1Char('\n')));
}

void CompareDock::show_problem(const QString& message) {
  status_->setStyleSheet(QStringLiteral("QLabel { color: #a03000; }"));
  status_->setText(tr("B: %1").arg(message));
}

QString CompareDock::status_text() const { return status_->text(); }

}  // namespace styleirl::studio
