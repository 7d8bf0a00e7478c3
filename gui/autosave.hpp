// Crash-safe autosave of unsaved work. While the design is modified, it is written (2 s after the last
// change, atomically, with core's design writer: the content is the design itself, untouched) to
// `<id>.design.json` in the autosave directory, with a sidecar `<id>.origin.json` naming the file it
// belongs to (empty: untitled). Both are removed when the work is saved, discarded, undone back to the
// saved state, or the window closes cleanly; a crash leaves them, and the next start offers them back.
//
// Directory: $GEROTOR_AUTOSAVE_DIR if set (tests), else QStandardPaths::AppDataLocation/autosave.
// Each window has its own id and holds `<id>.lock` (QLockFile) once it has written, so a second
// running instance never offers or deletes the work of a live one; a lock whose process is gone is
// stale, and its files are offered as orphans.
#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <vector>

class QLockFile;

namespace gerotor::gui {

class Controller;

class Autosave : public QObject {
  Q_OBJECT

 public:
  Autosave(Controller* controller, QObject* parent = nullptr);
  /// Keeps the files (a window destroyed without a clean close is treated like a crash) and releases
  /// the lock, so a later window offers them. Must go before the controller.
  ~Autosave() override;

  /// Where the autosave files are kept.
  [[nodiscard]] static QString directory();
  /// This window's autosave of the design (exists only while there is unsaved work).
  [[nodiscard]] QString designPath() const;
  /// Delay between the last change and the write.
  static constexpr int delay_ms = 2000;
  [[nodiscard]] bool isPending() const { return timer_.isActive(); }

  /// Writes the autosave now if the design is modified (the timer's slot; tests call it directly).
  /// Returns an error text, empty on success or when there is nothing to save.
  QString writeNow();
  /// Removes this window's autosave files (after a save, a discard, a clean exit).
  void remove();

  /// Work left by a window that did not close cleanly.
  struct Orphan {
    QString design_path;    ///< the autosaved design
    QString original_path;  ///< the file it was edited from, empty if untitled
    QString design_name;    ///< the design's name (empty if the file cannot be read)
    QDateTime written;
  };
  /// Orphans in the directory, newest first (never this window's, never a live window's).
  [[nodiscard]] std::vector<Orphan> orphans() const;
  /// Loads an orphan into the controller as modified work saved to its original path, takes it over
  /// (writes it as this window's autosave) and removes the orphan's files. Returns an error text.
  QString restore(const Orphan& orphan);
  /// Removes an orphan's files.
  static void discard(const Orphan& orphan);

 signals:
  void failed(const QString& message);

 private:
  void schedule();
  [[nodiscard]] QString originPath() const;

  Controller* controller_;
  QString directory_;
  QString id_;
  QTimer timer_;
  std::unique_ptr<QLockFile> lock_;
  bool written_ = false;
};

}  // namespace gerotor::gui
