#pragma once
// The log: every message of the workbench with its time and level, filterable by level.
#include <QWidget>

#include "app/gui/workbench.h"

class QComboBox;
class QPlainTextEdit;

namespace stria::gui {

class LogView : public QWidget {
  Q_OBJECT
 public:
  explicit LogView(Workbench& workbench, QWidget* parent = nullptr);
  QString text() const;  // what is shown (for tests)

 public slots:
  void append(stria::gui::LogLevel level, const QString& text);

 private:
  void refilter();
  struct Entry {
    LogLevel level;
    QString line;
  };
  std::vector<Entry> entries_;
  QComboBox* level_;
  QPlainTextEdit* view_;
};

}  // namespace stria::gui
