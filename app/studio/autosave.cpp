#include "app/studio/autosave.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>

#include "app/project/project_file.h"
#include "app/studio/project_document.h"

namespace styleirl::studio {

Autosave::Autosave(const QString& folder, QObject* parent) : QObject(parent), folder_(folder) {
  timer_.setInterval(120000);
  connect(&timer_, &QTimer::timeout, this, &Autosave::save_now);
  if (QCoreApplication::instance()) timer_.start();  // (a test may have no event loop)
  if (auto* app = qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
    connect(app, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState s) {
      if (s != Qt::ApplicationActive) save_now();
    });
  }
}

QString Autosave::copy_path(const ProjectDocument& doc) const {
  QString name;
  if (doc.file_path().isEmpty()) {
    name = QStringLiteral("autosave-untitled-%1.styleirl").arg(QCoreApplication::applicationPid());
  } else {
    const QByteArray hash =
        QCryptographicHash::hash(doc.file_path().toUtf8(), QCryptographicHash::Sha1).toHex();
    name =
        QStringLiteral("autosave-%1-%2.styleirl")
            .arg(QFileInfo(doc.file_path()).completeBaseName(), QString::fromLatin1(hash.left(12)));
  }
  return QDir(folder_).filePath(name);
}

void Autosave::set_document(ProjectDocument* doc) {
  if (doc_ && !doc_->is_modified()) QFile::remove(copy_path(*doc_));
  doc_ = doc;
  reported_ = false;
  if (doc) connect(doc, &ProjectDocument::modified_changed, this, &Autosave::on_modified);
}

void Autosave::on_modified(bool modified) {
  if (!modified && doc_) QFile::remove(copy_path(*doc_));  // saved: the file has it all
}

bool Autosave::save_now() {
  if (!doc_ || !doc_->is_modified()) return false;
  const QString path = copy_path(*doc_);
  QString error;
  if (!QDir().mkpath(folder_) || !write_project(doc_->data(), path, &error)) {
    if (!reported_) {
      emit failed(tr("Autosave cannot write %1: %2")
                      .arg(path, error.isEmpty() ? tr("the folder cannot be made") : error));
    }
    reported_ = true;
    return false;
  }
  reported_ = false;
  emit saved(path);
  return true;
}

}  // namespace styleirl::studio
