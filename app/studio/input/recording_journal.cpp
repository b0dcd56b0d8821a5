#include "app/studio/input/recording_journal.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QLockFile>

namespace styleirl::studio {
namespace {

constexpr char kMagic[] = "styleirl-journal 1";

bool isOneLine(const std::string& text) { return text.find_first_of("\r\n") == std::string::npos; }

std::string describe(const QString& path) { return path.toStdString(); }

QString newJournalPath(const QDir& dir) {
  const QString stem =
      QStringLiteral("recording-%1-%2")
          .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")))
          .arg(QCoreApplication::applicationPid());
  QString path = dir.filePath(stem + QStringLiteral(".journal"));
  for (int n = 2; QFile::exists(path); ++n) {
    path = dir.filePath(stem + QStringLiteral("-%1.journal").arg(n));
  }
  return path;
}

}  // namespace

Result<std::unique_ptr<JournalWriter>> JournalWriter::create(const QString& folder,
                                                             const std::string& header) {
  if (!isOneLine(header)) return Error{"a recording journal's header must be one line"};
  if (!QDir().mkpath(folder)) {
    return Error{"cannot make the recovery folder " + describe(folder)};
  }
  std::unique_ptr<JournalWriter> writer(new JournalWriter());
  writer->path_ = newJournalPath(QDir(folder));
  writer->lock_ = std::make_unique<QLockFile>(writer->path_ + QStringLiteral(".lock"));
  writer->lock_->setStaleLockTime(0);
  if (!writer->lock_->tryLock(0)) {
    return Error{"cannot lock the recording journal " + describe(writer->path_)};
  }
  writer->file_ = std::make_unique<QFile>(writer->path_);
  if (!writer->file_->open(QIODevice::WriteOnly | QIODevice::NewOnly | QIODevice::Unbuffered)) {
    return Error{"cannot create the recording journal " + describe(writer->path_) + ": " +
                 writer->file_->errorString().toStdString()};
  }
  const QByteArray head = QByteArray(kMagic) + '\n' + QByteArray::fromStdString(header) + '\n';
  if (writer->file_->write(head) != head.size() || !writer->file_->flush()) {
    return Error{"writing the recording journal " + describe(writer->path_) +
                 " failed: " + writer->file_->errorString().toStdString()};
  }
  return writer;
}

JournalWriter::~JournalWriter() {
  if (file_) file_->close();
  if (lock_) lock_->unlock();
}

Result<void> JournalWriter::append(const std::string& step) {
  if (!isOneLine(step)) return Error{"a recording step must be one line"};
  if (!file_ || !file_->isOpen()) return Error{"the recording journal is closed"};
  // One write of the whole line, so a kill leaves either the line or a cut-off tail.
  const QByteArray line = QByteArray::fromStdString(step) + '\n';
  if (file_->write(line) != line.size() || !file_->flush()) {
    return Error{"writing the recording journal " + describe(path_) +
                 " failed: " + file_->errorString().toStdString()};
  }
  ++steps_;
  return {};
}

void JournalWriter::discard() {
  if (file_) {
    file_->close();
    file_->remove();
  }
  if (lock_) lock_->unlock();
}

Result<JournalContents> readJournal(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    return Error{"cannot open the recording journal " + describe(path) + ": " +
                 file.errorString().toStdString()};
  }
  const QByteArray data = file.readAll();
  QList<QByteArray> lines = data.split('\n');
  JournalContents contents;
  // split() leaves the text after the last '\n': empty for a whole file, else a cut-off line.
  contents.cut_off_tail = !lines.back().isEmpty();
  lines.removeLast();
  if (lines.size() < 2 || lines[0] != kMagic) {
    return Error{describe(path) + " is not a recording journal (no \"" + kMagic + "\" header)"};
  }
  contents.header = lines[1].toStdString();
  for (qsizetype i = 2; i < lines.size(); ++i) contents.steps.push_back(lines[i].toStdString());
  return contents;
}

std::vector<AbandonedJournal> findAbandonedJournals(const QString& folder) {
  std::vector<AbandonedJournal> found;
  const QDir dir(folder);
  const QStringList names =
      dir.entryList({QStringLiteral("*.journal")}, QDir::Files, QDir::Name);  // names sort by time
  for (const QString& name : names) {
    const QString path = dir.filePath(name);
    QLockFile lock(path + QStringLiteral(".lock"));
    lock.setStaleLockTime(0);        // only a dead owner makes a lock stale, never its age
    if (!lock.tryLock(0)) continue;  // a living studio is writing it
    found.push_back({path, readJournal(path)});
    lock.unlock();
  }
  return found;
}

}  // namespace styleirl::studio
