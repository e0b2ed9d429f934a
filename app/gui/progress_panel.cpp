#include "app/gui/progress_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>

#include "app/gui/task.h"

namespace stria::gui {

ProgressPanel::ProgressPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, 1000);
  bar_->setTextVisible(false);
  label_ = new QLabel(this);
  label_->setMinimumWidth(220);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  layout->addWidget(bar_, 1);
  layout->addWidget(label_, 2);
  layout->addWidget(cancel_);
}

void ProgressPanel::track(Task* task) {
  bar_->setValue(0);
  label_->setText(tr("Working..."));
  cancel_->setEnabled(true);
  disconnect(cancel_, nullptr, nullptr, nullptr);
  connect(cancel_, &QPushButton::clicked, task, [task, this] {
    task->cancel();
    label_->setText(tr("Cancelling..."));
  });
  connect(task, &Task::progressed, this, [this](double f, const QString& what) {
    bar_->setValue(static_cast<int>(f * 1000));
    label_->setText(what);
  });
  connect(task, &Task::finished, this, [this](bool ok, bool cancelled, const QString& error) {
    cancel_->setEnabled(false);
    if (ok) {
      bar_->setValue(1000);
      label_->setText(tr("Done"));
    } else {
      label_->setText(cancelled ? tr("Cancelled") : tr("Failed: %1").arg(error));
    }
  });
}

QString ProgressPanel::lastMessage() const { return label_->text(); }

}  // namespace stria::gui
