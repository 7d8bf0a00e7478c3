// Autosave of unsaved work (see autosave.hpp).
#include "autosave.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <QUndoStack>
#include <QUuid>
#include <algorithm>
#include <exception>

#include "controller.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/file_io.hpp"

namespace gerotor::gui {

namespace {

constexpr const char* design_suffix = ".design.json";
constexpr const char* origin_suffix = ".origin.json";
constexpr const char* lock_suffix = ".lock";
constexpr const char* origin_format = "gerotor-studio-autosave";

/// `<dir>/<id>.design.json` → `<dir>/<id><suffix>`.
QString sibling(const QString& design_path, const char* suffix) {
  return design_path.left(design_path.size() - QString::fromLatin1(design_suffix).size()) + QString::fromLatin1(suffix);
}

/// The original path recorded beside an autosave (empty when untitled or unreadable).
QString read_origin(const QString& origin_path) {
  if (!QFileInfo::exists(origin_path)) return {};
  try {
    const std::string text = read_file_bounded(origin_path.toStdString(), 1u << 20, "autosave origin file");
    const QJsonObject object = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
    return object.value(QStringLiteral("original_path")).toString();
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace

Autosave::Autosave(Controller* controller, QObject* parent)
    : QObject(parent), controller_(controller), directory_(directory()),
      id_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {
  timer_.setSingleShot(true);
  timer_.setInterval(delay_ms);
  connect(&timer_, &QTimer::timeout, this, [this] {
    const QString error = writeNow();
    if (!error.isEmpty()) emit failed(error);
  });
  connect(controller_, &Controller::designChanged, this, &Autosave::schedule);
  connect(controller_, &Controller::fileChanged, this, &Autosave::schedule);
  connect(controller_->undoStack(), &QUndoStack::cleanChanged, this, &Autosave::schedule);
}

Autosave::~Autosave() = default;

QString Autosave::directory() {
  const QByteArray override_dir = qgetenv("GEROTOR_AUTOSAVE_DIR");
  if (!override_dir.isEmpty()) return QFile::decodeName(override_dir);
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

QString Autosave::designPath() const { return directory_ + QLatin1Char('/') + id_ + QString::fromLatin1(design_suffix); }

QString Autosave::originPath() const { return sibling(designPath(), origin_suffix); }

void Autosave::schedule() {
  // Debounced: restarted by every change, so a slider drag is written once, 2 s after it stops.
  if (controller_->isModified()) {
    timer_.start();
  } else {
    timer_.stop();
    remove();  // back at the saved state (a save, an open, undo to it): nothing to recover
  }
}

QString Autosave::writeNow() {
  timer_.stop();
  if (!controller_->isModified()) return {};
  if (!QDir().mkpath(directory_)) return QStringLiteral("autosave: cannot create the folder %1").arg(directory_);
  if (!lock_) {
    // Held while this window lives: another running instance sees the files as taken.
    auto lock = std::make_unique<QLockFile>(sibling(designPath(), lock_suffix));
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0)) return QStringLiteral("autosave: cannot lock %1").arg(sibling(designPath(), lock_suffix));
    lock_ = std::move(lock);
  }
  written_ = true;  // from here on remove() cleans up, even after a half-failed write
  try {
    // The origin first: the design file is what marks an autosave, and it is written last.
    QJsonObject origin;
    origin.insert(QStringLiteral("format"), QString::fromLatin1(origin_format));
    origin.insert(QStringLiteral("original_path"), controller_->filePath());
    write_file_atomically(originPath().toStdString(), QJsonDocument(origin).toJson().toStdString());
    write_design_file(designPath().toStdString(), controller_->design());
  } catch (const std::exception& error) {
    return QStringLiteral("autosave: %1").arg(QString::fromUtf8(error.what()));
  }
  return {};
}

void Autosave::remove() {
  timer_.stop();
  if (!written_) return;
  QFile::remove(designPath());
  QFile::remove(originPath());
  written_ = false;
}

std::vector<Autosave::Orphan> Autosave::orphans() const {
  std::vector<Orphan> found;
  const QDir dir(directory_);
  const QFileInfoList files = dir.entryInfoList({QStringLiteral("*") + QString::fromLatin1(design_suffix)}, QDir::Files, QDir::Time);
  for (const QFileInfo& info : files) {
    const QString path = info.absoluteFilePath();
    if (QFileInfo(path) == QFileInfo(designPath())) continue;
    // A live window holds its lock; a crashed one's lock is stale (its process is gone) and is taken.
    QLockFile probe(sibling(path, lock_suffix));
    probe.setStaleLockTime(0);
    if (!probe.tryLock(0)) continue;
    probe.unlock();
    Orphan orphan{path, read_origin(sibling(path, origin_suffix)), {}, info.lastModified()};
    try {
      Result<Design> design = read_design_file(path.toStdString());
      if (design) orphan.design_name = QString::fromStdString(design.value().name);
    } catch (const std::exception&) {
      // offered all the same: restoring it names the problem, Discard removes it
    }
    found.push_back(orphan);
  }
  return found;  // newest first (QDir::Time)
}

QString Autosave::restore(const Orphan& orphan) {
  try {
    Result<Design> parsed = read_design_file(orphan.design_path.toStdString());
    if (!parsed) return QString::fromStdString(format_diagnostics(parsed.diagnostics()));
    controller_->restoreDocument(parsed.value(), orphan.original_path);
  } catch (const std::exception& error) {
    return QString::fromUtf8(error.what());
  }
  // Taken over: written as this window's autosave before the orphan's copy goes.
  if (const QString error = writeNow(); !error.isEmpty()) return error;
  discard(orphan);
  return {};
}

void Autosave::discard(const Orphan& orphan) {
  QFile::remove(orphan.design_path);
  QFile::remove(sibling(orphan.design_path, origin_suffix));
}

}  // namespace gerotor::gui
