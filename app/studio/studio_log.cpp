#include "app/studio/studio_log.h"

#include <QDateTime>
#include <QDir>
#include <QStandardPaths>

namespace styleirl::studio {

StudioLog::StudioLog(QObject* parent) : QObject(parent) {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  if (!dir.isEmpty() && QDir().mkpath(dir)) {
    file_.setFileName(QDir(dir).filePath(QStringLiteral("styleirl-studio.log")));
    // The log keeps the last runs only: past 1 MB it starts again.
    const QIODevice::OpenMode mode =
        file_.size() > (1 << 20) ? QIODevice::WriteOnly | QIODevice::Truncate : QIODevice::Append;
    if (!file_.open(mode | QIODevice::Text)) file_.setFileName(QString());
  }
}

void StudioLog::add(LogLevel level, const QString& text) {
  if (level != LogLevel::info) ++warnings_;
  if (file_.isOpen()) {
    const char* tag = level == LogLevel::info      ? "info"
                      : level == LogLevel::warning ? "warning"
                                                   : "error";
    const QString line =
        QStringLiteral("%1 %2: %3\n")
            .arg(QDateTime::currentDateTimeUtc().toString(Qt::ISODate), QLatin1String(tag), text);
    file_.write(line.toUtf8());
    file_.flush();
  }
  emit message(level, text);
}

}  // namespace styleirl::studio
