#pragma once
// StudioLog: the studio's messages (information, warnings such as a clip that could not be
// used, errors), shown in the log dock and appended to a log file. The file is
// styleirl-studio.log in the application's data folder (QStandardPaths::AppLocalDataLocation),
// started again when it has grown past 1 MB.

#include <QFile>
#include <QObject>

namespace styleirl::studio {

enum class LogLevel { info, warning, error };

class StudioLog : public QObject {
  Q_OBJECT

 public:
  explicit StudioLog(QObject* parent = nullptr);
  QString file_path() const { return file_.fileName(); }
  int num_warnings() const { return warnings_; }

 public slots:
  void info(const QString& text) { add(LogLevel::info, text); }
  void warning(const QString& text) { add(LogLevel::warning, text); }
  void error(const QString& text) { add(LogLevel::error, text); }
  void add(styleirl::studio::LogLevel level, const QString& text);

 signals:
  void message(styleirl::studio::LogLevel level, const QString& text);

 private:
  QFile file_;
  int warnings_ = 0;
};

}  // namespace styleirl::studio
