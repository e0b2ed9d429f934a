#pragma once
// The capture page's captured views: thumbnails in name order (icon mode) with their caption
// (name, RMS once solved, "no board"), and Delete / Undo delete. Delete asks first and moves
// the view's image and pose file to SESSION/trash/camera/; Undo moves the last batch back.
#include <QGroupBox>
#include <QStringList>
#include <filesystem>
#include <vector>

#include "core/io/session_trash.h"

class QListWidget;
class QListWidgetItem;
class QPushButton;

namespace stria::gui {

class Workbench;

class CameraViewList : public QGroupBox {
  Q_OBJECT
 public:
  CameraViewList(Workbench& workbench, QWidget* parent);

  void setSession(const std::filesystem::path& session);      // also clears the list
  void addView(const QString& name, const QString& tooltip);  // placeholder icon until set
  void setThumbnail(const QString& name, const QImage& image);
  void setCaption(const QString& name, const QString& text, bool bad);
  void setViewToolTip(const QString& name, const QString& text);
  void selectView(const QString& name);
  QStringList selectedNames() const;
  void setDeleteAllowed(bool allowed);  // not while a capture is being written
  QListWidget& list() const { return *list_; }

 public slots:
  void deleteSelected();
  void undoDelete();

 signals:
  void removed(const QStringList& names);
  void restored(const std::vector<std::filesystem::path>& images);

 private:
  QListWidgetItem* item(const QString& name) const;
  void updateButtons();
  void fail(const QString& title, const QString& error);

  Workbench& workbench_;
  std::filesystem::path session_;
  QListWidget* list_;
  QPushButton* delete_;
  QPushButton* undo_;
  bool delete_allowed_ = true;
  std::vector<std::vector<TrashedCapture>> batches_;  // for Undo delete, newest last
};

}  // namespace stria::gui
