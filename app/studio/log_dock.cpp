#include "app/studio/log_dock.h"

#include <QListWidget>
#include <QStyle>

namespace styleirl::studio {

LogDock::LogDock(StudioLog* log, QWidget* parent) : QDockWidget(tr("Log"), parent) {
  setObjectName(QStringLiteral("LogDock"));
  list_ = new QListWidget(this);
  list_->setWordWrap(true);
  setWidget(list_);
  connect(log, &StudioLog::message, this, [this](LogLevel level, const QString& text) {
    auto* item = new QListWidgetItem(text, list_);
    if (level == LogLevel::warning) {
      item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxWarning));
    } else if (level == LogLevel::error) {
      item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxCritical));
    }
    list_->scrollToBottom();
  });
}

int LogDock::count() const { return list_->count(); }
QString LogDock::text(int row) const { return list_->item(row)->text(); }

}  // namespace styleirl::studio
