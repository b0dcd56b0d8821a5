#include "app/studio/section_dock.h"

#include <QListWidget>

namespace styleirl::studio {

SectionDock::SectionDock(Section section, const QString& title, QWidget* parent)
    : QDockWidget(title, parent), section_(section) {
  list_ = new QListWidget(this);
  setWidget(list_);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && (list_->item(row)->flags() & Qt::ItemIsSelectable)) {
      emit item_selected(section_, row);
    }
  });
}

void SectionDock::show_items(const QVector<ProjectItem>& items) {
  list_->clear();
  for (const ProjectItem& item : items) {
    const QString d = detail(item);
    list_->addItem(d.isEmpty() ? item.name : QStringLiteral("%1 — %2").arg(item.name, d));
  }
  if (items.isEmpty()) {
    auto* placeholder = new QListWidgetItem(empty_text(), list_);
    placeholder->setFlags(Qt::NoItemFlags);
  }
}

int SectionDock::count() const {
  return list_->count() == 1 && !(list_->item(0)->flags() & Qt::ItemIsSelectable) ? 0
                                                                                  : list_->count();
}

void SectionDock::select(int row) { list_->setCurrentRow(row); }

}  // namespace styleirl::studio
