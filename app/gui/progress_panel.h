#pragma once
// A progress bar, what is being done, and a Cancel button, bound to one Task at a time.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace stria::gui {

class Task;

class ProgressPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ProgressPanel(QWidget* parent = nullptr);
  void track(Task* task);  // shows its progress until it finishes; Cancel cancels it
  QString lastMessage() const;

 private:
  QProgressBar* bar_;
  QLabel* label_;
  QPushButton* cancel_;
};

}  // namespace stria::gui
