#include "app/gui/wizards/camera_view_list.h"

#include <QHBoxLayout>
#include <QIcon>
#include <QListWidget>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QScrollBar>
#include <QVBoxLayout>

#include "app/gui/wizards/camera_board_detector.h"
#include "app/gui/workbench.h"
#include "core/io/session.h"

namespace stria::gui {
namespace fs = std::filesystem;

CameraViewList::CameraViewList(Workbench& workbench, QWidget* parent)
    : QGroupBox(tr("Captured views"), parent), workbench_(workbench) {
  list_ = new QListWidget(this);
  list_->setViewMode(QListView::IconMode);
  const QSize icon(BoardDetector::kThumbnailWidth, BoardDetector::kThumbnailWidth * 4 / 5);
  list_->setIconSize(icon);
  // Fixed cells: thumbnails arrive after their items (detected off the GUI thread).
  list_->setGridSize(icon + QSize(12, 2 * fontMetrics().height() + 10));
  list_->setUniformItemSizes(true);
  list_->setResizeMode(QListView::Adjust);
  list_->setMovement(QListView::Static);
  list_->setFlow(QListView::LeftToRight);
  list_->setWrapping(false);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  list_->setFixedHeight(list_->gridSize().height() +
                        list_->horizontalScrollBar()->sizeHint().height() + 8);
  delete_ = new QPushButton(tr("Delete"), this);
  delete_->setToolTip(tr("Moves the selected views to the session's trash folder"));
  undo_ = new QPushButton(tr("Undo delete"), this);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(list_, 1);
  auto* buttons = new QVBoxLayout;
  buttons->addWidget(delete_);
  buttons->addWidget(undo_);
  buttons->addStretch();
  layout->addLayout(buttons);
  connect(delete_, &QPushButton::clicked, this, &CameraViewList::deleteSelected);
  connect(undo_, &QPushButton::clicked, this, &CameraViewList::undoDelete);
  connect(list_, &QListWidget::itemSelectionChanged, this, &CameraViewList::updateButtons);
  updateButtons();
}

void CameraViewList::setSession(const fs::path& session) {
  session_ = session;
  list_->clear();
  batches_.clear();
  updateButtons();
}

QListWidgetItem* CameraViewList::item(const QString& name) const {
  for (int row = 0; row < list_->count(); ++row)
    if (list_->item(row)->data(Qt::UserRole).toString() == name) return list_->item(row);
  return nullptr;
}

void CameraViewList::addView(const QString& name, const QString& tooltip) {
  QListWidgetItem* it = item(name);
  if (!it) {
    it = new QListWidgetItem(name);
    it->setData(Qt::UserRole, name);
    it->setTextAlignment(Qt::AlignHCenter);
    QPixmap placeholder(list_->iconSize());
    placeholder.fill(palette().color(QPalette::Mid));
    it->setIcon(QIcon(placeholder));
    // Name order (captures are numbered).
    int row = 0;
    while (row < list_->count() && list_->item(row)->data(Qt::UserRole).toString() < name) ++row;
    list_->insertItem(row, it);
  }
  it->setToolTip(tooltip);
  list_->scrollToItem(it);
}

void CameraViewList::setThumbnail(const QString& name, const QImage& image) {
  if (QListWidgetItem* it = item(name); it && !image.isNull())
    it->setIcon(QIcon(QPixmap::fromImage(image)));
}

void CameraViewList::setCaption(const QString& name, const QString& text, bool bad) {
  if (QListWidgetItem* it = item(name)) {
    it->setText(text);
    it->setForeground(bad ? QColor(192, 57, 43) : palette().color(QPalette::Text));
  }
}

void CameraViewList::setViewToolTip(const QString& name, const QString& text) {
  if (QListWidgetItem* it = item(name)) it->setToolTip(text);
}

void CameraViewList::selectView(const QString& name) {
  QListWidgetItem* it = item(name);
  if (!it) return;
  list_->clearSelection();
  it->setSelected(true);
  list_->scrollToItem(it);
}

QStringList CameraViewList::selectedNames() const {
  QStringList names;
  for (QListWidgetItem* it : list_->selectedItems()) names << it->data(Qt::UserRole).toString();
  names.sort();
  return names;
}

void CameraViewList::setDeleteAllowed(bool allowed) {
  delete_allowed_ = allowed;
  updateButtons();
}

void CameraViewList::updateButtons() {
  delete_->setEnabled(delete_allowed_ && !list_->selectedItems().isEmpty());
  undo_->setEnabled(!batches_.empty());
}

void CameraViewList::fail(const QString& title, const QString& error) {
  QMessageBox::warning(this, title, error);
  workbench_.log(LogLevel::Error, error);
}

void CameraViewList::deleteSelected() {
  const QStringList names = selectedNames();
  if (names.isEmpty() || !delete_allowed_) return;
  const QString trash = QString::fromStdString((session_ / "trash" / "camera").string());
  const QString list = names.join(QStringLiteral(", "));
  if (QMessageBox::question(
          this, tr("Delete views"),
          tr("Move %1 to %2? (Undo delete brings them back.)").arg(list, trash)) !=
      QMessageBox::Yes)
    return;
  std::vector<TrashedCapture> batch;
  QStringList moved;
  for (const QString& name : names) {
    try {
      batch.push_back(moveCaptureToTrash(session_, CaptureKind::Camera, name.toStdString()));
      delete item(name);
      moved << name;
    } catch (const std::exception& e) {
      fail(tr("Delete views"), QString::fromStdString(e.what()));
      break;
    }
  }
  if (moved.isEmpty()) return;
  batches_.push_back(batch);
  workbench_.log(LogLevel::Info, tr("Moved %1 to %2").arg(moved.join(QStringLiteral(", ")), trash));
  updateButtons();
  emit removed(moved);
}

void CameraViewList::undoDelete() {
  if (batches_.empty()) return;
  const std::vector<TrashedCapture> batch = batches_.back();
  try {
    // Newest first, so a view trashed twice under one name comes back in order.
    for (auto it = batch.rbegin(); it != batch.rend(); ++it) restoreFromTrash(*it);
  } catch (const std::exception& e) {
    fail(tr("Undo delete"), QString::fromStdString(e.what()));
    return;
  }
  batches_.pop_back();
  std::vector<fs::path> images;
  for (const TrashedCapture& c : batch)
    for (const TrashMove& m : c.moves)
      if (isImageFile(m.from)) images.push_back(m.from);
  updateButtons();
  emit restored(images);
}

}  // namespace stria::gui
